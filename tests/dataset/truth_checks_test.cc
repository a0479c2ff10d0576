// The per-closing strain figure and the squeeze geometry of `softbench check` on hand-made closings
// and a small synthetic dataset with known answers.
#include "dataset/truth_checks.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "common/atomic_output.h"
#include "tests/common/process_temp_dir.h"
#include "tests/dataset/state_csv_columns.h"

namespace softbench::dataset {
namespace {

// Strain follows the force up to its peak, then the contact slides while the force holds and the
// strain falls: the closing's loading is perfectly monotonic although the frames as a whole are not.
TEST(TruthChecksTest, LoadingCorrelationStopsAtThePeakForce) {
  const std::vector<double> force = {0.5, 1.0, 2.0, 3.0, 4.0, 5.0, 4.9, 4.95, 4.9};
  const std::vector<double> strain = {110, 120, 140, 160, 180, 200, 170, 160, 150};
  EXPECT_DOUBLE_EQ(LoadingCorrelation(force, strain), 1.0);
  // A strain that falls while the force rises is anti-correlated.
  const std::vector<double> falling = {200, 180, 160, 140, 120, 100};
  EXPECT_DOUBLE_EQ(LoadingCorrelation({1, 2, 3, 4, 5, 6}, falling), -1.0);
}

TEST(TruthChecksTest, LoadingCorrelationNeedsFiveFramesToThePeak) {
  EXPECT_TRUE(std::isnan(LoadingCorrelation({}, {})));
  EXPECT_TRUE(std::isnan(LoadingCorrelation({1, 2, 3, 4, 1, 1}, {1, 2, 3, 4, 5, 6})));  // peak at frame 4
  EXPECT_FALSE(std::isnan(LoadingCorrelation({1, 2, 3, 4, 5, 1}, {1, 2, 3, 4, 5, 6})));
}

// A contact pixel `radius` px from `centre` at `angle_deg` (measured from +x towards +y, i.e. down).
Point2 AtAngle(const Point2& centre, double radius, double angle_deg) {
  const double a = angle_deg * M_PI / 180;
  return {centre.x + radius * std::cos(a), centre.y + radius * std::sin(a)};
}

constexpr double kPress_N = 1.0;
const Point2 kCentre{20, 20};

TEST(TruthChecksTest, SqueezeFromThreeSidesEnclosesTheCentroid) {
  const SqueezeGeometry g = MeasureSqueeze(
      {AtAngle(kCentre, 8, 90), AtAngle(kCentre, 8, 210), AtAngle(kCentre, 8, 330)}, {kPress_N, kPress_N, kPress_N}, kCentre);
  EXPECT_EQ(g.pressing, 3);
  EXPECT_TRUE(g.centroid_inside);
  EXPECT_NEAR(g.max_gap_deg, 120, 1e-9);
}

TEST(TruthChecksTest, SqueezeFromOneSideLeavesTheCentroidOutside) {
  // Contacts at 0, 40 and 80 degrees: the widest gap runs from 80 round to 360.
  const SqueezeGeometry g = MeasureSqueeze(
      {AtAngle(kCentre, 8, 0), AtAngle(kCentre, 8, 40), AtAngle(kCentre, 8, 80)}, {kPress_N, kPress_N, kPress_N}, kCentre);
  EXPECT_FALSE(g.centroid_inside);
  EXPECT_NEAR(g.max_gap_deg, 280, 1e-9);
  // Near the ±180 degree seam: 170, -170 and -90; the gap across it is 20, from -90 to 170 it is 260.
  EXPECT_NEAR(MeasureSqueeze({AtAngle(kCentre, 8, 170), AtAngle(kCentre, 8, -170), AtAngle(kCentre, 8, -90)},
                             {kPress_N, kPress_N, kPress_N}, kCentre)
                  .max_gap_deg,
              260, 1e-9);
}

TEST(TruthChecksTest, SqueezeCountsOnlyFingersThatPress) {
  const std::array<Point2, 3> around = {AtAngle(kCentre, 8, 90), AtAngle(kCentre, 8, 210), AtAngle(kCentre, 8, 330)};
  // Two fingers opposite each other: 180 degrees each way, and no triangle.
  const SqueezeGeometry two = MeasureSqueeze({AtAngle(kCentre, 8, 0), AtAngle(kCentre, 8, 180), kCentre},
                                             {kPress_N, kPress_N, 0.05}, kCentre);
  EXPECT_EQ(two.pressing, 2);
  EXPECT_FALSE(two.centroid_inside);
  EXPECT_NEAR(two.max_gap_deg, 180, 1e-9);
  const SqueezeGeometry one = MeasureSqueeze(around, {0, kPress_N, 0}, kCentre);
  EXPECT_EQ(one.pressing, 1);
  EXPECT_DOUBLE_EQ(one.max_gap_deg, 360);
  EXPECT_DOUBLE_EQ(MeasureSqueeze(around, {0, 0, 0}, kCentre).max_gap_deg, 360);
}

// A synthetic 7-frame dataset of a still disc centred at kCentre: closing 1 (frames 1-2) presses it
// from three sides, closing 2 (frames 4-5) from one side, closing 3 (frame 6) never reaches it.
class SqueezeDatasetTest : public ::testing::Test {
 protected:
  static constexpr int kFrames = 7, kSize = 40;

