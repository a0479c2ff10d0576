// The simulator protocols through the real program. softbench stress: a two-level blur sweep writes a
// dataset per level, the JSON, the CSV and both plots at once; bad levels are refused before anything
// is written. softbench learn-curve: a two-level run writes its four datasets, the JSON and the plots.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "common/atomic_output.h"
#include "tests/apps/cli_runner.h"
#include "tests/common/matchers.h"
#include "tests/common/process_temp_dir.h"

namespace softbench {
namespace {
namespace fs = std::filesystem;

TEST(StressCliTest, TwoLevelBlurSweepWritesEveryOutput) {
  const FreshProcessTempDir temp("softbench_stress_cli_");
  const fs::path out = temp.path() / "sweep";
  const CliRun r = RunSoftbench("stress round_ball --axis blur --levels 0,2 --frames 12 --size 160x120 --no-chan-vese "
                                "--quiet --out " + out.string(),
                                temp.path() / "log.txt");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"stress.json", "stress.csv", "stress_tracking.png", "stress_segmentation.png",
                        "blur_0/dataset.json", "blur_2/dataset.json"}) {
    EXPECT_TRUE(fs::is_regular_file(out / f)) << f;
  }
  const nlohmann::json j = nlohmann::json::parse(ReadFile(out / "stress.json"));
  ASSERT_EQ(j["levels"].size(), 2u);
  EXPECT_EQ(j["levels"][1]["dataset"], "blur_2");
  EXPECT_TRUE(j["levels"][0]["chan_vese_hausdorff_px"].is_null()) << "--no-chan-vese";
  EXPECT_GT(j["levels"][1]["ng_hausdorff_px"].get<double>(), 0);
  // The blurred level's frames say so; the ideal one's do not.
  EXPECT_THAT(ReadFile(out / "blur_2/dataset.json"), HasSubstr("\"camera_model\""));
  EXPECT_THAT(ReadFile(out / "blur_0/dataset.json"), ::testing::Not(HasSubstr("camera_model")));

  const CliRun bad = RunSoftbench("stress round_ball --axis blur --levels 0,x --out " + (temp.path() / "bad").string(),
                                  temp.path() / "log2.txt");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.output, HasSubstr("--levels = '0,x': 'x' is not a finite number"));
  EXPECT_FALSE(fs::exists(temp.path() / "bad"));
}

// Two force levels, K = 1 and 2, small frames: every test set scored by every predictor.
TEST(LearnCurveCliTest, TwoLevelRunScoresEveryPredictorOnEveryTestSet) {
  const ProcessTempDir temp("softbench_learn_curve_cli_");
  fs::create_directories(temp.path());
  const fs::path out = temp.path() / "curve";
  const CliRun r = RunSoftbench("learn-curve round_ball --levels 2 --cycles 1,2 --size 64x48 --epochs 200 --early-stop 50 "
                                "--quiet --out " + out.string(),
                                temp.path() / "log.txt");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"learn_curve.json", "learn_curve_interpolation.png", "learn_curve_extrapolation.png",
                        "learn_curve_grasp.png", "train/dataset.json", "interpolation/dataset.json",
                        "extrapolation/dataset.json", "grasp/dataset.json"}) {
    EXPECT_TRUE(fs::is_regular_file(out / f)) << f;
  }
  const nlohmann::json j = nlohmann::json::parse(ReadFile(out / "learn_curve.json"));
  ASSERT_EQ(j["points"].size(), 6u);  // K = 1, 2 on three test sets
  for (const nlohmann::json& p : j["points"]) {
    EXPECT_GT(p["queries"].get<int>(), 0) << p.dump();
    for (const char* predictor : {"network", "nearest_neighbour", "interpolation", "ridge"}) {
      const double px = p["exact_mean_px"][predictor].get<double>();
      EXPECT_GT(px, 0) << p.dump();
      EXPECT_LT(px, 20) << p.dump();  // a contour on the object, not a wild one
    }
  }
  EXPECT_GT(j["marker_floor_px"]["extrapolation"].get<double>(), 0);
  EXPECT_THAT(r.output, HasSubstr("K    test set"));

  const CliRun bad = RunSoftbench("learn-curve round_ball --levels 2 --cycles 1,3 --out " + (temp.path() / "bad").string(),
                                  temp.path() / "log2.txt");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.output, HasSubstr("--cycles: 3, expected 1..2 (--levels)"));
  EXPECT_FALSE(fs::exists(temp.path() / "bad"));
}

}  // namespace
}  // namespace softbench
