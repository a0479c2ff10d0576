// softbench regress: the accuracy regression suite (issue 5, part 1; docs/regress.md). For every case
// of a suite file (scene x seed x length x size) it generates the dataset or reuses a cached one, tracks
// and evaluates it (vision::EvaluateDataset: E, Hausdorff, per-marker error), trains a small network on
// the NG track and measures its test-set contour error, then compares every metric with a baseline
// file within the suite's tolerances. Exit code 0: nothing got worse; 1: something regressed; 2: bad
// input (InputError). Flags -> experiments/regress_run.h (the cases) and regress_suite.h (the
// comparison) -> the printed table and the files.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "apps/commands.h"
#include "common/atomic_output.h"
#include "common/error.h"
#include "common/output_guard.h"
#include "experiments/regress_run.h"
#include "experiments/regress_suite.h"
#include "sim/scene.h"

namespace softbench::apps {
namespace {
namespace fs = std::filesystem;
namespace regress = experiments::regress;
using regress::Case;
using regress::Results;
using regress::Suite;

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

// A run that regressed: main prints the message and exits with 1.
class RegressionFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

void RunRegress(const RegressFlags& flags) {
  const auto t0 = std::chrono::steady_clock::now();
  // 1. Every input is checked before the slow work: suite, baseline, scenes.
  const regress::Plan plan =
      regress::PlanRun(flags.suite, flags.baseline, flags.update_baseline, flags.scenes, flags.scenes_dir);
  const Suite& suite = plan.suite;
  const fs::path& baseline_path = plan.baseline_path;
  const std::optional<regress::Baseline>& baseline = plan.baseline;
  const std::vector<Case>& cases = plan.cases;
  // The cache and the reports never replace the suite, its baseline (unless asked to) or a scene.
  CheckOutputsSpareInputs({{"--cache", flags.cache}, {"--json", flags.json}, {"--junit", flags.junit}}, plan.inputs);
  std::printf("suite %s (%s): %zu cases, methods", suite.name.c_str(), flags.suite.c_str(), cases.size());
  for (const std::string& m : suite.methods) std::printf(" %s", m.c_str());
  std::printf("; cache %s\n", flags.cache.c_str());
  std::fflush(stdout);

  // 2. Every case: dataset, tracking and evaluation, learning.
  regress::RunOptions options;
  options.suite_file = flags.suite;
  options.cache = flags.cache;
  options.regenerate = flags.regenerate;
  options.scenes_dir = flags.scenes_dir;
  options.progress = !flags.quiet;
  options.say = [](const std::string& line) {
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
  };
  options.warn = [](const std::string& line) { std::fprintf(stderr, "warning: %s\n", line.c_str()); };
  const regress::RunResult run = regress::RunCases(suite, cases, options);
  const Results& results = run.results;
  const std::map<std::string, double>& seconds = run.seconds;
  if (!flags.json.empty()) {
    WriteFileAtomically(flags.json, regress::ResultsToJson(suite, results, seconds).dump(2) + "\n");
  }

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
