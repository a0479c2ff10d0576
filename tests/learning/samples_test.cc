#include "learning/samples.h"

#include <algorithm>
#include <set>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/error.h"
#include "tests/learning/synthetic_contours.h"

namespace softbench::learning {
namespace {
using ::testing::HasSubstr;
using ::testing::StrEq;
using ::testing::ThrowsMessage;

TEST(SamplesTest, PairsFramesAndSkipsLostOnes) {
  testing::SyntheticRecording r = testing::MakeRecording(20, 2, 5);
  r.track.frames[3] = {dataset::TrackStatus::kLost, {}};
  r.track.frames[4].status = dataset::TrackStatus::kHeld;
  const SampleSet s = BuildSamples(r.sensors, r.track);
  EXPECT_EQ(s.size(), 19);
  EXPECT_EQ(s.node_count, 5);
  EXPECT_EQ(s.inputs.rows(), 6);
  EXPECT_EQ(s.outputs.rows(), 10);
  EXPECT_EQ(std::count(s.frames.begin(), s.frames.end(), 3), 0);
  EXPECT_EQ(s.frames[3], 4);  // the held frame is used
  EXPECT_DOUBLE_EQ(s.inputs(3, 0), r.sensors[0].strain_counts[0]);
  EXPECT_DOUBLE_EQ(s.outputs(3, 0), r.track.frames[0].nodes[1].y);
}

TEST(SamplesTest, RejectsTrackAndSensorsOfDifferentLengths) {
  testing::SyntheticRecording r = testing::MakeRecording(20, 2, 5);
  r.sensors.pop_back();
  EXPECT_THAT([&] { BuildSamples(r.sensors, r.track, "d/sensors.csv", "d/track.csv"); },
              ThrowsMessage<InputError>(StrEq("d/track.csv has 20 frames, d/sensors.csv has 19")));
}

TEST(SamplesTest, RejectsATrackWhoseFramesAreAllLost) {
  testing::SyntheticRecording r = testing::MakeRecording(4, 1, 5);
  for (auto& f : r.track.frames) f = {dataset::TrackStatus::kLost, {}};
  EXPECT_THAT([&] { BuildSamples(r.sensors, r.track); },
              ThrowsMessage<InputError>(HasSubstr("no usable frame (all 4 frames are lost)")));
}

TEST(SamplesTest, DetectsEverySqueezeCycle) {
  const testing::SyntheticRecording r = testing::MakeRecording(600, 6, 5);
  const std::vector<int> cycle = DetectSqueezeCycles(r.sensors);
  ASSERT_EQ(cycle.size(), 600u);
  EXPECT_EQ(*std::max_element(cycle.begin(), cycle.end()), 5);
  EXPECT_TRUE(std::is_sorted(cycle.begin(), cycle.end()));
  // Boundaries fall where the hand is most open: at the period boundaries (±2 frames of jitter).
  for (int c = 1; c < 6; ++c) {
    const int first = static_cast<int>(std::find(cycle.begin(), cycle.end(), c) - cycle.begin());
    EXPECT_NEAR(first, 100 * c, 3) << "cycle " << c;
  }
}

TEST(SamplesTest, AStillHandIsOneCycle) {
  std::vector<dataset::SensorSample> sensors(10);
  const std::vector<int> cycle = DetectSqueezeCycles(sensors);
  EXPECT_EQ(std::set<int>(cycle.begin(), cycle.end()).size(), 1u);
}

TEST(SamplesTest, RandomSplitIsQuarterTestSeededAndDisjoint) {
  const Split a = SplitRandom(1000, 0.25, 5);
  EXPECT_EQ(a.test.size(), 250u);
  EXPECT_EQ(a.train.size(), 750u);
  std::set<int> all(a.train.begin(), a.train.end());
  all.insert(a.test.begin(), a.test.end());
  EXPECT_EQ(all.size(), 1000u);
  EXPECT_EQ(SplitRandom(1000, 0.25, 5).test, a.test);
  EXPECT_NE(SplitRandom(1000, 0.25, 6).test, a.test);
}

TEST(SamplesTest, CycleSplitKeepsWholeCyclesOut) {
  const testing::SyntheticRecording r = testing::MakeRecording(800, 8, 5);
  const std::vector<int> cycle = DetectSqueezeCycles(r.sensors);
  const Split split = SplitByCycle(cycle, 0.25, 3);
  EXPECT_EQ(split.test.size(), 200u);  // two of eight equal cycles
  std::set<int> train_cycles, test_cycles;
  for (int s : split.train) train_cycles.insert(cycle[s]);
  for (int s : split.test) test_cycles.insert(cycle[s]);
  for (int c : test_cycles) EXPECT_EQ(train_cycles.count(c), 0u) << "cycle " << c << " in both";
}

TEST(SamplesTest, CycleSplitNeedsTwoCycles) {
  EXPECT_THAT([&] { SplitByCycle(std::vector<int>(50, 0), 0.25, 1); },
              ThrowsMessage<InputError>(HasSubstr("found 1 squeeze cycle(s), expected at least 2")));
}

}  // namespace
}  // namespace softbench::learning
