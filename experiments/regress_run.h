#pragma once
// Running a regression suite's cases (docs/regress.md): each case's dataset simulated or taken from
// the cache (keyed by everything that determines it), tracked and evaluated (vision::EvaluateDataset:
// E, Hausdorff, per-marker error), and a small network trained on the NG track, whose test-set
// contour error is one more metric. experiments/regress_suite.h compares the numbers with a baseline.
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiments/regress_suite.h"
#include "learning/contour_model.h"
#include "learning/samples.h"
#include "sim/scene.h"

namespace softbench::experiments::regress {

// The cache key file written into each cached dataset folder once it is complete.
inline constexpr const char* kCacheKeyFile = "regress_cache_key.json";

struct RunOptions {
  std::filesystem::path suite_file;  // names the suite in messages
  std::filesystem::path cache = "out/regress_cache";
  bool regenerate = false;           // simulate every dataset again, replacing cached ones
  std::filesystem::path scenes_dir = sim::DefaultScenesDir();
  bool progress = true;              // progress bars on stderr
  // One line of progress per step ("[1/4] round_ball/seed1/120f/160x120: generated 120 frames in 2.1 s"),
  // and a warning; both may be empty (nothing said).
  std::function<void(const std::string&)> say;
  std::function<void(const std::string&)> warn;
};

// What one `regress` run reads and runs, checked before the slow work.
struct Plan {
  Suite suite;
  std::filesystem::path baseline_path;    // the baseline file compared with (or written)
  std::optional<Baseline> baseline;       // read unless a full update replaces it
  std::vector<Case> cases;                // the suite's, or those of `only_scenes`
  std::vector<std::filesystem::path> inputs;  // what no output may replace: suite, baseline, scene files
};

// Reads the suite, its baseline ("" = SUITE with .json -> .baseline.json; required unless
// `update_baseline`, kept for a partial update) and every scene, and picks the cases of `only_scenes`
// (empty: all). Throws InputError naming the file for anything missing or malformed.
Plan PlanRun(const std::filesystem::path& suite_file, const std::filesystem::path& baseline_file, bool update_baseline,
             const std::vector<std::string>& only_scenes, const std::filesystem::path& scenes_dir);

// Everything that determines a generated dataset: the scene file's text, the hand model's files, the
// case's seed, length and size, and the software version (SHA-256 of the files).
nlohmann::json CacheKey(const std::filesystem::path& scene_path, const Case& c);

// The case's dataset: the cached folder when its key matches (`*cached` true), else a fresh
// simulation written there, its key last (a folder without it is never taken for a complete one).
std::filesystem::path EnsureDataset(const Case& c, const RunOptions& options, const std::string& step, bool* cached);

// Mean over the test samples of the mean node distance between the network's contour and the
// tracked one, px; NaN without test samples.
double TestContourErrorPx(const learning::ContourModel& model, const learning::SampleSet& test);

// Tracks, evaluates and learns one case's dataset `dir` (scratch files in `work`): the metrics of the
// suite's methods ("ng.hausdorff_mean_px", …; NaN where not measurable).
std::map<std::string, double> MeasureCase(const Suite& suite, const std::filesystem::path& dir,
                                          const std::filesystem::path& work, const RunOptions& options,
                                          const std::string& step);

struct RunResult {
  Results results;                        // case id -> metric -> value
  std::map<std::string, double> seconds;  // case id -> wall time
};

// Every case in turn, scratch files in a private temporary folder. An InputError names the suite
// file and the case.
RunResult RunCases(const Suite& suite, const std::vector<Case>& cases, const RunOptions& options);

// {"suite", "software_version", "results": {case: {metric: value or null}}, "seconds": {case: s}}.
nlohmann::json ResultsToJson(const Suite& suite, const Results& results, const std::map<std::string, double>& seconds);

}  // namespace softbench::experiments::regress
