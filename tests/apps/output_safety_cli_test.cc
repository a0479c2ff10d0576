// Outputs never destroy inputs: every output flag of every command (--out, --overlay, --json,
// --per-frame, --picture, --cache, --junit), with --force where the command has it, is pointed at that
// command's own inputs (the dataset, its files and frames, the track, the model, the scene, the
// suite), through the real program. Each attempt must be refused with exit code 2, and every input
// must be byte-identical afterwards. --force replaces only a folder softbench wrote.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "common/atomic_output.h"
#include "dataset/dataset.h"
#include "tests/apps/cli_runner.h"
#include "tests/apps/dataset_fixtures.h"
#include "tests/common/matchers.h"
#include "tests/common/process_temp_dir.h"

namespace softbench {
namespace {
namespace fs = std::filesystem;
// Per-process folder: other build trees run the same test at the same time.
fs::path Root() { return ProcessFolder("softbench_output_safety_"); }

CliRun Softbench(const std::string& args) { return RunSoftbench(args, Root() / "log.txt"); }

// Every regular file under `dirs`, with its bytes.
std::map<fs::path, std::string> Snapshot(const std::vector<fs::path>& dirs) {
  std::map<fs::path, std::string> files;
  for (const fs::path& d : dirs) {
    for (const auto& e : fs::recursive_directory_iterator(d)) {
      if (e.is_regular_file()) files[e.path()] = ReadFile(e.path());
    }
  }
  return files;
}

class OutputSafetyCliTest : public ::testing::Test {
 protected:
  // The inputs, made once: a short simulated dataset with a track made from its exact markers, a tiny
  // model trained on it (in its own folder), a copy of a scene, of the ci suite and its baseline, a sweep.
  static void SetUpTestSuite() {
    EmptyFolder(Root());
    ASSERT_NO_FATAL_FAILURE(GenerateWithMarkerTrack(Ds(), 12, Root() / "log.txt"));
    fs::create_directories(Model().parent_path());
    ASSERT_NO_FATAL_FAILURE(TrainTinyModel(Ds(), Model(), Root() / "log.txt"));
    const fs::path source(SOFTBENCH_SOURCE_DIR);
    fs::create_directories(Scene().parent_path());
    fs::copy_file(source / "scenes" / "round_ball.json", Scene());
    fs::create_directories(Suite().parent_path());
    fs::copy_file(source / "suites" / "ci.json", Suite());
    fs::copy_file(source / "suites" / "ci.baseline.json", Suite().parent_path() / "ci.baseline.json");
    fs::create_directories(Sweep().parent_path());
    WriteFileAtomically(Sweep(), R"({"scenes": ["round_ball"], "seeds": [1], "frames": 2, "size": "160x120"})");
  }

  static void TearDownTestSuite() {
    if (!::testing::Test::HasFailure()) fs::remove_all(Root());
  }

  static fs::path Ds() { return Root() / "ds"; }
  static fs::path Model() { return Root() / "models" / "model.json"; }
  static fs::path Scene() { return Root() / "scenes" / "round_ball.json"; }
  static fs::path Suite() { return Root() / "suite" / "ci.json"; }
  static fs::path Sweep() { return Root() / "sweep" / "sweep.json"; }
  static std::vector<fs::path> InputDirs() {
    return {Ds(), Model().parent_path(), Scene().parent_path(), Suite().parent_path(), Sweep().parent_path()};
  }

