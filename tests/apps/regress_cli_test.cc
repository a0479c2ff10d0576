// softbench regress through the real program: bad suite and baseline files are one clear line with exit
// code 2; a one-object suite written as a baseline, rerun (also from freshly simulated datasets) must
// give the very same numbers; a deliberately worsened tracker (a colour tolerance too narrow for the
// object's shading, set by the suite's "tracker" override, no code edited) must exit 1 naming the worse
// metrics, in the table and in the JUnit XML.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/atomic_output.h"
#include "tests/apps/cli_runner.h"
#include "tests/common/matchers.h"
#include "tests/common/process_temp_dir.h"

namespace softbench {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

// Per-process folder: ctest runs test cases in parallel, other build trees run the same tests.
fs::path Root(const std::string& test) {
  return fs::temp_directory_path() / ("softbench_regress_cli_" + test + "_" + std::to_string(getpid()));
}

int Lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

json CiSuite() { return json::parse(ReadFile(fs::path(SOFTBENCH_SOURCE_DIR) / "suites" / "ci.json")); }

fs::path Write(const fs::path& path, const std::string& text) {
  WriteFileAtomically(path, text);
  return path;
}

class RegressBadInputTest : public TempDirTest {
 protected:
  // Runs regress on `suite` (written to a file) and expects exit code 2 and one line starting with
  // "error: " + `message`.
  void ExpectError(const std::string& args, const std::string& message) {
    SCOPED_TRACE(args);
    const CliRun r = RunSoftbench("regress " + args + " --cache " + (root_ / "cache").string(), root_ / "run.log");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_THAT(r.output, StartsWith("error: " + message));
    EXPECT_EQ(Lines(r.output), 1) << r.output;
    EXPECT_FALSE(fs::exists(root_ / "cache")) << "nothing simulated before the inputs are checked";
  }
  fs::path Suite(const std::string& name, const json& j) { return Write(root_ / name, j.dump(2)); }
  const fs::path& root_ = dir_;
};

TEST_F(RegressBadInputTest, SuiteFileErrorsNameTheFileAndTheField) {
  const fs::path missing = root_ / "nope.json";
  ExpectError(missing.string(), missing.string() + ": no such suite file");

  const std::string text = CiSuite().dump(2);
  const fs::path cut = Write(root_ / "cut.json", text.substr(0, text.size() / 2));
  ExpectError(cut.string(), cut.string() + ": not valid JSON");

  json no_scenes = CiSuite();
  no_scenes.erase("scenes");
  const fs::path a = Suite("no_scenes.json", no_scenes);
  ExpectError(a.string(), a.string() + ": scenes is missing");

  json bad_method = CiSuite();
  bad_method["methods"] = {"ng", "ng2"};
  const fs::path b = Suite("bad_method.json", bad_method);
  ExpectError(b.string(), b.string() + ": methods[1] = \"ng2\", expected one of ng, chan-vese, hsv");

  json bad_size = CiSuite();
  bad_size["sizes"] = {"160by120"};
  const fs::path c = Suite("bad_size.json", bad_size);
  ExpectError(c.string(), c.string() + ": sizes[0] = \"160by120\", expected \"WIDTHxHEIGHT\"");

  json typo = CiSuite();
  typo["tracker"] = {{"ng_epoch", 1}};
  const fs::path d = Suite("typo.json", typo);
  ExpectError(d.string(), d.string() + ": unknown field tracker.ng_epoch, expected one of");

  json zero_epochs = CiSuite();
  zero_epochs["tracker"] = {{"ng_epochs", 0}};
  const fs::path e = Suite("zero_epochs.json", zero_epochs);
  ExpectError(e.string(), e.string() + ": tracker.ng_epochs = 0, expected an integer in [1, 100000]");

  json bad_projection = CiSuite();
  bad_projection["tracker"] = {{"project_nodes", "yes"}, {"realign", 1}};
  const fs::path bp = Suite("bad_projection.json", bad_projection);
  ExpectError(bp.string(), bp.string() + ": tracker.project_nodes = \"yes\", expected on or off");

  json bad_realign = CiSuite();
  bad_realign["tracker"] = {{"realign", -1}};
  const fs::path br = Suite("bad_realign.json", bad_realign);
  ExpectError(br.string(), br.string() + ": tracker.realign = -1, expected a number in [0, 1000]");

  json bad_restore = CiSuite();
  bad_restore["tracker"] = {{"restore", -2}};
  const fs::path bs = Suite("bad_restore.json", bad_restore);
  ExpectError(bs.string(), bs.string() + ": tracker.restore = -2, expected an integer in [0, 99]");

  json no_tolerance = CiSuite();
  no_tolerance["tolerances"].erase("marker_mean_px");
  const fs::path f = Suite("no_tolerance.json", no_tolerance);
  ExpectError(f.string(), f.string() + ": tolerances.marker_mean_px is missing");

  json no_why = CiSuite();
  no_why["tolerances"]["E"].erase("why");
  const fs::path g = Suite("no_why.json", no_why);
  ExpectError(g.string(), g.string() + ": tolerances.E.why is missing");

  json frames = CiSuite();
  frames["frames"] = -5;
  const fs::path h = Suite("frames.json", frames);
  ExpectError(h.string(), h.string() + ": frames[0] = -5, expected an integer in [2, 100000]");

  json scene = CiSuite();
  scene["scenes"] = {"round_ball", "square_ball"};
  const fs::path i = Suite("scene.json", scene);
  ExpectError(i.string() + " --update-baseline", "scene 'square_ball': unknown scene");
  EXPECT_FALSE(fs::exists(root_ / "scene.baseline.json"));
}

TEST_F(RegressBadInputTest, BaselineFileErrorsNameTheFileAndTheField) {
  const fs::path suite = Suite("s.json", CiSuite());
  const fs::path none = root_ / "none.baseline.json";
  ExpectError(suite.string() + " --baseline " + none.string(),
              none.string() + ": no such baseline file (write one with --update-baseline)");
  // The default baseline: SUITE with .json -> .baseline.json.
  ExpectError(suite.string(), (root_ / "s.baseline.json").string() + ": no such baseline file");

  const fs::path cut = Write(root_ / "cut.baseline.json", "{\"format\": \"softbench-regress-baseline\", \"suite\":");
  ExpectError(suite.string() + " --baseline " + cut.string(), cut.string() + ": not valid JSON");

  const json good = {{"format", "softbench-regress-baseline"},
                     {"version", 1},
                     {"suite", "ci"},
                     {"results", {{"round_ball/seed1/240f/160x120", {{"ng.E", 0.01}}}}}};
  // The good baseline with the value at `keys` set to `value`, written to a.baseline.json, b... in turn.
  struct BadBaseline {
    std::vector<std::string> keys;
    json value;
    std::string error;  // after "FILE: "
  };
  const BadBaseline bad[] = {
      {{"results", "round_ball/seed1/240f/160x120", "ng.E"}, "small",
       "results.round_ball/seed1/240f/160x120.ng.E = \"small\", expected a number or null"},
      {{"suite"}, "full", "suite = \"full\", expected \"ci\" (the baseline of another suite)"},
      {{"results", "round_ball/seed1/240f/160x120", "ng.speed"}, 1,
       "unknown metric results.round_ball/seed1/240f/160x120.ng.speed"},
      {{"format"}, "softbench-suite", "format = \"softbench-suite\", expected \"softbench-regress-baseline\""},
  };
  char name = 'a';
  for (const BadBaseline& b : bad) {
    json baseline = good;
    json* at = &baseline;
    for (const std::string& key : b.keys) at = &(*at)[key];
    *at = b.value;
    const fs::path file = Write(root_ / (std::string(1, name++) + ".baseline.json"), baseline.dump());
    ExpectError(suite.string() + " --baseline " + file.string(), file.string() + ": " + b.error);
  }

  ExpectError(suite.string() + " --baseline " + Write(root_ / "e.baseline.json", good.dump()).string() +
                  " --scene paper_ball",
              "--scene paper_ball: not a scene of suite " + suite.string());
}

// One process for the whole story (ctest runs each TEST in its own process).
TEST(RegressCliTest, SameNumbersTwiceAndAWorsenedTrackerFails) {
  const fs::path root = Root("worse");
  fs::remove_all(root);
  fs::create_directories(root);
  const std::string cache = " --cache " + (root / "cache").string();

  // One object of the ci suite, its tolerances, NG and learning only: two squeeze cycles at 160x120.
  json suite = CiSuite();
  suite["name"] = "worse_test";
  suite["scenes"] = {"round_ball"};
  suite["methods"] = {"ng"};
  const fs::path good = Write(root / "good.json", suite.dump(2));
  const fs::path baseline = root / "good.baseline.json";

  // The baseline, then the same suite again from freshly simulated datasets: nothing may move.
  const CliRun update = RunSoftbench("regress " + good.string() + " --update-baseline --quiet" + cache, root / "a.log");
  ASSERT_EQ(update.exit_code, 0) << update.output;
  ASSERT_TRUE(fs::exists(baseline));
  const json b = json::parse(ReadFile(baseline));
  const json& numbers = b["results"]["round_ball/seed1/240f/160x120"];
  for (const char* key : {"ng.E", "ng.hausdorff_mean_px", "ng.hausdorff_max_px", "ng.marker_mean_px",
                          "ng.lost_frames", "ng.prediction_test_px"}) {
    EXPECT_TRUE(numbers.contains(key)) << key;
  }
  const fs::path again_json = root / "again.json";
  const CliRun again = RunSoftbench("regress " + good.string() + " --regenerate --quiet --json " +
                                        again_json.string() + cache, root / "b.log");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_THAT(again.output, HasSubstr("6 metrics: 0 worse, 0 better, 6 same, 0 new"));
  EXPECT_EQ(json::parse(ReadFile(again_json))["results"], b["results"]) << "not deterministic";
  EXPECT_THAT(again.output, Not(HasSubstr("dataset cached")));

  // A contour of 8 nodes at most (an octagon for the ball): the contour errors grow far beyond their
  // tolerances (E, from the segmentation, stays). (A colour tolerance too narrow for the shading, 0.02, 0.1, 0.1, worsened the ball
  // lying under the fingers of the old hand model; with the ball unshaded by them the numbers stayed
  // identical. One batch-NG
  // epoch instead of five, the example, is not a robust worsening either: docs/regress.md.)
  suite["tracker"] = {{"max_nodes", 8}};
  const fs::path worse = Write(root / "worse.json", suite.dump(2));
  const fs::path junit = root / "junit.xml";
  const CliRun r = RunSoftbench("regress " + worse.string() + " --baseline " + baseline.string() + " --junit " +
                                    junit.string() + " --quiet" + cache, root / "c.log");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr("dataset cached"));
  EXPECT_THAT(r.output, HasSubstr("WORSE round_ball/seed1/240f/160x120 ng.hausdorff_max_px: "));
  EXPECT_THAT(r.output, HasSubstr("WORSE round_ball/seed1/240f/160x120 ng.hausdorff_mean_px: "));
  EXPECT_THAT(r.output, HasSubstr("ng.E                     "));  // the table row
  EXPECT_THAT(r.output, HasSubstr("error: "));
  EXPECT_THAT(r.output, HasSubstr("regressed against " + baseline.string()));
  const std::string xml = ReadFile(junit);
  EXPECT_THAT(xml, StartsWith("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"softbench regress "
                              "worse_test\" tests=\"6\" failures=\""));
  EXPECT_THAT(xml, HasSubstr("<testcase classname=\"worse_test.round_ball/seed1/240f/160x120\" "
                             "name=\"ng.hausdorff_max_px\" time=\"0\">\n      <failure message=\"WORSE: baseline"));
  EXPECT_THAT(xml, HasSubstr("name=\"ng.hausdorff_mean_px\" time=\"0\">\n      <failure "));
  EXPECT_THAT(xml, HasSubstr("type=\"regression\">round_ball/seed1/240f/160x120 ng.hausdorff_max_px got worse: baseline "));
  EXPECT_THAT(xml, HasSubstr("</testsuite>\n</testsuites>\n"));
  fs::remove_all(root);
}

}  // namespace
}  // namespace softbench
