// softbench learn-curve: the contour network against look-up as the training data grow (issue 21):
// flags -> experiments/learning_curve.h -> the printed table, the JSON and the plots.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "apps/commands.h"
#include "apps/flag_checks.h"
#include "common/atomic_output.h"
#include "common/error.h"
#include "common/gnuplot_plot.h"
#include "common/number_list.h"
#include "common/output_guard.h"
#include "experiments/learning_curve.h"
#include "sim/scene.h"

namespace softbench::apps {
namespace {
namespace fs = std::filesystem;

struct LearnCurveFlags {
  experiments::LearningCurveOptions options;
  std::string cycles = "1,2,4,8";
  std::string size = "160x120";
  std::string out;  // default out/learn_curve_SCENE
  bool force = false;
  bool quiet = false;
};

void RunLearnCurve(LearnCurveFlags flags) {
  experiments::LearningCurveOptions& o = flags.options;
  o.cycle_counts.clear();
  for (const double k : ParseNumberList("--cycles", flags.cycles, "training cycles per model")) {
    if (k != static_cast<int>(k)) throw InputError("--cycles = '" + flags.cycles + "': expected whole numbers");
    o.cycle_counts.push_back(static_cast<int>(k));
  }
  std::tie(o.width, o.height) = ParseSizeFlag(flags.size);
  o.progress = !flags.quiet;
  o.say = [](const std::string& line) {
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
  };
  experiments::ValidateLearningCurveOptions(o);  // before the folder is made
  const fs::path out = flags.out.empty() ? fs::path("out") / ("learn_curve_" + o.scene) : fs::path(flags.out);
  CheckOutputSparesInputs(out, {sim::ResolveScene(o.scene, o.scenes_dir)}, "--out");
  AtomicOutputDir folder(out, flags.force);
  const experiments::LearningCurveResult result = experiments::RunLearningCurve(o, folder.staging());
  WriteFileAtomically(folder.staging() / "learn_curve.json", experiments::LearningCurveToJson(result).dump(2) + "\n");
  RenderPlots(experiments::LearningCurvePlots(result, folder.staging()));
  folder.Commit();
  std::fputs(experiments::LearningCurveTable(result).c_str(), stdout);
  std::printf("wrote %s: learn_curve.json, learn_curve_{interpolation,extrapolation,grasp}.png and 4 datasets\n",
              out.string().c_str());
}

}  // namespace

void AddLearnCurveCommand(CLI::App& app) {
  auto flags = std::make_shared<LearnCurveFlags>();
  experiments::LearningCurveOptions& o = flags->options;
  CLI::App* cmd = app.add_subcommand(
      "learn-curve", "Train the contour network on K squeeze cycles of a simulated run (K = 1, 2, 4, 8) and score "
                     "it, nearest neighbour, interpolation and ridge regression against the exact boundary on "
                     "force levels between and beyond the trained ones and on a changed grasp: JSON and plots "
                     "(docs/learning.md, learn-curve)");
  cmd->add_option("SCENE", o.scene, "Scene name or .json")->capture_default_str();
  cmd->add_option("--scenes-dir", o.scenes_dir, "Folder of named scenes")->capture_default_str();
  cmd->add_option("--cycles", flags->cycles, "Comma-separated K: training cycles per model")->capture_default_str();
  cmd->add_option("--levels", o.levels, "Force levels (squeeze cycles) of the training run")->capture_default_str();
  cmd->add_option("--half-range", o.half_range_deg, "Trained peaks: the scene's mean peak finger angle ± this (deg)")
      ->capture_default_str();
  cmd->add_option("--grasp-spread", o.grasp_spread_deg, "The changed grasp: the scene's finger spread plus this (deg)")
      ->check(FiniteIn(-90, 90))
      ->capture_default_str();
  cmd->add_option("--size", flags->size, "Frame size WIDTHxHEIGHT")->capture_default_str();
  cmd->add_option("--seed", o.seed, "Seed of the runs, the splits and the initial weights")->capture_default_str();
  cmd->add_option("--hidden", o.hidden, "Hidden tanh units")->check(FiniteIn(1, 10000))->capture_default_str();
  cmd->add_option("--epochs", o.epochs, "Maximum SCG epochs per model")->check(FiniteIn(1, 1e7))->capture_default_str();
  cmd->add_option("--early-stop", o.early_stop, "Stop when the held-out error has not improved for this many epochs")
      ->check(FiniteIn(0, 1e7))
      ->capture_default_str();
  cmd->add_option("--out", flags->out, "Folder to write (default: out/learn_curve_SCENE)");
  cmd->add_flag("--force", flags->force, "Replace an existing --out folder that softbench wrote");
  cmd->add_flag("--quiet", flags->quiet, "No progress bars");
  cmd->callback([flags] { RunLearnCurve(*flags); });
}

}  // namespace softbench::apps