  // Runs `args`, which points an output at an input: refused with exit code 2, no input changed.
  static void ExpectRefusedAndInputsKept(const std::string& args) {
    SCOPED_TRACE("softbench " + args);
    const auto before = Snapshot(InputDirs());
    const CliRun r = Softbench(args);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_THAT(r.output, HasSubstr("error: ")) << r.output;
    EXPECT_TRUE(Snapshot(InputDirs()) == before) << "an input changed";
  }
};

TEST_F(OutputSafetyCliTest, TrackNeverWritesOverItsRecording) {
  const std::string ds = Ds().string();
  for (const std::string& target : {ds + "/dataset.json", ds + "/sensors.csv", ds + "/frames/000000.png",
                                    ds + "/truth/contours.csv", ds + "/frames"}) {
    ExpectRefusedAndInputsKept("track " + ds + " --out " + target);
  }
  ExpectRefusedAndInputsKept("track " + ds + "/frames --out " + ds + "/frames/000003.png");
}

TEST_F(OutputSafetyCliTest, EvalNeverWritesOverTheDatasetOrTrack) {
  const std::string ds = Ds().string();
  const std::string eval = "eval " + ds + " --track " + ds + "/track.csv --no-chan-vese";
  for (const std::string& dir : {ds, ds + "/frames", ds + "/truth", ds + "/truth/mask", ds + "/frames/sub"}) {
    ExpectRefusedAndInputsKept(eval + " --overlay " + dir + " --force");
  }
  for (const std::string& file : {ds + "/track.csv", ds + "/dataset.json", ds + "/sensors.csv", ds + "/truth/state.csv"}) {
    ExpectRefusedAndInputsKept(eval + " --json " + file);
    ExpectRefusedAndInputsKept(eval + " --per-frame " + file);
  }
}

TEST_F(OutputSafetyCliTest, TrainPredictSheetCheckNeverWriteOverTheirInputs) {
  const std::string ds = Ds().string(), model = Model().string();
  for (const std::string& file : {ds + "/sensors.csv", ds + "/track.csv", ds + "/dataset.json", ds + "/frames"}) {
    ExpectRefusedAndInputsKept("train " + ds + " --hidden 2 --epochs 1 --out " + file);
  }
  ExpectRefusedAndInputsKept("predict " + model + " --p 1200,1300,1250 --f 204,160,171 --out " + model);
  ExpectRefusedAndInputsKept("predict " + model + " --csv " + ds + "/sensors.csv --out " + ds + "/sensors.csv");
  ExpectRefusedAndInputsKept("predict " + model + " --dataset " + ds + " --frame 0 --picture " + ds + "/frames/000000.png");
  ExpectRefusedAndInputsKept("predict " + model + " --dataset " + ds + " --frame 0 --picture " + model);
  ExpectRefusedAndInputsKept("sheet " + ds + " --out " + ds + "/frames/000000.png");
  ExpectRefusedAndInputsKept("check " + ds + " --json " + ds + "/dataset.json");
}

TEST_F(OutputSafetyCliTest, CompareNeverReplacesTheModelOrItsTrainingData) {
  const std::string ds = Ds().string(), model = Model().string();
  const std::string compare = "compare " + model + " --quiet";
  ExpectRefusedAndInputsKept(compare + " --out " + ds + " --force");
  ExpectRefusedAndInputsKept(compare + " --out " + Model().parent_path().string() + " --force");
  ExpectRefusedAndInputsKept(compare + " --out " + ds + "/frames --force");
  ExpectRefusedAndInputsKept(compare + " --out " + Root().string() + " --force");
  ExpectRefusedAndInputsKept(compare + " --out " + (Root() / "c").string() + " --json " + model);
  ExpectRefusedAndInputsKept(compare + " --out " + (Root() / "c").string() + " --picture " + ds + "/frames/000000.png");
}

TEST_F(OutputSafetyCliTest, GenerateRegressMaterialNeverReplaceTheirInputFiles) {
  const std::string scene = Scene().string();
  ExpectRefusedAndInputsKept("generate --scene " + scene + " --frames 2 --size 160x120 --quiet --force --out " +
                             Scene().parent_path().string());
  ExpectRefusedAndInputsKept("generate --sweep " + Sweep().string() + " --quiet --force --out " +
                             Sweep().parent_path().string());
  const std::string suite = Suite().string();
  ExpectRefusedAndInputsKept("regress " + suite + " --quiet --cache " + Suite().parent_path().string());
  ExpectRefusedAndInputsKept("regress " + suite + " --quiet --cache " + (Root() / "cache").string() + " --json " + suite);
  ExpectRefusedAndInputsKept("regress " + suite + " --quiet --cache " + (Root() / "cache").string() + " --junit " +
                             (Suite().parent_path() / "ci.baseline.json").string());
  ExpectRefusedAndInputsKept("material " + scene + " --json " + scene);
  ExpectRefusedAndInputsKept("stress " + scene + " --levels 0 --frames 2 --size 160x120 --quiet --force --out " +
                             Scene().parent_path().string());
  ExpectRefusedAndInputsKept("learn-curve " + scene + " --levels 2 --cycles 1 --quiet --force --out " +
                             Scene().parent_path().string());
}

TEST_F(OutputSafetyCliTest, ForceReplacesOnlyAFolderSoftbenchWrote) {
  // A folder of the user's (no marker): --force does not delete it, whatever the command.
  const fs::path mine = Root() / "mine";
  fs::create_directories(mine);
  WriteFileAtomically(mine / "precious.txt", "keep me");
  const std::string ds = Ds().string();
  const std::string eval = "eval " + ds + " --track " + ds + "/track.csv --no-chan-vese";
  for (const std::string& args : {"generate --frames 2 --size 160x120 --quiet --force --out " + mine.string(),
                                  eval + " --overlay " + mine.string() + " --force",
                                  "compare " + Model().string() + " --quiet --force --out " + mine.string(),
                                  "stress --levels 0 --frames 2 --size 160x120 --quiet --force --out " + mine.string(),
                                  "learn-curve --levels 2 --cycles 1 --quiet --force --out " + mine.string()}) {
    const CliRun r = Softbench(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_THAT(r.output, HasSubstr("not written by softbench (no .softbench-output in it)")) << args;
    EXPECT_EQ(ReadFile(mine / "precious.txt"), "keep me") << args;
  }
  // A folder softbench wrote carries the marker, and --force replaces it.
  const fs::path overlay = Root() / "overlay";
  ASSERT_EQ(Softbench(eval + " --overlay " + overlay.string()).exit_code, 0);
  EXPECT_TRUE(fs::is_regular_file(overlay / kOutputMarkerFile));
  EXPECT_TRUE(fs::is_regular_file(Ds() / kOutputMarkerFile));
  const CliRun again = Softbench(eval + " --overlay " + overlay.string() + " --force");
  EXPECT_EQ(again.exit_code, 0) << again.output;
  EXPECT_TRUE(fs::is_regular_file(overlay / "trajectories.png"));
}

}  // namespace
}  // namespace softbench
