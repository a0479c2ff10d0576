// The pieces of the unseen-force protocol (experiments/unseen_force_comparison.h) on hand-made inputs:
// the unseen levels, the squeezing frames, the query subsample, the frame-0 node pairing and the exact
// boundary of a mask cut into pieces. The whole protocol runs in tests/apps/compare_cli_test.cc.
#include "experiments/unseen_force_comparison.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "common/error.h"
#include "tests/common/matchers.h"

namespace softbench::experiments {
namespace {
using ::testing::DoubleNear;
using ::testing::ElementsAre;

TEST(UnseenPeaksTest, MidpointsBetweenTrainedLevelsAndOneBeyondTheHighest) {
  // Unsorted, with a repeated level: 90, 96, 100 -> 93, 98 and 100 + 0.15 * (100 - 90).
  EXPECT_THAT(UnseenPeaks({100, 90, 96, 90}), ElementsAre(93, 98, DoubleNear(101.5, 1e-12)));
}

TEST(UnseenPeaksTest, OneTrainedLevelGoesFifteenPercentOfItselfBeyond) {
  EXPECT_THAT(UnseenPeaks({80}), ElementsAre(DoubleNear(92, 1e-12)));
  EXPECT_TRUE(UnseenPeaks({}).empty());
}

TEST(JoinDegreesTest, TwoDecimalsCommaSeparated) { EXPECT_EQ(JoinDegrees({88.5, 93.904}), "88.50, 93.90"); }

TEST(SqueezeFramesTest, ContactForceOrEncoderClosureMakesASqueezingFrame) {
  std::vector<dataset::SensorSample> sensors(5);
  std::vector<dataset::StateSample> state(5);
  const double closure[5] = {0, 100, 300, 1000, 0};  // encoder counts, all three fingers alike
  for (int f = 0; f < 5; ++f) sensors[f].finger_counts = {closure[f], closure[f], closure[f]};
  state[1].contact_force_N = {0, kContactForceN * 2, 0};  // touching, hardly closed
  state[4].contact_force_N = {kContactForceN / 2, 0, 0};  // solver noise, open
  // Frame 2 closes 30 % of the range (> kClosureFraction), frame 3 all of it.
  EXPECT_THAT(SqueezeFrames(sensors, state), ElementsAre(1, 2, 3));
}

TEST(SubsampleTest, EvenlySpreadAndNeverMoreThanAsked) {
  const std::vector<int> frames = {10, 11, 12, 13, 14, 15, 16, 17};
  EXPECT_THAT(Subsample(frames, 4), ElementsAre(10, 12, 14, 16));
  EXPECT_EQ(Subsample(frames, 20), frames);
}

TEST(PairByNearestTest, FindsEachModelNodeAmongTheTrackNodesOfTheRestFrame) {
  // Model nodes at (0,0), (10,0), (0,10) in its first training frame; the track has them in another
  // order and 0.5 px off, plus a node far away.
  learning::SampleSet trained;
  trained.node_count = 3;
  trained.frames = {7, 3};  // frame 3 is the rest frame
  trained.inputs = Eigen::MatrixXd::Zero(learning::kInputCount, 2);
  trained.outputs.resize(6, 2);
  trained.outputs.col(0) << 50, 50, 50, 50, 50, 50;
  trained.outputs.col(1) << 0, 0, 10, 0, 0, 10;
  dataset::Track track;
  track.node_count = 4;
  track.frames.push_back({dataset::TrackStatus::kFitted, {{100, 100}, {0.5, 10}, {10.5, 0}, {0.5, 0}}});
  const NodePairing pairing = PairByNearest(trained, track);
  EXPECT_EQ(pairing.method, "nearest in frame 0");
  EXPECT_THAT(pairing.node, ElementsAre(3, 2, 1));
  EXPECT_DOUBLE_EQ(pairing.mean_px, 0.5);
  EXPECT_DOUBLE_EQ(pairing.max_px, 0.5);

  track.frames[0] = {dataset::TrackStatus::kLost, {}};
  EXPECT_THAT([&] { PairByNearest(trained, track); },
              ThrowsMessage<InputError>(HasSubstr("the compare track is lost on frame 0")));
}

TEST(ExactBoundaryTest, EveryPieceOfAMaskCutByAFingerLargestFirst) {
  // A disc cut by a vertical bar (a finger) into a larger left and a smaller right piece.
  cv::Mat mask(60, 80, CV_8U, cv::Scalar(0));
  cv::circle(mask, {40, 30}, 20, cv::Scalar(255), cv::FILLED);
  cv::rectangle(mask, cv::Rect(44, 0, 4, 60), cv::Scalar(0), cv::FILLED);
  const std::vector<dataset::Point2> boundary = ExactBoundary(mask);
  ASSERT_FALSE(boundary.empty());
  EXPECT_LT(boundary.front().x, 44) << "the larger (left) piece comes first";
  int left = 0, right = 0;
  for (const auto& p : boundary) {
    EXPECT_EQ(mask.at<uchar>(static_cast<int>(p.y), static_cast<int>(p.x)), 255) << "on the object: " << p.x << "," << p.y;
    (p.x < 44 ? left : right)++;
  }
  EXPECT_GT(right, 0) << "the right piece is part of the reference too";
  EXPECT_GT(left, right);
  // The second piece starts at its pixel nearest the end of the first (the shortest join).
  const size_t join = static_cast<size_t>(left);
  const auto distance_to_end = [&](const dataset::Point2& p) {
    return std::hypot(p.x - boundary[join - 1].x, p.y - boundary[join - 1].y);
  };
  for (size_t i = join; i < boundary.size(); ++i) EXPECT_LE(distance_to_end(boundary[join]), distance_to_end(boundary[i]));
  EXPECT_TRUE(ExactBoundary(cv::Mat(10, 10, CV_8U, cv::Scalar(0))).empty());
}

}  // namespace
}  // namespace softbench::experiments
