// softbench regress: the accuracy regression suite (issue 5, part 1; docs/regress.md). For every case
// of a suite file (scene x seed x length x size) it generates the dataset or reuses a cached one, tracks
// and evaluates it (vision::EvaluateDataset: E, Hausdorff, per-marker error), trains a small network on
// the NG track and measures its test-set contour error, then compares every metric with a baseline
// file within the suite's tolerances. Exit code 0: nothing got worse; 1: something regressed; 2: bad
// input (InputError). A thin layer over sim/ (GenerateDataset), vision/ and learning/.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "apps/commands.h"
#include "apps/regress_suite.h"
#include "apps/vision_options.h"
#include "common/atomic_output.h"
#include "common/content_hash.h"
#include "common/error.h"
#include "common/json_number.h"
#include "common/output_guard.h"
#include "common/json_input.h"
#include "common/version.h"
#include "dataset/dataset.h"
#include "learning/comparison.h"
#include "learning/contour_metrics.h"
#include "learning/contour_model.h"
#include "learning/training_data.h"
#include "sim/dataset_writer.h"
#include "sim/model_loader.h"
#include "sim/scene.h"
#include "vision/dataset_evaluation.h"
#include "vision/frame_source.h"

namespace softbench::apps {
namespace {
namespace fs = std::filesystem;
using regress::Case;
using regress::Results;
using regress::Suite;

// The cache key file written into each cached dataset folder once it is complete.
constexpr const char* kCacheKeyFile = "regress_cache_key.json";

struct RegressFlags {
  std::string suite;
  std::string baseline;  // empty: SUITE with .json replaced by .baseline.json
  bool update_baseline = false;
  std::string junit;
  std::string json;
  std::string cache = "out/regress_cache";
  bool regenerate = false;
  std::vector<std::string> scenes;  // run only these scenes of the suite
  std::string scenes_dir = sim::DefaultScenesDir().string();
  bool quiet = false;
};

double SecondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Everything that determines a generated dataset: the scene file's text, the hand model's files, the
// case's seed, length and size, and the software version.
nlohmann::json CacheKey(const fs::path& scene_path, const Case& c) {
  nlohmann::json models = nlohmann::json::object();
  const fs::path models_dir = sim::DefaultModelsDir();
  if (fs::is_directory(models_dir)) {
    for (const auto& entry : fs::directory_iterator(models_dir)) {
      if (entry.is_regular_file() && entry.path().extension() == ".xml") {
        models[entry.path().filename().string()] = Sha256Hex(ReadFile(entry.path()));
      }
    }
  }
  return {{"scene_file", Sha256Hex(ReadFile(scene_path))},
          {"models", models},
          {"seed", c.seed},
          {"frames", c.frames},
          {"width", c.width},
          {"height", c.height},
          {"software_version", kSoftwareVersion}};
}

// The case's dataset: the cached folder when its key matches, else a fresh simulation written there.
fs::path EnsureDataset(const Case& c, const RegressFlags& flags, const std::string& step, bool* cached) {
  const fs::path scene_path = sim::ResolveScene(c.scene, flags.scenes_dir);
  sim::Scene scene = sim::LoadScene(scene_path);
  scene.render.frames = c.frames;
  scene.render.width = c.width;
  scene.render.height = c.height;
  scene.Validate("scene " + scene.name + " in suite " + flags.suite);
  const nlohmann::json key = CacheKey(scene_path, c);
  const std::string hash = Sha256Hex(key.dump()).substr(0, 16);  // 64 bits name the folder
  const fs::path dir = fs::path(flags.cache) / (scene.name + "_" + std::to_string(c.width) + "x" +
                                                std::to_string(c.height) + "_" + std::to_string(c.frames) + "f_seed" +
                                                std::to_string(c.seed) + "_" + hash);
  const fs::path key_file = dir / kCacheKeyFile;
  if (!flags.regenerate && fs::is_regular_file(key_file) && fs::is_regular_file(dir / "dataset.json")) {
    try {
      if (ParseJson(ReadFile(key_file, kMaxJsonFileBytes), key_file.string()) == key) {
        *cached = true;
        return dir;
      }
    } catch (const nlohmann::json::exception&) {
      // A damaged key file: regenerate.
    }
  }
  *cached = false;
  fs::create_directories(flags.cache);
  sim::GenerateOptions options;
  options.out_dir = dir;
  options.force = true;  // an incomplete or stale folder of this key is replaced
  options.seed = c.seed;
  options.progress = !flags.quiet;
  const sim::GenerateSummary summary = sim::GenerateDataset(scene, options);
  // The key goes in last: a folder without it is never taken for a complete cached dataset.
  WriteFileAtomically(key_file, key.dump(2) + "\n");
  std::printf("%s generated %d frames in %.1f s\n", step.c_str(), summary.frames, summary.seconds);
  return dir;
}

// Mean over the test samples of the mean node distance between the network's contour and the tracked
// one, px.
double TestContourErrorPx(const learning::ContourModel& model, const learning::SampleSet& test) {
  if (test.size() == 0) return NAN;
  const Eigen::MatrixXd predicted = model.Predict(test.inputs);
  double sum = 0;
  for (int s = 0; s < test.size(); ++s) {
    sum += learning::MeanPointError(learning::ContourColumn(predicted, s), learning::ContourColumn(test.outputs, s));
  }
  return sum / test.size();
}

bool Has(const Suite& s, const char* method) {
  return std::find(s.methods.begin(), s.methods.end(), method) != s.methods.end();
}

// Tracks, evaluates and learns one case's dataset; the metrics of the suite's methods.
std::map<std::string, double> MeasureCase(const Suite& suite, const fs::path& dir, const fs::path& work,
                                          const RegressFlags& flags, const std::string& step) {
  std::map<std::string, double> m;
  // Tracking and evaluation: one pass runs NG, the classical HSV segmentation and Chan-Vese.
  const auto t0 = std::chrono::steady_clock::now();
  const vision::FrameSource probe(dir);
  vision::EvaluationOptions options;
  options.params = vision::MakeParams(suite.tracker, probe.info());
  if (!suite.tracker.hsv_rect.empty()) options.hsv_rect = vision::ParseRect("tracker.hsv_rect", suite.tracker.hsv_rect);
  options.chan_vese = Has(suite, "chan-vese");
  options.progress = !flags.quiet;
  const vision::DatasetEvaluation ev = vision::EvaluateDataset(dir, options);
  for (const std::string& w : ev.warnings) std::fprintf(stderr, "warning: %s: %s\n", step.c_str(), w.c_str());
  if (Has(suite, "ng")) {
    m["ng.E"] = ev.e_proposed;
    m["ng.hausdorff_mean_px"] = ev.ng.Mean();
    m["ng.hausdorff_max_px"] = ev.ng.measured ? ev.ng.hausdorff_max : NAN;
    m["ng.marker_mean_px"] = ev.markers ? ev.markers->mean_px : NAN;
    m["ng.lost_frames"] = static_cast<double>(ev.ng.lost);
  }
  if (ev.chan_vese) {
    m["chan-vese.hausdorff_mean_px"] = ev.chan_vese->Mean();
    m["chan-vese.hausdorff_max_px"] = ev.chan_vese->measured ? ev.chan_vese->hausdorff_max : NAN;
    m["chan-vese.lost_frames"] = static_cast<double>(ev.chan_vese->lost);
  }
  if (Has(suite, "hsv")) m["hsv.E"] = ev.e_classical;
  std::printf("%s tracked and evaluated in %.1f s (%d nodes, %ld NG frames lost)\n", step.c_str(), SecondsSince(t0),
              ev.nodes, ev.ng.lost);
  if (!Has(suite, "ng")) return m;

  // Learning: the network from finger positions and forces to the NG contour, split by squeeze cycle.
  const auto t1 = std::chrono::steady_clock::now();
  const fs::path track_path = work / "track.csv";
  WriteFileAtomically(track_path, dataset::TrackToCsv(ev.track));
  const learning::TrainTestSets sets =
      learning::LoadTrainTestSets(dir, track_path, learning::ParseSplitMode(suite.learning.split), suite.learning.seed);
  learning::TrainOptions train;
  train.hidden = suite.learning.hidden;
  train.seed = suite.learning.seed;
  train.scg.max_epochs = suite.learning.epochs;
  // A short sequence may leave a sensor constant; that must not stop the suite.
  train.constant_policy = learning::ConstantVariablePolicy::kMapToHalf;
  train.Validate();
  const learning::TrainOutcome outcome = learning::TrainContourModel(sets.train, sets.test, train);
  m["ng.prediction_test_px"] = TestContourErrorPx(outcome.model, sets.test);
  std::printf("%s trained 6-%d-%d network (%d train, %d test samples, split %s) in %.1f s: test error %.3f px\n",
              step.c_str(), train.hidden, 2 * outcome.model.node_count, sets.train.size(), sets.test.size(),
              suite.learning.split.c_str(), SecondsSince(t1), m["ng.prediction_test_px"]);
  return m;
}

// A run that regressed: main prints the message and exits with 1.
class RegressionFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

fs::path DefaultBaseline(const fs::path& suite) {
  fs::path b = suite;
  b.replace_extension(".baseline.json");
  return b;
}

nlohmann::json ResultsJson(const Suite& suite, const Results& results, const std::map<std::string, double>& seconds) {
  nlohmann::json j;
  j["suite"] = suite.name;
  j["software_version"] = kSoftwareVersion;
  for (const auto& [id, metrics] : results) {
    for (const auto& [key, v] : metrics) {
      j["results"][id][key] = NumberOrNull(v);
    }
    j["seconds"][id] = seconds.at(id);
  }
  return j;
}

void RunRegress(const RegressFlags& flags) {
  const auto t0 = std::chrono::steady_clock::now();
  // 1. Every input is checked before the slow work: suite, baseline, scenes.
  const Suite suite = regress::LoadSuite(flags.suite);
  const fs::path baseline_path = flags.baseline.empty() ? DefaultBaseline(flags.suite) : fs::path(flags.baseline);
  std::optional<regress::Baseline> baseline;
  if (!flags.update_baseline) {
    std::error_code ec;  // a name too long for the system is no baseline file either
    if (!fs::exists(baseline_path, ec)) {
      throw InputError(baseline_path.string() + ": no such baseline file (write one with --update-baseline)");
    }
    baseline = regress::LoadBaseline(baseline_path);
    if (baseline->suite != suite.name) {
      throw InputError(baseline_path.string() + ": suite = \"" + baseline->suite + "\", expected \"" + suite.name +
                       "\" (the baseline of another suite)");
    }
  } else if (std::error_code ec; !flags.scenes.empty() && fs::exists(baseline_path, ec)) {
    baseline = regress::LoadBaseline(baseline_path);  // a partial update keeps the other cases
  }
  for (const std::string& s : flags.scenes) {
    if (std::find(suite.scenes.begin(), suite.scenes.end(), s) == suite.scenes.end()) {
      throw InputError("--scene " + s + ": not a scene of suite " + flags.suite);
    }
  }
  std::vector<Case> cases;
  for (const Case& c : suite.Cases()) {
    if (flags.scenes.empty() || std::find(flags.scenes.begin(), flags.scenes.end(), c.scene) != flags.scenes.end()) {
      cases.push_back(c);
    }
  }
  // The cache and the reports never replace the suite, its baseline (unless asked to) or a scene.
  std::vector<fs::path> inputs = {flags.suite};
  if (!flags.update_baseline) inputs.push_back(baseline_path);
  for (const std::string& s : suite.scenes) {
    inputs.push_back(sim::ResolveScene(s, flags.scenes_dir));
    sim::LoadScene(inputs.back());
  }
  CheckOutputsSpareInputs({{"--cache", flags.cache}, {"--json", flags.json}, {"--junit", flags.junit}}, inputs);
  std::printf("suite %s (%s): %zu cases, methods", suite.name.c_str(), flags.suite.c_str(), cases.size());
  for (const std::string& m : suite.methods) std::printf(" %s", m.c_str());
  std::printf("; cache %s\n", flags.cache.c_str());
  std::fflush(stdout);

  // 2. Every case: dataset, tracking and evaluation, learning. Scratch files go to a private folder.
  const fs::path work = fs::temp_directory_path() / ("softbench_regress_" + std::to_string(getpid()));
  fs::create_directories(work);
  struct Cleanup {
    fs::path dir;
    ~Cleanup() {
      std::error_code ec;
      fs::remove_all(dir, ec);
    }
  } cleanup{work};
  Results results;
  std::map<std::string, double> seconds;
  for (size_t i = 0; i < cases.size(); ++i) {
    const Case& c = cases[i];
    const std::string step = "[" + std::to_string(i + 1) + "/" + std::to_string(cases.size()) + "] " + c.Id() + ":";
    const auto tc = std::chrono::steady_clock::now();
    bool cached = false;
    try {
      const fs::path dir = EnsureDataset(c, flags, step, &cached);
      if (cached) std::printf("%s dataset cached in %s\n", step.c_str(), dir.string().c_str());
      std::fflush(stdout);
      results[c.Id()] = MeasureCase(suite, dir, work, flags, step);
    } catch (const InputError& e) {
      // Name the case: the same scene may run at several lengths and sizes.
      throw InputError("suite " + flags.suite + ", case " + c.Id() + ": " + e.what());
    }
    seconds[c.Id()] = SecondsSince(tc);
    std::fflush(stdout);
  }
  if (!flags.json.empty()) WriteFileAtomically(flags.json, ResultsJson(suite, results, seconds).dump(2) + "\n");

  // 3. A new baseline, or the comparison with the stored one.
  if (flags.update_baseline) {
    WriteFileAtomically(baseline_path, regress::BaselineToJson(suite, results, baseline ? baseline->results : Results{}));
    regress::Baseline written = regress::LoadBaseline(baseline_path);
    std::printf("%s", regress::FormatTable(regress::Compare(suite, written, results)).c_str());
    std::printf("wrote baseline %s (%zu cases) in %.1f s\n", baseline_path.string().c_str(), results.size(),
                SecondsSince(t0));
    return;
  }
  const std::vector<regress::Row> rows = regress::Compare(suite, *baseline, results);
  std::printf("against baseline %s:\n%s", baseline_path.string().c_str(), regress::FormatTable(rows).c_str());
  if (!flags.junit.empty()) WriteFileAtomically(flags.junit, regress::ToJUnitXml(suite, rows, seconds));
  int worse = 0;
  for (const regress::Row& r : rows) worse += r.verdict == regress::Verdict::kWorse;
  std::printf("suite %s: %zu cases in %.1f s\n", suite.name.c_str(), cases.size(), SecondsSince(t0));
  std::fflush(stdout);
  if (worse > 0) {
    throw RegressionFailure(std::to_string(worse) + " metric" + (worse == 1 ? "" : "s") +
                            " regressed against " + baseline_path.string() + " (the WORSE lines above)");
  }
}

}  // namespace

void AddRegressCommand(CLI::App& app) {
  auto flags = std::make_shared<RegressFlags>();
  CLI::App* cmd = app.add_subcommand(
      "regress",
      "Accuracy regression suite: generate (or reuse cached) datasets for every case of a suite file, track, "
      "evaluate and learn them, and compare every metric (E, Hausdorff, per-marker error, prediction error) with "
      "a baseline within the suite's tolerances. Exit 0: nothing worse; 1: something regressed; 2: bad input "
      "(docs/regress.md)");
  cmd->add_option("suite", flags->suite, "Suite file (e.g. suites/ci.json)")->required();
  cmd->add_option("--baseline", flags->baseline, "Baseline file (default: SUITE with .json -> .baseline.json)");
  cmd->add_flag("--update-baseline", flags->update_baseline,
                "Write the measured numbers as the new baseline instead of comparing (with --scene: only those "
                "cases are replaced)");
  cmd->add_option("--junit", flags->junit, "Write the comparison as JUnit XML to this file (for CI systems)");
  cmd->add_option("--json", flags->json, "Write the measured numbers and per-case wall times as JSON to this file");
  cmd->add_option("--cache", flags->cache, "Folder of cached datasets, keyed by scene file, hand model, seed, "
                                           "frames, size and software version")
      ->capture_default_str();
  cmd->add_flag("--regenerate", flags->regenerate, "Simulate every dataset again, replacing cached ones");
  cmd->add_option("--scene", flags->scenes, "Run only this scene of the suite (repeatable)");
  cmd->add_option("--scenes-dir", flags->scenes_dir, "Folder of named scenes")->capture_default_str();
  cmd->add_flag("--quiet", flags->quiet, "No progress bars (the one line per step stays)");
  cmd->callback([flags] { RunRegress(*flags); });
}

}  // namespace softbench::apps
