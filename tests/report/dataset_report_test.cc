// The reading side of the report page (report/dataset_report.h) on hand-made files: which result
// files are read, how a JSON result becomes table rows, which frame is the deepest squeeze. The whole
// page is drawn in tests/apps/report_cli_test.cc and opened in a browser by report_browser.
#include "report/dataset_report.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "common/atomic_output.h"
#include "common/error.h"
#include "tests/common/matchers.h"
#include "tests/common/process_temp_dir.h"

namespace softbench::report {
namespace {
namespace fs = std::filesystem;
using ::testing::Contains;
using ::testing::ElementsAre;
using ::testing::Pair;

class DatasetReportTest : public TempDirTest {};

TEST_F(DatasetReportTest, ResultFileIsTheGivenOneElseTheConventionalOneWhenItExists) {
  EXPECT_EQ(ResultFile("/elsewhere/t.csv", dir_, "track.csv"), "/elsewhere/t.csv");
  EXPECT_EQ(ResultFile("", dir_, "track.csv"), "");
  WriteFileAtomically(dir_ / "track.csv", "frame,node,x,y,status\n");
  EXPECT_EQ(ResultFile("", dir_, "track.csv"), (dir_ / "track.csv").string());
}

TEST_F(DatasetReportTest, JsonResultBecomesRowsWithNullsSaidNotMeasured) {
  const fs::path json = dir_ / "eval.json";
  WriteFileAtomically(json, R"({"a": {"b": 1.5, "c": null}, "per_finger": [1, 2, 3], "name": "x", "ok": true})");
  EXPECT_THAT(ReadResultTable(json.string()),
              ElementsAre(Pair("a.b", "1.5"), Pair("a.c", "n/a (not measured)"), Pair("name", "x"), Pair("ok", "true"),
                          Pair("per_finger", "[1, 2, 3]")));
  WriteFileAtomically(json, "{\"a\": ");
  EXPECT_THAT([&] { ReadResultTable(json.string()); },
              ThrowsMessage<InputError>(HasSubstr(json.string() + ": ")));
}

TEST_F(DatasetReportTest, DeepestSqueezeIsTheLargestTotalForceElseTheFurthestClosure) {
  std::vector<dataset::SensorSample> sensors(3);
  sensors[0].finger_counts = {100, 100, 100};
  sensors[2].finger_counts = {50, 50, 50};
  std::vector<dataset::StateSample> state(3);
  state[2].contact_force_N = {1, 2, 0};
  EXPECT_EQ(DeepestFrame(sensors, state), 2);
  EXPECT_EQ(DeepestFrame(sensors, {}), 0) << "a recording: the encoders";
}

TEST_F(DatasetReportTest, InputsAreTheDatasetAndEveryResultGiven) {
  ReportFiles files;
  files.dataset = dir_;
  files.track = "/t/track.csv";
  files.model = "/m/model.json";
  const std::vector<fs::path> inputs = ReportInputPaths(files);
  EXPECT_THAT(inputs, Contains(fs::path("/t/track.csv")));
  EXPECT_THAT(inputs, Contains(fs::path("/m/model.json")));
  EXPECT_THAT(inputs, Contains(dataset::DatasetPaths{dir_}.Info()));
}

}  // namespace
}  // namespace softbench::report
