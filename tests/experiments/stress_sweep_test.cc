// The stress sweep's pieces (experiments/stress_sweep.h): axes map onto the camera model, bad options
// are named before anything runs, the CSV leaves unmeasured cells empty. A whole sweep runs in
// tests/apps/stress_cli_test.cc.
#include "experiments/stress_sweep.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "common/error.h"
#include "tests/common/matchers.h"

namespace softbench::experiments {
namespace {

TEST(StressSweepTest, EachAxisSetsItsCameraModelField) {
  sim::CameraModelSpec c;
  SetStressAxis("noise", 8, &c);
  SetStressAxis("blur", 1.2, &c);
  SetStressAxis("jpeg", 70, &c);
  SetStressAxis("exposure", 0.2, &c);
  SetStressAxis("vignetting", 0.3, &c);
  EXPECT_EQ(c.read_noise, 8);
  EXPECT_EQ(c.blur_px, 1.2);
  EXPECT_EQ(c.jpeg_quality, 70);
  EXPECT_EQ(c.exposure_drift, 0.2);
  EXPECT_EQ(c.vignetting, 0.3);
  EXPECT_THAT([&] { SetStressAxis("fog", 1, &c); },
              ThrowsMessage<InputError>("--axis = 'fog', expected noise, blur, jpeg, exposure or vignetting"));
}

TEST(StressSweepTest, BadOptionsAreNamedBeforeAnythingRuns) {
  StressOptions o;
  o.levels = {};
  EXPECT_THAT([&] { ValidateStressOptions(o); }, ThrowsMessage<InputError>(HasSubstr("--levels: 0 levels")));
  o.levels = {0, 100};
  EXPECT_THAT([&] { ValidateStressOptions(o); },
              ThrowsMessage<InputError>(HasSubstr("camera_model.read_noise = 100, expected in [0, 64] grey levels")));
  o.axis = "jpeg";
  o.levels = {70.5};
  EXPECT_THAT([&] { ValidateStressOptions(o); }, ThrowsMessage<InputError>(HasSubstr("is not an integer")));
  o.levels = {0, 70};
  o.scene = "square_ball";
  EXPECT_THAT([&] { ValidateStressOptions(o); }, ThrowsMessage<InputError>(HasSubstr("unknown scene")));
}

TEST(StressSweepTest, CsvLeavesUnmeasuredCellsEmpty) {
  StressResult r;
  r.levels.push_back({8, "noise_8", 2.25, NAN, 7.5e-4, 9.4e-4, 2.5, 0, 3});
  EXPECT_EQ(StressToCsv(r),
            "level,ng_hausdorff_px,chan_vese_hausdorff_px,e_proposed,e_classical,marker_mean_px,ng_lost,chan_vese_lost\n"
            "8,2.25,,0.00075,0.00094,2.5,0,3\n");
  EXPECT_TRUE(StressToJson(r)["levels"][0]["chan_vese_hausdorff_px"].is_null());
  EXPECT_EQ(StressPlots(r, "/tmp").size(), 2u);
}

}  // namespace
}  // namespace softbench::experiments