  void SetUp() override {
    const DatasetPaths paths{dir_.path()};
    std::filesystem::create_directories(paths.Markers().parent_path());
    DatasetInfo info;
    info.scene = info.object = "disc";
    info.fps = 30;
    info.width = info.height = kSize;
    info.frame_count = kFrames;
    WriteFileAtomically(paths.Info(), InfoToJson(info));
    std::vector<SensorSample> sensors(kFrames);
    for (int i = 0; i < kFrames; ++i) sensors[i].frame = i;
    WriteFileAtomically(paths.Sensors(), SensorsToCsv(sensors));
    WriteFileAtomically(paths.Markers(), "frame,id,x,y,visible\n");
    cv::Mat disc(kSize, kSize, CV_8U, cv::Scalar(0)), frame(kSize, kSize, CV_8UC3, cv::Scalar(90, 90, 90));
    cv::circle(disc, cv::Point(20, 20), 8, cv::Scalar(255), cv::FILLED);
    frame.setTo(cv::Scalar(0, 128, 255), disc);
    for (int i = 0; i < kFrames; ++i) {
      for (const auto& path : {paths.Mask(i), paths.Silhouette(i)}) WriteImage(path, disc);
      WriteImage(paths.Frame(i), frame);
    }
    state_.resize(kFrames);
    for (int i = 0; i < kFrames; ++i) {
      state_[i].frame = i;
      state_[i].has_object_contacts = true;
      state_[i].palm_force_N = 0.1 * i;
      if (i != 0 && i != 3) state_[i].proximal_rad = {0.5, 0.5, 0.5};
    }
    Press(1, {90, 210, 330}, 0.5);
    Press(2, {90, 210, 330}, 1.0);  // peak of closing 1: around the centroid
    Press(4, {0, 40, 80}, 2.0);     // peak of closing 2: all on one side
    Press(5, {0, 40, 80}, 0.5);
    state_csv_ = StateToCsv(state_);
  }

  void Press(int frame, const std::array<double, 3>& angles_deg, double force_N) {
    for (int f = 0; f < 3; ++f) {
      state_[frame].contact_px[f] = AtAngle(kCentre, 8, angles_deg[f]);
      state_[frame].finger_object_force_N[f] = force_N;
    }
  }

  static void WriteImage(const std::filesystem::path& path, const cv::Mat& image) {
    std::filesystem::create_directories(path.parent_path());
    ASSERT_TRUE(cv::imwrite(path.string(), image));
  }

  TruthReport CheckWithState(const std::string& csv) {
    WriteFileAtomically(DatasetPaths{dir_.path()}.State(), csv);
    return CheckTruth(dir_.path());
  }

