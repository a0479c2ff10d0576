// softbench report through the real program: the page of a simulated dataset with its results, of a
// real recording (truth parts left out), bad input, and outputs that would overwrite inputs.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <regex>
#include <string>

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
fs::path Root() { return ProcessFolder("softbench_report_cli_"); }

CliRun Softbench(const std::string& args) { return RunSoftbench(args, Root() / "log.txt"); }

int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// A 24-frame dataset with a perfect track (its exact markers), an eval --per-frame and --json of that
// track under the conventional names, and a tiny model; made once for every test.
class ReportCliTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    EmptyFolder(Root());
    ds_ = Root() / "ds";
    ASSERT_NO_FATAL_FAILURE(GenerateWithMarkerTrack(ds_, 24, Root() / "log.txt"));
    const CliRun eval = Softbench("eval " + ds_.string() + " --track " + (ds_ / "track.csv").string() + " --no-chan-vese --json " +
                                  (ds_ / "eval.json").string() + " --per-frame " + (ds_ / "eval-per-frame.csv").string());
    ASSERT_EQ(eval.exit_code, 0) << eval.output;
    ASSERT_NO_FATAL_FAILURE(TrainTinyModel(ds_, Root() / "model.json", Root() / "log.txt"));
  }
  static void TearDownTestSuite() { fs::remove_all(Root()); }
  static fs::path ds_;
};
fs::path ReportCliTest::ds_;

TEST_F(ReportCliTest, WritesOnePageWithEveryPartAndListsIt) {
  const fs::path out = Root() / "report.html";
  const CliRun r = Softbench("report " + ds_.string() + " --model " + (Root() / "model.json").string() + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("wrote " + out.string()));
  const std::string html = ReadFile(out);
  // 3 finger plots, force/torque, outline, per-frame errors, trajectories, the overlay.
  EXPECT_EQ(Count(html, "src=\"data:image/png;base64,iVBORw0KGgo"), 8) << "every image inline and a PNG";
  for (const char* part : {"Finger sensors", "True force and torque", "Outline change and hidden markers",
                           "Tracking error against time", "Node trajectories", "Deepest squeeze", "Evaluation (",
                           "predicted from the frame", "markers.mean_px"}) {
    EXPECT_THAT(html, HasSubstr(part));
  }
  EXPECT_THAT(html, Not(HasSubstr("real recording")));
  EXPECT_THAT(html, Not(HasSubstr("src=\"file:")));  // self-contained: nothing outside the page
}

TEST_F(ReportCliTest, DefaultOutputGoesBesideTheDataset) {
  const CliRun r = Softbench("report " + ds_.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(ds_ / "report.html"));
  EXPECT_THAT(r.output, HasSubstr("wrote " + (ds_ / "report.html").string()));
  fs::remove(ds_ / "report.html");
}

TEST_F(ReportCliTest, RecordingLeavesTheTruthPartsOutSayingSo) {
  const fs::path t = Root() / "recording";
  fs::create_directories(t);
  fs::copy(ds_ / "frames", t / "frames");
  fs::copy_file(ds_ / "sensors.csv", t / "s.csv");
  const CliRun imp = Softbench("import " + (t / "frames").string() + " --sensors " + (t / "s.csv").string() +
                               " --fps 30 --out " + (t / "rec").string());
  ASSERT_EQ(imp.exit_code, 0) << imp.output;
  const CliRun r = Softbench("report " + (t / "rec").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("a recording: no truth parts"));
  const std::string html = ReadFile(t / "rec" / "report.html");
  EXPECT_THAT(html, HasSubstr("This is a real recording (dataset.json has_truth false)"));
  EXPECT_THAT(html, Not(HasSubstr("True force and torque")));
  EXPECT_EQ(Count(html, "data:image/png;base64,"), 4);  // the three fingers' sensors and the frame
}

TEST_F(ReportCliTest, BadInputIsOneLineNamingTheFile) {
  const CliRun missing = Softbench("report " + (Root() / "nothing").string());
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(missing.output, HasSubstr("error: " + (Root() / "nothing").string() + ": no such dataset folder"));

  // A malformed per-frame CSV given by name; nothing is written.
  const fs::path bad = Root() / "bad-per-frame.csv";
  WriteFileAtomically(bad, "frame,hausdorff_ng_px\n0,1.5\n1,abc\n");
  const fs::path out = Root() / "bad.html";
  const CliRun malformed = Softbench("report " + ds_.string() + " --per-frame " + bad.string() + " --out " + out.string());
  EXPECT_EQ(malformed.exit_code, 2);
  EXPECT_THAT(malformed.output, HasSubstr("error: " + bad.string() + " line 3"));
  EXPECT_FALSE(fs::exists(out));

  // An unwritable output folder, found before the work.
  const CliRun folder = Softbench("report " + ds_.string() + " --out " + (Root() / "no" / "such" / "r.html").string());
  EXPECT_EQ(folder.exit_code, 2);
  EXPECT_THAT(folder.output, HasSubstr("does not exist"));
}

TEST_F(ReportCliTest, NeverWritesOverItsInputs) {
  const std::string before_sensors = ReadFile(ds_ / "sensors.csv");
  const std::string before_eval = ReadFile(ds_ / "eval.json");
  for (const fs::path& input : {ds_ / "sensors.csv", ds_ / "eval.json", ds_ / "track.csv", Root() / "model.json"}) {
    const CliRun r = Softbench("report " + ds_.string() + " --model " + (Root() / "model.json").string() + " --out " + input.string());
    EXPECT_EQ(r.exit_code, 2) << input;
    EXPECT_THAT(r.output, HasSubstr("error: --out")) << input;
  }
  EXPECT_EQ(ReadFile(ds_ / "sensors.csv"), before_sensors);
  EXPECT_EQ(ReadFile(ds_ / "eval.json"), before_eval);
}

}  // namespace
}  // namespace softbench
