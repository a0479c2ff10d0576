// The camera model (sim/camera_model.h) on synthetic frames: the ideal camera changes nothing; read
// noise has the asked spread; vignetting darkens the corners by the asked share; blur softens an
// edge; JPEG stays close to its input; the same seed and frame give the same bytes; and the scene
// file's camera_model section is read with its preset and checked.
#include "sim/camera_model.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "common/atomic_output.h"
#include "common/error.h"
#include "sim/scene.h"

namespace softbench::sim {
namespace {
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

cv::Mat Grey(int level, int w = 200, int h = 150) { return cv::Mat(h, w, CV_8UC3, cv::Scalar::all(level)); }

TEST(CameraModelTest, IdealCameraLeavesTheFrameAsRendered) {
  cv::Mat frame = Grey(90);
  cv::circle(frame, {60, 60}, 30, cv::Scalar(0, 128, 255), cv::FILLED);
  const cv::Mat before = frame.clone();
  ApplyCameraModel(CameraModelSpec{}, 1.0, 7, 3, &frame);
  EXPECT_EQ(cv::norm(frame, before, cv::NORM_INF), 0.0);
  EXPECT_EQ(CameraModelSummary(CameraModelSpec{}), "");
}

TEST(CameraModelTest, ReadNoiseHasTheAskedSpreadAndNoBias) {
  CameraModelSpec spec;
  spec.read_noise = 8;
  cv::Mat frame = Grey(128, 400, 300);
  ApplyCameraModel(spec, 0, 1, 0, &frame);
  cv::Scalar mean, stddev;
  cv::meanStdDev(frame.reshape(1), mean, stddev);
  EXPECT_NEAR(mean[0], 128.0, 0.1);
  EXPECT_NEAR(stddev[0], 8.0, 0.15);  // 360,000 samples, rounding to integers adds 1/12 to the variance
}

TEST(CameraModelTest, SameSeedAndFrameGiveTheSameBytesAndOtherFramesOtherNoise) {
  CameraModelSpec spec = CameraModelPreset("webcam-like", "test");
  cv::Mat a = Grey(100), b = Grey(100), c = Grey(100);
  ApplyCameraModel(spec, 0.5, 42, 7, &a);
  ApplyCameraModel(spec, 0.5, 42, 7, &b);
  ApplyCameraModel(spec, 0.5, 42, 8, &c);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a, c, cv::NORM_L1), 0.0);
}

TEST(CameraModelTest, VignettingDarkensTheCornersByItsShare) {
  CameraModelSpec spec;
  spec.vignetting = 0.4;
  cv::Mat frame = Grey(200, 201, 151);
  ApplyCameraModel(spec, 0, 1, 0, &frame);
  EXPECT_EQ(frame.at<cv::Vec3b>(75, 100)[1], 200) << "the centre";
  EXPECT_EQ(frame.at<cv::Vec3b>(0, 0)[1], 120) << "a corner: 200 x (1 - 0.4)";
}

TEST(CameraModelTest, BlurSoftensAnEdge) {
  CameraModelSpec spec;
  spec.blur_px = 1.5;
  cv::Mat frame = Grey(40);
  frame(cv::Rect(100, 0, 100, 150)).setTo(cv::Scalar::all(220));
  ApplyCameraModel(spec, 0, 1, 0, &frame);
  const int left = frame.at<cv::Vec3b>(75, 99)[0], right = frame.at<cv::Vec3b>(75, 100)[0];
  EXPECT_GT(left, 40);
  EXPECT_LT(right, 220);
  EXPECT_EQ(frame.at<cv::Vec3b>(75, 20)[0], 40) << "far from the edge nothing changes";
}

TEST(CameraModelTest, JpegStaysCloseToItsInput) {
  CameraModelSpec spec;
  spec.jpeg_quality = 70;
  cv::Mat frame = Grey(60);
  cv::circle(frame, {100, 75}, 40, cv::Scalar(20, 120, 230), cv::FILLED);
  const cv::Mat before = frame.clone();
  ApplyCameraModel(spec, 0, 1, 0, &frame);
  cv::Mat diff;
  cv::absdiff(frame, before, diff);
  const cv::Scalar mean_diff = cv::mean(diff);
  EXPECT_GT(mean_diff[0] + mean_diff[1] + mean_diff[2], 0.0);
  EXPECT_LT(mean_diff[0] + mean_diff[1] + mean_diff[2], 3 * 4.0);
}

TEST(CameraModelTest, PresetsAndUnknownPresetNamed) {
  EXPECT_TRUE(CameraModelPreset("ideal", "s").Ideal());
  EXPECT_EQ(CameraModelPreset("webcam-like", "s").jpeg_quality, 70);
  EXPECT_EQ(CameraModelPreset("flea2-like", "s").jpeg_quality, 0);
  EXPECT_THAT([] { CameraModelPreset("gopro", "scenes/x.json"); },
              ThrowsMessage<InputError>(
                  "scenes/x.json: camera_model.preset = 'gopro', expected ideal, flea2-like or webcam-like"));
}

TEST(CameraModelTest, SceneFileReadsThePresetThenItsOverridesAndChecksRanges) {
  const std::string shipped = ReadFile(DefaultScenesDir() / "round_ball.json");
  EXPECT_TRUE(ParseScene(shipped, "round_ball.json").camera_model.Ideal()) << "off unless asked for";
  const auto with = [&](const std::string& camera_model) {
    return "{\"camera_model\": " + camera_model + ", " + shipped.substr(shipped.find('{') + 1);
  };
  const Scene s = ParseScene(with(R"({"preset": "webcam-like", "jpeg_quality": 90, "read_noise": 8})"), "t.json");
  EXPECT_EQ(s.camera_model.preset, "webcam-like");
  EXPECT_EQ(s.camera_model.jpeg_quality, 90);
  EXPECT_EQ(s.camera_model.read_noise, 8);
  EXPECT_EQ(s.camera_model.blur_px, 1.0) << "from the preset";
  EXPECT_THAT([&] { ParseScene(with(R"({"read_noise": -1})"), "t.json"); },
              ThrowsMessage<InputError>(HasSubstr("camera_model.read_noise = -1, expected in [0, 64] grey levels")));
  EXPECT_THAT([&] { ParseScene(with(R"({"noise": 3})"), "t.json"); },
              ThrowsMessage<InputError>(HasSubstr("unknown field camera_model.noise")));
}

}  // namespace
}  // namespace softbench::sim
