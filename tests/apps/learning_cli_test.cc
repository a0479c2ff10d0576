// The train, predict and models subcommands, run in-process through CLI11 (apps/cmd_learning.cc is
// compiled into this test), and through the built `softbench` program when it exists, which maps
// InputError to "error: …" and exit code 2.
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <array>
#include <functional>
#include <regex>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "apps/commands.h"
#include "common/atomic_output.h"
#include "common/csv.h"
#include "common/error.h"
#include "dataset/dataset.h"
#include "learning/model_store.h"
#include "learning/training_data.h"
#include "tests/apps/in_process_cli.h"
#include "tests/common/process_temp_dir.h"
#include "tests/learning/synthetic_contours.h"

namespace softbench::apps {
namespace {
namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;

constexpr int kNodes = 10;

// A per-process folder (other build trees may run the same tests at the same time), removed at exit.
const fs::path& TestRoot() {
  static const ProcessTempDir root("softbench_learning_cli_test_");
  return root.path();
}

// A dataset folder (dataset.json, sensors.csv, track.csv) of a synthetic 8-cycle recording.
fs::path MakeDataset(const std::string& name,
                     const std::function<void(learning::testing::SyntheticRecording*)>& edit = {}) {
  const fs::path dir = TestRoot() / name;
  learning::testing::SyntheticRecording r = learning::testing::MakeRecording(400, 8, kNodes);
  if (edit) edit(&r);
  learning::testing::WriteRecordingDataset(dir, r, {300, 300, 159.5, 119.5});
  return dir;
}

// `softbench ARGS` in-process: its stdout; InputError propagates.
std::string RunSoftbench(const std::vector<std::string>& args) { return RunInProcess(AddLearningCommands, args); }

// The InputError message of `softbench ARGS`, or "" when it succeeds.
std::string ErrorOf(const std::vector<std::string>& args) { return InputErrorOf(AddLearningCommands, args); }

// The error of predict with `model` at p = 1,2,3 and f = 4,5,6, and the arguments `more`.
std::string PredictErrorOf(const fs::path& model, const std::vector<std::string>& more = {}) {
  std::vector<std::string> args = {"predict", model.string(), "--p", "1,2,3", "--f", "4,5,6"};
  args.insert(args.end(), more.begin(), more.end());
  return ErrorOf(args);
}

const fs::path& TrainedModel() {
  static const fs::path model = [] {
    const fs::path dir = MakeDataset("trained");
    RunSoftbench({"train", dir.string(), "--epochs", "300", "--hidden", "20", "--split", "cycle", "--out",
         (dir / "model.json").string()});
    return dir / "model.json";
  }();
  return model;
}

TEST(LearningCliTest, TrainWritesAModelAndReportsBothErrors) {
  const fs::path dir = MakeDataset("train");
  const std::string out = RunSoftbench({"train", dir.string(), "--track", "track.csv", "--epochs", "200",
                               "--hidden", "16", "--seed", "3", "--out", (dir / "m.json").string()});
  EXPECT_THAT(out, HasSubstr("samples: 300 train, 100 test (split random, seed 3)"));
  EXPECT_THAT(out, HasSubstr("train MSE "));
  EXPECT_THAT(out, HasSubstr(", test MSE "));
  const learning::ContourModel m = learning::LoadModel(dir / "m.json", kNodes);
  EXPECT_EQ(m.object, "synthetic_ball");
  EXPECT_EQ(m.network.shape().hidden, 16);
  EXPECT_EQ(m.training.seed, 3u);
  EXPECT_EQ(m.training.epochs, 200);
  EXPECT_LT(m.training.train_mse, 1e-2);
  // The provenance is enough to rebuild the very training set (what compare needs for its baselines).
  EXPECT_TRUE(fs::path(m.training.dataset).is_absolute());
  const learning::TrainTestSets sets = learning::LoadTrainTestSetsOf(m, "m.json");
  EXPECT_EQ(sets.train.size(), 300);
  EXPECT_EQ(sets.test.size(), 100);
}

TEST(LearningCliTest, ResampleStoresTheResamplingAndPredictWritesItsNodeCount) {
  const fs::path dir = MakeDataset("resample");
  const std::string out = RunSoftbench({"train", dir.string(), "--epochs", "100", "--hidden", "8", "--resample",
                                        "angle", "--resample-points", "16", "--out", (dir / "m.json").string()});
  EXPECT_THAT(out, HasSubstr("contours resampled (angle): 10 of 10 track nodes -> 16 nodes about the centre"));
  const learning::ContourModel m = learning::LoadModel(dir / "m.json", 16);
  EXPECT_EQ(m.resampling.mode, learning::ResampleMode::kAngle);
  EXPECT_EQ(m.resampling.input_nodes, kNodes);
  // The rebuilt sets are resampled with the stored centre: the very training targets.
  const learning::TrainTestSets sets = learning::LoadTrainTestSetsOf(m, "m.json");
  EXPECT_EQ(sets.all.node_count, 16);
  EXPECT_NEAR(learning::NormalizedMse(m, sets.train), m.training.train_mse, 1e-9 * m.training.train_mse);
  RunSoftbench({"predict", (dir / "m.json").string(), "--p", "1300,1310,1320", "--f", "204,160,171", "--out",
                (dir / "c.csv").string()});
  EXPECT_EQ(ReadCsv(dir / "c.csv", {"node", "x", "y"}).rows.size(), 16u);
}

TEST(LearningCliTest, PredictWritesOneContourForOneReading) {
  const fs::path out = TrainedModel().parent_path() / "contour.csv";
  RunSoftbench({"predict", TrainedModel().string(), "--p", "1300,1310,1320", "--f", "204,160,171", "--out",
       out.string()});
  const CsvTable t = ReadCsv(out, {"node", "x", "y"});
  ASSERT_EQ(t.rows.size(), static_cast<size_t>(kNodes));
  EXPECT_EQ(t.rows[3][0], 3);
}

TEST(LearningCliTest, PredictTakesARecordedFramesReadingAndDrawsItOverTheFrame) {
  const fs::path dir = TrainedModel().parent_path();
  const fs::path model = TrainedModel();
  // Frame 10's reading from the dataset: the same contour as the same numbers given by hand.
  const dataset::SensorSample s = dataset::ReadSensors(dir / "sensors.csv", 400)[10];
  const auto triple = [](const std::array<double, 3>& v) {
    return FormatCsvNumber(v[0]) + "," + FormatCsvNumber(v[1]) + "," + FormatCsvNumber(v[2]);
  };
  RunSoftbench({"predict", model.string(), "--dataset", dir.string(), "--frame", "10", "--out",
                (dir / "from_frame.csv").string()});
  RunSoftbench({"predict", model.string(), "--p", triple(s.finger_counts), "--f", triple(s.strain_counts), "--out",
                (dir / "by_hand.csv").string()});
  EXPECT_EQ(ReadFile(dir / "from_frame.csv"), ReadFile(dir / "by_hand.csv"));

  // --picture: the frame with the predicted contour drawn (a recording: no exact contour to add).
  const std::string info = ReadFile(dir / "dataset.json");
  ASSERT_THAT(info, HasSubstr("\"has_truth\": true"));
  WriteFileAtomically(dir / "dataset.json",
                      std::regex_replace(info, std::regex("\"has_truth\": true"), "\"has_truth\": false"));
  fs::create_directories(dir / "frames");
  cv::imwrite((dir / "frames" / dataset::FrameFileName(10)).string(), cv::Mat(240, 320, CV_8UC3, cv::Scalar(40, 40, 40)));
  const fs::path picture = dir / "predicted.png";
  const std::string out = RunSoftbench({"predict", model.string(), "--dataset", dir.string(), "--frame", "10",
                                        "--picture", picture.string()});
  WriteFileAtomically(dir / "dataset.json", info);
  EXPECT_THAT(out, HasSubstr("picture: " + picture.string()));
  const cv::Mat drawn = cv::imread(picture.string());
  ASSERT_EQ(drawn.size(), cv::Size(640, 480)) << "a 320-px frame is drawn twice as large";
  cv::Mat magenta;
  cv::inRange(drawn, cv::Scalar(200, 0, 200), cv::Scalar(255, 80, 255), magenta);
  EXPECT_GT(cv::countNonZero(magenta), 100) << "the predicted contour";

  EXPECT_THAT(ErrorOf({"predict", model.string(), "--dataset", dir.string(), "--frame", "400"}),
              HasSubstr("--frame = 400, expected 0..399"));
  EXPECT_THAT(ErrorOf({"predict", model.string(), "--dataset", dir.string()}), HasSubstr("--dataset needs --frame N"));
  EXPECT_THAT(PredictErrorOf(model, {"--picture", picture.string()}),
              HasSubstr("--picture needs --dataset and --frame"));
  EXPECT_THAT(ErrorOf({"predict", model.string(), "--dataset", dir.string(), "--frame", "10", "--picture",
                       (dir / "sensors.csv").string()}),
              HasSubstr("a command never overwrites what it reads"));
}

TEST(LearningCliTest, PredictReadsManyRowsFromACsv) {
  const fs::path dir = TrainedModel().parent_path();
  const std::string text = RunSoftbench({"predict", TrainedModel().string(), "--csv", (dir / "sensors.csv").string()});
  const CsvTable t = ParseCsv(text, "stdout", {"frame", "node", "x", "y"});
  EXPECT_EQ(t.rows.size(), static_cast<size_t>(400 * kNodes));
}

TEST(LearningCliTest, ModelsListsOneLinePerModelFile) {
  const std::string out = RunSoftbench({"models", TrainedModel().parent_path().string()});
  EXPECT_THAT(out, StartsWith("model.json  object=synthetic_ball nodes=10 hidden=20 epochs=300"));
}

TEST(LearningCliTest, RejectsTrackAndSensorsOfDifferentLengths) {
  const fs::path dir = MakeDataset("lengths", [](learning::testing::SyntheticRecording* r) {
    r->track.frames.pop_back();
  });
  EXPECT_THAT(ErrorOf({"train", dir.string()}), HasSubstr("track.csv has 399 frames, " +
                                                          (dir / "sensors.csv").string() + " has 400"));
}

TEST(LearningCliTest, CycleSplitNeedsTwoSqueezeCycles) {
  const fs::path dir = MakeDataset("one_cycle", [](learning::testing::SyntheticRecording* r) {
    *r = learning::testing::MakeRecording(120, 1, kNodes);
  });
  EXPECT_THAT(ErrorOf({"train", dir.string(), "--split", "cycle"}),
              HasSubstr("data split by cycle: found 1 squeeze cycle(s), expected at least 2"));
}

TEST(LearningCliTest, RejectsAConstantSensorColumn) {
  const fs::path dir = MakeDataset("constant", [](learning::testing::SyntheticRecording* r) {
    for (auto& s : r->sensors) s.strain_counts[2] = 171;
  });
  EXPECT_THAT(ErrorOf({"train", dir.string(), "--epochs", "1"}),
              HasSubstr("training inputs: variable f3 is constant (= 171 in all 300 samples)"));
  // --allow-constant maps it to 0.5 instead.
  EXPECT_EQ(ErrorOf({"train", dir.string(), "--epochs", "1", "--allow-constant", "--out",
                     (dir / "m.json").string()}),
            "");
}

TEST(LearningCliTest, RejectsANaNSensorValue) {
  const fs::path dir = MakeDataset("nan");
  std::string sensors = ReadFile(dir / "sensors.csv");
  const size_t line = sensors.find('\n', sensors.find('\n') + 1);  // end of the first data row
  sensors.replace(sensors.rfind(',', line) + 1, line - sensors.rfind(',', line) - 1, "nan");
  WriteFileAtomically(dir / "sensors.csv", sensors);
  EXPECT_THAT(ErrorOf({"train", dir.string()}), HasSubstr("line 2: column f3 = 'nan', expected a finite number"));
}

TEST(LearningCliTest, RejectsAPWithTwoValues) {
  EXPECT_EQ(ErrorOf({"predict", TrainedModel().string(), "--p", "1200,1300", "--f", "204,160,171"}),
            "--p = '1200,1300': expected 3 comma-separated values (P1,P2,P3 finger encoder counts), got 2");
  EXPECT_THAT(ErrorOf({"predict", TrainedModel().string(), "--p", "1200,x,1300", "--f", "204,160,171"}),
              HasSubstr("'x' is not a finite number"));
  EXPECT_THAT(ErrorOf({"predict", TrainedModel().string(), "--p", "1200,1300,1250"}),
              HasSubstr("--f is missing"));
}

TEST(LearningCliTest, RejectsTruncatedOtherVersionAndOtherNodeCountModels) {
  const fs::path dir = TrainedModel().parent_path();
  const std::string text = ReadFile(TrainedModel());
  WriteFileAtomically(dir / "cut.json.bad", text.substr(0, text.size() - 40));
  EXPECT_THAT(PredictErrorOf(dir / "cut.json.bad"), HasSubstr("cut.json.bad: not valid JSON ("));
  // The error of predict with the model `text` with `from` replaced by `to`, written to `name`.
  const auto error_with = [&](const std::string& name, const std::string& from, const std::string& to) {
    std::string changed = text;
    changed.replace(changed.find(from), from.size(), to);
    WriteFileAtomically(dir / name, changed);
    return PredictErrorOf(dir / name);
  };
  EXPECT_THAT(error_with("v9.json.bad", "\"version\": 1", "\"version\": 9"), HasSubstr("v9.json.bad: version = 9, expected 1"));
  EXPECT_THAT(PredictErrorOf(TrainedModel(), {"--nodes", "12"}), HasSubstr("model.json: node_count = 10, expected 12"));
  EXPECT_THAT(error_with("nodes.json.bad", "\"node_count\": 10", "\"node_count\": 12"),
              HasSubstr("nodes.json.bad: network.outputs = 20, expected 24 (2 × node_count)"));
}

// The real program: one "error: …" line on stderr and exit code 2.
TEST(LearningCliTest, ProgramPrintsOneErrorLineAndExitsWithTwo) {
  const fs::path program = fs::path(SOFTBENCH_BINARY_DIR) / "apps" / "softbench";
  if (!fs::exists(program)) GTEST_SKIP() << program << " not built";
  const fs::path err = TrainedModel().parent_path() / "stderr.txt";
  const std::string command = program.string() + " predict " + TrainedModel().string() +
                              " --p 1200,1300 --f 204,160,171 2>" + err.string();
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_EQ(ReadFile(err),
            "error: --p = '1200,1300': expected 3 comma-separated values (P1,P2,P3 finger encoder "
            "counts), got 2\n");
}

}  // namespace
}  // namespace softbench::apps