  ProcessTempDir dir_{"softbench_truth_checks_test_"};
  std::vector<StateSample> state_;
  std::string state_csv_;
};

TEST_F(SqueezeDatasetTest, ReportsTheWorstClosing) {
  const TruthReport r = CheckWithState(state_csv_);
  EXPECT_TRUE(r.grasp_contacts_measured);
  EXPECT_EQ(r.squeeze_closings, 2);  // closing 3 never reached the object
  EXPECT_EQ(r.squeeze_centroid_inside, 1);
  EXPECT_EQ(r.squeeze_first_outside_frame, 4);
  EXPECT_NEAR(r.squeeze_max_gap_deg, 280, 1e-5);  // pixels kept to 9 digits in the CSV
  EXPECT_EQ(r.squeeze_max_gap_frame, 4);
  EXPECT_NEAR(r.palm_force_max_N, 0.6, 1e-9);
  EXPECT_THAT(r.ToText(), ::testing::HasSubstr("squeeze at peak force       centroid inside the 3 contacts in 1 of 2 "
                                               "closings (first outside: peak frame 4); widest gap 280.0 deg (frame 4); "
                                               "palm force max 0.60 N\n"));
  EXPECT_THAT(r.ToJson(), ::testing::HasSubstr("\"squeeze_centroid_inside_every_closing\": false"));
  EXPECT_THAT(r.ToJson(), ::testing::HasSubstr("\"squeeze_first_outside_frame\": 4"));
}

TEST_F(SqueezeDatasetTest, AllClosingsAroundTheCentroid) {
  Press(4, {90, 210, 330}, 2.0);
  Press(5, {90, 210, 330}, 0.5);
  const TruthReport r = CheckWithState(StateToCsv(state_));
  EXPECT_EQ(r.squeeze_centroid_inside, 2);
  EXPECT_EQ(r.squeeze_first_outside_frame, -1);
  EXPECT_NEAR(r.squeeze_max_gap_deg, 120, 1e-5);
  EXPECT_THAT(r.ToJson(), ::testing::HasSubstr("\"squeeze_centroid_inside_every_closing\": true"));
}

// Deformation is shape change only: an oval that comes back turned by 25 deg and moved by (2, 1) px
// after the hand opens is not deformed, while its squeezed frames are.
TEST_F(SqueezeDatasetTest, AnObjectTurnedAndMovedAfterReleaseIsNotDeformed) {
  const DatasetPaths paths{dir_.path()};
  auto oval = [](cv::Point centre, cv::Size axes, double angle_deg) {
    cv::Mat m(kSize, kSize, CV_8U, cv::Scalar(0));
    cv::ellipse(m, centre, axes, angle_deg, 0, 360, cv::Scalar(255), cv::FILLED);
    return m;
  };
  const cv::Mat rest = oval({20, 20}, {12, 6}, 0), squeezed = oval({20, 20}, {9, 8}, 0),
                turned = oval({22, 21}, {12, 6}, 25);
  for (int i = 0; i < kFrames; ++i) {
    const cv::Mat& m = i == 0 ? rest : i == 3 ? turned : squeezed;  // frame 3 is the open hand
    cv::Mat frame(kSize, kSize, CV_8UC3, cv::Scalar(90, 90, 90));
    frame.setTo(cv::Scalar(0, 128, 255), m);
    for (const auto& path : {paths.Mask(i), paths.Silhouette(i)}) WriteImage(path, m);
    WriteImage(paths.Frame(i), frame);
  }
  const TruthReport r = CheckWithState(state_csv_);
  EXPECT_EQ(r.rest_width_px, 13);
  EXPECT_GE(r.max_deformation_px, 3);  // the squeeze: 12 -> 9 px half-length
  // What is left is the rasterisation of the turned oval, at most a pixel's diagonal; aligned by the
  // centroid alone, its ends would lie ~5 px from the rest outline.
  EXPECT_LE(r.final_deformation_frac * r.rest_width_px, std::sqrt(2.0) + 1e-9);
}

TEST_F(SqueezeDatasetTest, OlderStateWithoutContactColumnsChecksFine) {
  const TruthReport r = CheckWithState(StateCsvBeforeContacts(state_csv_));
  EXPECT_FALSE(r.grasp_contacts_measured);
  EXPECT_EQ(r.frames, kFrames);
  EXPECT_THAT(r.ToText(), ::testing::HasSubstr("squeeze at peak force       not measured"));
  EXPECT_THAT(r.ToJson(), ::testing::HasSubstr("\"squeeze_closings\": null"));
  EXPECT_THAT(r.ToJson(), ::testing::HasSubstr("\"palm_force_max_N\": null"));
}

}  // namespace
}  // namespace softbench::dataset
