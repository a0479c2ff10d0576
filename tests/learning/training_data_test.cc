#include "learning/training_data.h"

#include <algorithm>
#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/atomic_output.h"
#include "common/error.h"
#include "tests/common/matchers.h"
#include "tests/common/process_temp_dir.h"
#include "tests/learning/synthetic_contours.h"

namespace softbench::learning {
namespace {
namespace fs = std::filesystem;
using ::testing::StrEq;

// A per-process folder (other build trees may run the same tests at the same time), removed at exit.
const fs::path& TestRoot() {
  static const ProcessTempDir root("softbench_training_data_test_");
  return root.path();
}

fs::path WriteDataset(const std::string& name, const testing::SyntheticRecording& r) {
  const fs::path dir = TestRoot() / name;
  testing::WriteRecordingDataset(dir, r);
  return dir;
}

TEST(TrainingDataTest, SplitsByCycleWithoutSharingACycle) {
  testing::SyntheticRecording r = testing::MakeRecording(400, 8, 6);
  r.track.frames[10] = {dataset::TrackStatus::kLost, {}};
  const fs::path dir = WriteDataset("cycle", r);
  const TrainTestSets sets = LoadTrainTestSets(dir, dir / "track.csv", SplitMode::kCycle, 4);
  EXPECT_EQ(sets.info.object, "synthetic_ball");
  EXPECT_EQ(sets.lost_frames, 1);
  EXPECT_EQ(sets.all.size(), 399);
  EXPECT_EQ(sets.train.size() + sets.test.size(), 399);
  // Whole cycles of 50 frames: the test set is a multiple of a cycle, less the lost frame if its
  // cycle is among them.
  const int t = sets.test.size();
  EXPECT_TRUE(t % 50 == 0 || (t + 1) % 50 == 0) << t;
}

TEST(TrainingDataTest, RebuildsTheSetsAModelWasTrainedOnAndNoticesAChangedDataset) {
  const fs::path dir = WriteDataset("rebuild", testing::MakeRecording(200, 4, 6));
  const TrainTestSets sets = LoadTrainTestSets(dir, dir / "track.csv", SplitMode::kRandom, 9);
  TrainOptions options;
  options.hidden = 5;
  options.scg.max_epochs = 2;
  options.seed = 9;
  ContourModel model = TrainContourModel(sets.train, sets.test, options).model;
  model.training.dataset = dir.string();
  model.training.track = (dir / "track.csv").string();
  model.training.split = "random";
  const TrainTestSets again = LoadTrainTestSetsOf(model, "m.json");
  EXPECT_EQ(again.split.test, sets.split.test);
  EXPECT_EQ(again.train.inputs, sets.train.inputs);

  WriteDataset("rebuild", testing::MakeRecording(180, 4, 6));
  EXPECT_THAT([&] { LoadTrainTestSetsOf(model, "m.json"); },
              ThrowsMessage<InputError>(AllOf(HasSubstr("model m.json was trained on 150 + 50 samples of"),
                                              HasSubstr("the dataset now gives 135 + 45"))));
}

TEST(TrainingDataTest, ReadsExactMarkersAsAPerfectTrack) {
  testing::SyntheticRecording r = testing::MakeRecording(100, 2, 4);
  std::vector<std::vector<dataset::LabeledPoint>> markers(100);
  for (int f = 0; f < 100; ++f) {
    // Written in reverse id order: the track must still put marker 0 at node 0.
    for (int k = 3; k >= 0; --k) markers[f].push_back({10 + k, r.track.frames[f].nodes[k], k != 2});
  }
  const fs::path dir = WriteDataset("markers", r);
  fs::create_directories(dir / "truth");
  WriteFileAtomically(dir / "truth" / "markers.csv", dataset::LabeledPointsToCsv(markers));
  const TrainTestSets sets = LoadTrainTestSets(dir, dir / "truth" / "markers.csv", SplitMode::kRandom, 1);
  EXPECT_EQ(sets.all.node_count, 4);
  EXPECT_EQ(sets.all.size(), 100);
  // The CSV keeps 9 significant digits (common/csv.h): 1e-6 px.
  EXPECT_NEAR(sets.all.outputs(2, 5), r.track.frames[sets.all.frames[5]].nodes[1].x, 1e-5);

  markers[7].pop_back();
  EXPECT_THAT([&] { TrackFromMarkers(markers, "m.csv"); },
              ThrowsMessage<InputError>(HasSubstr("m.csv: frame 7 has 3 points with other ids than frame 0's 4")));
}

TEST(TrainingDataTest, AppendsGridPointsAsExtraNodes) {
  testing::SyntheticRecording r = testing::MakeRecording(60, 2, 4);
  r.track.frames[3] = {dataset::TrackStatus::kLost, {}};
  std::vector<std::vector<dataset::LabeledPoint>> grid(60);
  for (int f = 0; f < 60; ++f) {
    grid[f] = {{0, {100.0 + f, 50.0}, true}, {1, {120.0, 60.0 + f}, false}};
  }
  const fs::path dir = WriteDataset("grid", r);
  fs::create_directories(dir / "truth");
  WriteFileAtomically(dir / "truth" / "grid.csv", dataset::LabeledPointsToCsv(grid));
  const TrainTestSets sets = LoadTrainTestSets(dir, dir / "track.csv", SplitMode::kRandom, 1,
                                               kTestFraction, dir / "truth" / "grid.csv");
  EXPECT_EQ(sets.all.node_count, 6);
  EXPECT_EQ(sets.all.size(), 59);  // frame 3 is lost in the contour track
  EXPECT_DOUBLE_EQ(sets.all.outputs(8, 0), 100.0);   // node 4 x, frame 0
  EXPECT_DOUBLE_EQ(sets.all.outputs(11, 4), 65.0);   // node 5 y, sample 4 = frame 5

  grid.pop_back();
  WriteFileAtomically(dir / "truth" / "grid.csv", dataset::LabeledPointsToCsv(grid));
  EXPECT_THROW(LoadTrainTestSets(dir, dir / "track.csv", SplitMode::kRandom, 1, kTestFraction,
                                 dir / "truth" / "grid.csv"),
               InputError);
}

TEST(TrainingDataTest, RejectsAnUnknownSplitMode) {
  EXPECT_THAT([&] { ParseSplitMode("frames"); },
              ThrowsMessage<InputError>(StrEq("split = 'frames', expected 'random' or 'cycle'")));
}

TEST(TrainingDataTest, LeavesOutTheFirstSqueezeCyclesAndRebuildsThemFromTheModel) {
  const testing::SyntheticRecording r = testing::MakeRecording(200, 4, 6);
  const fs::path dir = WriteDataset("skip", r);
  const TrainTestSets all = LoadTrainTestSets(dir, dir / "track.csv", SplitMode::kRandom, 3);
  const TrainTestSets sets = LoadTrainTestSets(dir, dir / "track.csv", SplitMode::kRandom, 3, kTestFraction, {}, 1);
  const std::vector<int> cycle = DetectSqueezeCycles(r.sensors);
  const int first_cycle_frames = static_cast<int>(std::count(cycle.begin(), cycle.end(), 0));
  EXPECT_GT(first_cycle_frames, 0);
  EXPECT_EQ(sets.skipped_frames, first_cycle_frames);
  EXPECT_EQ(sets.all.size(), all.all.size() - first_cycle_frames);
  for (int f : sets.all.frames) EXPECT_GE(cycle[f], 1) << "frame " << f;
  EXPECT_EQ(sets.train.size() + sets.test.size(), sets.all.size());
  // The model remembers it, so compare rebuilds the same sets.
  TrainOptions options;
  options.hidden = 5;
  options.scg.max_epochs = 2;
  ContourModel model = TrainContourModel(sets.train, sets.test, options).model;
  model.training.dataset = dir.string();
  model.training.track = (dir / "track.csv").string();
  model.training.split = "random";
  model.training.seed = 3;
  model.training.skip_cycles = 1;
  EXPECT_EQ(LoadTrainTestSetsOf(model, "m.json").train.frames, sets.train.frames);
  // Every cycle left out: an error naming the count, not an empty training set.
  EXPECT_THAT([&] { LoadTrainTestSets(dir, dir / "track.csv", SplitMode::kRandom, 3, kTestFraction, {}, 99); },
              ThrowsMessage<InputError>(HasSubstr("leaving out the first 99 squeeze cycle(s) leaves 0 usable frames")));
}

}  // namespace
}  // namespace softbench::learning
