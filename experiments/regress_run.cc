#include "experiments/regress_run.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "common/atomic_output.h"
#include "common/content_hash.h"
#include "common/error.h"
#include "common/json_input.h"
#include "common/json_number.h"
#include "common/version.h"
#include "dataset/dataset.h"
#include "learning/comparison.h"
#include "learning/contour_metrics.h"
#include "learning/training_data.h"
#include "sim/dataset_writer.h"
#include "sim/model_loader.h"
#include "vision/dataset_evaluation.h"
#include "vision/frame_source.h"
#include "vision/tracker_settings.h"

namespace softbench::experiments::regress {
namespace fs = std::filesystem;

namespace {

double SecondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void Say(const RunOptions& options, const std::string& line) {
  if (options.say) options.say(line);
}

bool Has(const Suite& s, const char* method) {
  return std::find(s.methods.begin(), s.methods.end(), method) != s.methods.end();
}

}  // namespace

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

fs::path EnsureDataset(const Case& c, const RunOptions& options, const std::string& step, bool* cached) {
  const fs::path scene_path = sim::ResolveScene(c.scene, options.scenes_dir);
  sim::Scene scene = sim::LoadScene(scene_path);
  scene.render.frames = c.frames;
  scene.render.width = c.width;
  scene.render.height = c.height;
  scene.Validate("scene " + scene.name + " in suite " + options.suite_file.string());
  const nlohmann::json key = CacheKey(scene_path, c);
  const std::string hash = Sha256Hex(key.dump()).substr(0, 16);  // 64 bits name the folder
  const fs::path dir = options.cache / (scene.name + "_" + std::to_string(c.width) + "x" +
                                                std::to_string(c.height) + "_" + std::to_string(c.frames) + "f_seed" +
                                                std::to_string(c.seed) + "_" + hash);
  const fs::path key_file = dir / kCacheKeyFile;
  if (!options.regenerate && fs::is_regular_file(key_file) && fs::is_regular_file(dir / "dataset.json")) {
    try {
      if (ParseJson(ReadFile(key_file, kMaxJsonFileBytes), key_file.string()) == key) {
        *cached = true;
        return dir;
      }
    } catch (const InputError&) {
      // A damaged key file: regenerate.
    }
  }
  *cached = false;
  fs::create_directories(options.cache);
  sim::GenerateOptions generate;
  generate.out_dir = dir;
  generate.force = true;  // an incomplete or stale folder of this key is replaced
  generate.seed = c.seed;
  generate.progress = options.progress;
  const sim::GenerateSummary summary = sim::GenerateDataset(scene, generate);
  // The key goes in last: a folder without it is never taken for a complete cached dataset.
  WriteFileAtomically(key_file, key.dump(2) + "\n");
  char line[256];
  std::snprintf(line, sizeof line, "%s generated %d frames in %.1f s", step.c_str(), summary.frames, summary.seconds);
  Say(options, line);
  return dir;
}

double TestContourErrorPx(const learning::ContourModel& model, const learning::SampleSet& test) {
  if (test.size() == 0) return NAN;
  const Eigen::MatrixXd predicted = model.Predict(test.inputs);
  double sum = 0;
  for (int s = 0; s < test.size(); ++s) {
    sum += learning::MeanPointError(learning::ContourColumn(predicted, s), learning::ContourColumn(test.outputs, s));
  }
  return sum / test.size();
}

std::map<std::string, double> MeasureCase(const Suite& suite, const fs::path& dir, const fs::path& work,
                                          const RunOptions& run, const std::string& step) {
  std::map<std::string, double> m;
  // Tracking and evaluation: one pass runs NG, the classical HSV segmentation and Chan-Vese.
  const auto t0 = std::chrono::steady_clock::now();
  const vision::FrameSource probe(dir);
  vision::EvaluationOptions options;
  options.params = vision::MakeParams(suite.tracker, probe.info());
  if (!suite.tracker.hsv_rect.empty()) options.hsv_rect = vision::ParseRect("tracker.hsv_rect", suite.tracker.hsv_rect);
  options.chan_vese = Has(suite, "chan-vese");
  options.progress = run.progress;
  const vision::DatasetEvaluation ev = vision::EvaluateDataset(dir, options);
  for (const std::string& w : ev.warnings) {
    if (run.warn) run.warn(step + " " + w);
  }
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
  char line[256];
  std::snprintf(line, sizeof line, "%s tracked and evaluated in %.1f s (%d nodes, %ld NG frames lost)", step.c_str(),
                SecondsSince(t0), ev.nodes, ev.ng.lost);
  Say(run, line);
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
  std::snprintf(line, sizeof line, "%s trained 6-%d-%d network (%d train, %d test samples, split %s) in %.1f s: test "
                "error %.3f px", step.c_str(), train.hidden, 2 * outcome.model.node_count, sets.train.size(),
                sets.test.size(), suite.learning.split.c_str(), SecondsSince(t1), m["ng.prediction_test_px"]);
  Say(run, line);
  return m;
}

RunResult RunCases(const Suite& suite, const std::vector<Case>& cases, const RunOptions& options) {
  const fs::path work = fs::temp_directory_path() / ("softbench_regress_" + std::to_string(getpid()));
  fs::create_directories(work);
  struct Cleanup {
    fs::path dir;
    ~Cleanup() {
      std::error_code ec;
      fs::remove_all(dir, ec);
    }
  } cleanup{work};
  RunResult run;
  for (size_t i = 0; i < cases.size(); ++i) {
    const Case& c = cases[i];
    const std::string step = "[" + std::to_string(i + 1) + "/" + std::to_string(cases.size()) + "] " + c.Id() + ":";
    const auto tc = std::chrono::steady_clock::now();
    bool cached = false;
    try {
      const fs::path dir = EnsureDataset(c, options, step, &cached);
      if (cached) Say(options, step + " dataset cached in " + dir.string());
      run.results[c.Id()] = MeasureCase(suite, dir, work, options, step);
    } catch (const InputError& e) {
      // Name the case: the same scene may run at several lengths and sizes.
      throw InputError("suite " + options.suite_file.string() + ", case " + c.Id() + ": " + e.what());
    }
    run.seconds[c.Id()] = SecondsSince(tc);
  }
  return run;
}

nlohmann::json ResultsToJson(const Suite& suite, const Results& results, const std::map<std::string, double>& seconds) {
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

Plan PlanRun(const fs::path& suite_file, const fs::path& baseline_file, bool update_baseline,
             const std::vector<std::string>& only_scenes, const fs::path& scenes_dir) {
  Plan plan;
  plan.suite = LoadSuite(suite_file);
  const Suite& suite = plan.suite;
  plan.baseline_path = baseline_file;
  if (plan.baseline_path.empty()) plan.baseline_path = fs::path(suite_file).replace_extension(".baseline.json");
  std::error_code ec;  // a name too long for the system is no baseline file either
  if (!update_baseline) {
    if (!fs::exists(plan.baseline_path, ec)) {
      throw InputError(plan.baseline_path.string() + ": no such baseline file (write one with --update-baseline)");
    }
    plan.baseline = LoadBaseline(plan.baseline_path);
    if (plan.baseline->suite != suite.name) {
      throw InputError(plan.baseline_path.string() + ": suite = \"" + plan.baseline->suite + "\", expected \"" +
                       suite.name + "\" (the baseline of another suite)");
    }
  } else if (!only_scenes.empty() && fs::exists(plan.baseline_path, ec)) {
    plan.baseline = LoadBaseline(plan.baseline_path);  // a partial update keeps the other cases
  }
  const auto listed = [](const std::vector<std::string>& list, const std::string& s) {
    return std::find(list.begin(), list.end(), s) != list.end();
  };
  for (const std::string& s : only_scenes) {
    if (!listed(suite.scenes, s)) throw InputError("--scene " + s + ": not a scene of suite " + suite_file.string());
  }
  for (const Case& c : suite.Cases()) {
    if (only_scenes.empty() || listed(only_scenes, c.scene)) plan.cases.push_back(c);
  }
  plan.inputs = {suite_file};
  if (!update_baseline) plan.inputs.push_back(plan.baseline_path);
  for (const std::string& s : suite.scenes) {
    plan.inputs.push_back(sim::ResolveScene(s, scenes_dir));
    sim::LoadScene(plan.inputs.back());
  }
  return plan;
}

}  // namespace softbench::experiments::regress
