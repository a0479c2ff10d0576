// softbench compare through the real program: a tiny round-ball recording is generated, tracked and
// learnt; compare then simulates unseen force levels and must write the JSON of issue 4 with finite
// numbers and the Fig. 11/12 picture, and turn bad input into one clear line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <Eigen/Core>

#include "common/atomic_output.h"
#include "tests/apps/cli_runner.h"
#include "learning/contour_model.h"
#include "learning/model_store.h"
#include "learning/samples.h"
#include "tests/common/matchers.h"
#include "tests/common/process_temp_dir.h"

namespace softbench {
namespace {
namespace fs = std::filesystem;
// Per-process folder: other build trees run the same test at the same time.
fs::path Root() { return ProcessFolder("softbench_compare_cli_"); }

CliRun Softbench(const std::string& args) { return RunSoftbench(args, Root() / "run.log"); }

int Lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

// Finite, non-negative errors against both references; against the tracked nodes only when some
// query frame was tracked (a frame the tracker lost has no reference, and all-lost gives null).
void ExpectScore(const nlohmann::json& j, const std::string& predictor) {
  SCOPED_TRACE(predictor);
  ASSERT_TRUE(j.contains(predictor));
  for (const char* reference : {"tracked", "exact"}) {
    const bool has = std::string(reference) == "exact" ? j["exact_references"] > 0 : j["tracked_references"] > 0;
    for (const char* value : {"mean_px", "hausdorff_px"}) {
      if (!has) {
        EXPECT_TRUE(j[predictor][reference][value].is_null()) << reference << "." << value;
        continue;
      }
      ASSERT_TRUE(j[predictor][reference][value].is_number()) << reference << "." << value;
      const double v = j[predictor][reference][value];
      EXPECT_TRUE(std::isfinite(v) && v >= 0) << reference << "." << value << " = " << v;
    }
  }
}

// Runs compare `args` --json Root()/`json_name`: exit code 0, every predictor scored (ExpectScore); the
// JSON in *j, what the program printed in *output.
void CompareToJson(const std::string& args, const std::string& json_name, nlohmann::json* j, std::string* output) {
  const fs::path json = Root() / json_name;
  const CliRun r = Softbench("compare " + args + " --json " + json.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  *output = r.output;
  *j = nlohmann::json::parse(ReadFile(json));
  for (const char* predictor : {"network", "nearest_neighbour", "interpolation"}) ExpectScore(*j, predictor);
}

// A valid model file whose training dataset does not exist (a tiny network on arbitrary samples).
fs::path WriteOrphanModel(const fs::path& path, const std::string& gone) {
  learning::SampleSet samples;
  samples.node_count = 4;
  samples.inputs = Eigen::MatrixXd::Random(learning::kInputCount, 12).array() * 500 + 1000;
  samples.outputs = Eigen::MatrixXd::Random(8, 12).array() * 20 + 80;
  for (int s = 0; s < 12; ++s) samples.frames.push_back(s);
  learning::TrainOptions options;
  options.hidden = 3;
  options.scg.max_epochs = 5;
  learning::ContourModel model = learning::TrainContourModel(samples, {}, options).model;
  model.object = "round_ball";
  model.training.dataset = gone;
  model.training.track = gone + "/track.csv";
  learning::SaveModel(path, model);
  return path;
}

// Needs no simulation: every check happens before the compare run starts.
TEST(CompareCliTest, BadInputIsOneClearLine) {
  EmptyFolder(Root());
  const std::string out = " --out " + (Root() / "x").string();

  const CliRun both = Softbench("compare " + (Root() / "nope.json").string() + out + " --reuse --force");
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_THAT(both.output, StartsWith("error: --reuse and --force exclude each other"));
  const CliRun track = Softbench("compare " + (Root() / "nope.json").string() + out + " --track t.csv");
  EXPECT_EQ(track.exit_code, 2);
  EXPECT_THAT(track.output, StartsWith("error: --track needs --reuse"));

  const CliRun missing = Softbench("compare " + (Root() / "nope.json").string() + out);
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(missing.output, StartsWith("error: " + (Root() / "nope.json").string() + ": no such model file"));
  EXPECT_EQ(Lines(missing.output), 1);

  const std::string gone = (Root() / "deleted_dataset").string();
  const fs::path orphan = WriteOrphanModel(Root() / "orphan.json", gone);
  const CliRun no_dataset = Softbench("compare " + orphan.string() + out);
  EXPECT_EQ(no_dataset.exit_code, 2);
  EXPECT_THAT(no_dataset.output, StartsWith("error: model " + orphan.string() + ": its training dataset " + gone +
                                            " no longer exists"));
  EXPECT_EQ(Lines(no_dataset.output), 1);

  const std::string text = ReadFile(orphan);
  const fs::path cut = Root() / "cut.json";
  WriteFileAtomically(cut, text.substr(0, text.size() / 2));
  const CliRun truncated = Softbench("compare " + cut.string() + out);
  EXPECT_EQ(truncated.exit_code, 2);
  EXPECT_THAT(truncated.output, StartsWith("error: " + cut.string() + ": not valid JSON ("));
  EXPECT_EQ(Lines(truncated.output), 1);

  const CliRun scene = Softbench("compare " + orphan.string() + " --scene square_ball" + out);
  EXPECT_EQ(scene.exit_code, 2);
  EXPECT_THAT(scene.output, StartsWith("error: scene 'square_ball': unknown scene"));
  EXPECT_EQ(Lines(scene.output), 1);

  const CliRun queries = Softbench("compare " + orphan.string() + " --queries 0" + out);
  EXPECT_EQ(queries.exit_code, 2);
  EXPECT_THAT(queries.output, StartsWith("error: --queries = 0, expected >= 1"));
  EXPECT_FALSE(fs::exists(Root() / "x"));
  fs::remove_all(Root());
}

// One process for the whole pipeline (ctest runs each TEST in its own process): a training recording
// (160x120, 90 frames: about one squeeze cycle), tracked, two quick models (on the tracked nodes and on
// the exact rim markers), compared on 60 and 45 frames at unseen force levels.
TEST(CompareCliTest, ScoresUnseenForceLevelsAndDrawsThePicture) {
  EmptyFolder(Root());
  const std::string data = (Root() / "train").string();
  for (const std::string& args :
       {"generate --scene round_ball --frames 90 --size 160x120 --seed 1 --quiet --out " + data, "track " + data,
        "train " + data + " --epochs 300 --out " + (Root() / "tracked.json").string(),
        "train " + data + " --track truth/markers.csv --epochs 300 --out " + (Root() / "markers.json").string()}) {
    const CliRun r = Softbench(args);
    ASSERT_EQ(r.exit_code, 0) << "softbench " << args << ":\n" << r.output;
  }

  // On the tracked nodes: the same tracker on the compare run, nodes paired on the rest frame.
  const fs::path picture = Root() / "compare.png";
  nlohmann::json j;
  std::string output;
  ASSERT_NO_FATAL_FAILURE(CompareToJson((Root() / "tracked.json").string() + " --scene round_ball --frames 60 --quiet" +
                                            " --out " + (Root() / "cmp").string() + " --picture " + picture.string(),
                                        "compare.json", &j, &output));
  EXPECT_THAT(output, HasSubstr("nearest_neighbour"));
  EXPECT_THAT(output, HasSubstr("network gain over nearest neighbour"));
  EXPECT_TRUE(j["network_gain_over_nearest_neighbour"]["exact"].is_number());
  EXPECT_GT(j["queries"].get<int>(), 0);
  EXPECT_EQ(j["exact_references"], j["queries"]);
  // The scene's own peaks (e.g. 38, 43, 48 deg) -> midpoints and 15 % of the range beyond the top.
  const nlohmann::json scene = nlohmann::json::parse(ReadFile(fs::path(SOFTBENCH_SOURCE_DIR) / "scenes/round_ball.json"));
  std::vector<double> peaks;
  for (const auto& c : scene["script"]["cycles"]) peaks.push_back(c["peak_deg"]);
  std::sort(peaks.begin(), peaks.end());
  ASSERT_EQ(peaks.size(), 3u);
  const std::vector<double> unseen = j["unseen_peaks_deg"];
  ASSERT_EQ(unseen.size(), 3u);
  constexpr double kTolDeg = 1e-9;  // the same arithmetic
  EXPECT_NEAR(unseen[0], 0.5 * (peaks[0] + peaks[1]), kTolDeg);
  EXPECT_NEAR(unseen[1], 0.5 * (peaks[1] + peaks[2]), kTolDeg);
  EXPECT_NEAR(unseen[2], peaks[2] + 0.15 * (peaks[2] - peaks[0]), kTolDeg);
  EXPECT_EQ(j["seed"], 2);  // the training seed + 1
  EXPECT_EQ(j["node_pairing"]["method"], "nearest in frame 0");
  // Same scene at rest on frame 0: both trackers' nodes lie on the same rest contour.
  EXPECT_LT(j["node_pairing"]["mean_px"].get<double>(), 2.0);
  EXPECT_GT(fs::file_size(picture), 1000u);
  EXPECT_TRUE(fs::exists(Root() / "cmp" / "track.csv"));

  // On the exact markers: the compare run's own markers, same ids; default picture in the folder.
  nlohmann::json mj;
  ASSERT_NO_FATAL_FAILURE(CompareToJson((Root() / "markers.json").string() + " --frames 45 --quiet --queries 40" +
                                            " --out " + (Root() / "cmp_markers").string(),
                                        "markers_compare.json", &mj, &output));
  EXPECT_EQ(mj["tracked_references"], mj["queries"]);  // exact markers are never lost
  EXPECT_TRUE(mj["network_gain_over_nearest_neighbour"]["tracked"].is_number());
  EXPECT_EQ(mj["node_pairing"]["method"], "same ids");
  EXPECT_LE(mj["queries"].get<int>(), 40);
  EXPECT_TRUE(fs::exists(Root() / "cmp_markers" / "compare.png"));
  ASSERT_TRUE(mj["between_two_forces"].is_array());
  for (const auto& c : mj["between_two_forces"]) {
    EXPECT_TRUE(c["weight"] == 0.25 || c["weight"] == 0.75) << c;
    EXPECT_GE(c["moving_nodes"].get<int>(), 0);
  }
  EXPECT_EQ(mj["reused_dataset"], false);

  // --reuse: the markers model on the tracked model's compare run (same scene, seed, 60 frames) simulates
  // nothing; the same folder with another frame count is refused.
  const fs::path rjson = Root() / "reused.json";
  const CliRun reused = Softbench("compare " + (Root() / "markers.json").string() + " --frames 60 --quiet --reuse" +
                                  " --out " + (Root() / "cmp").string() + " --json " + rjson.string());
  ASSERT_EQ(reused.exit_code, 0) << reused.output;
  EXPECT_THAT(reused.output, HasSubstr("(reused)"));
  EXPECT_EQ(nlohmann::json::parse(ReadFile(rjson))["reused_dataset"], true);
  const CliRun other = Softbench("compare " + (Root() / "markers.json").string() + " --frames 45 --quiet --reuse" +
                                 " --out " + (Root() / "cmp").string());
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_THAT(other.output, HasSubstr("--reuse: " + (Root() / "cmp").string() + " is a dataset of scene round_ball, seed 2, 60 frames"));

  // --resample angle: the compare run's tracked contours are resampled with the model's centre, node m
  // against node m (no frame-0 pairing); the tracked nodes are every query's reference as before.
  const CliRun trained = Softbench("train " + data + " --epochs 300 --resample angle --resample-points 24 --out " +
                                   (Root() / "resampled.json").string());
  ASSERT_EQ(trained.exit_code, 0) << trained.output;
  EXPECT_THAT(trained.output, HasSubstr("contours resampled (angle)"));
  nlohmann::json sj;
  ASSERT_NO_FATAL_FAILURE(CompareToJson((Root() / "resampled.json").string() + " --frames 60 --quiet --reuse" +
                                            " --out " + (Root() / "cmp").string(),
                                        "resampled_compare.json", &sj, &output));
  EXPECT_EQ(sj["node_pairing"]["method"], "resampled");
  EXPECT_EQ(sj["resampling"], "angle");
  EXPECT_EQ(sj["tracked_references"], j["tracked_references"]);
  fs::remove_all(Root());
}

}  // namespace
}  // namespace softbench
