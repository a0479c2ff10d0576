// softbench stress: the trackers against one camera degradation (issue 20, part 3): flags ->
// experiments/stress_sweep.h -> a dataset per level, stress.json, stress.csv and two plots, all
// written into the --out folder at once. Bad input throws InputError (exit 2).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <tuple>
#include <string>
#include <vector>

#include "apps/commands.h"
#include "apps/flag_checks.h"
#include "common/atomic_output.h"
#include "common/error.h"
#include "common/gnuplot_plot.h"
#include "common/number_list.h"
#include "common/output_guard.h"
#include "experiments/stress_sweep.h"
#include "sim/scene.h"

namespace softbench::apps {
namespace {
namespace fs = std::filesystem;

struct StressFlags {
  experiments::StressOptions options;
  std::string levels = "0,2,4,8,16";
  std::string size = "320x240";
  bool force = false;
  bool no_chan_vese = false;
  bool quiet = false;
};

void RunStressCommand(StressFlags flags) {
  experiments::StressOptions& o = flags.options;
  o.levels = ParseNumberList("--levels", flags.levels, "the levels of the axis");
  std::tie(o.width, o.height) = ParseSizeFlag(flags.size);
  o.chan_vese = !flags.no_chan_vese;
  o.progress = !flags.quiet;
  o.say = [](const std::string& line) {
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
  };
  experiments::ValidateStressOptions(o);  // before the folder is made
  const fs::path out = o.out.empty() ? fs::path("out") / ("stress_" + o.scene + "_" + o.axis) : o.out;
  CheckOutputSparesInputs(out, {sim::ResolveScene(o.scene, o.scenes_dir)}, "--out");
  AtomicOutputDir folder(out, flags.force);
  const experiments::StressResult result = experiments::RunStress(o, folder.staging());
  WriteFileAtomically(folder.staging() / "stress.json", experiments::StressToJson(result).dump(2) + "\n");
  WriteFileAtomically(folder.staging() / "stress.csv", experiments::StressToCsv(result));
  RenderPlots(experiments::StressPlots(result, folder.staging()));
  folder.Commit();
  std::printf("%-10s %12s %12s %12s %10s %10s\n", o.axis.c_str(), "NG H (px)", "CV H (px)", "markers (px)", "E NG",
              "E HSV");
  for (const experiments::StressLevel& l : result.levels) {
    std::printf("%-10g %12.3f %12.3f %12.3f %10.2e %10.2e\n", l.level, l.ng_hausdorff_px, l.chan_vese_hausdorff_px,
                l.marker_mean_px, l.e_proposed, l.e_classical);
  }
  std::printf("wrote %s: stress.json, stress.csv, stress_tracking.png, stress_segmentation.png and %zu datasets\n",
              out.string().c_str(), result.levels.size());
}

}  // namespace

void AddStressCommand(CLI::App& app) {
  auto flags = std::make_shared<StressFlags>();
  experiments::StressOptions& o = flags->options;
  CLI::App* cmd = app.add_subcommand(
      "stress", "Simulate a scene at each level of one camera degradation (noise, blur, JPEG, exposure drift, "
                "vignetting) and score NG, Chan-Vese and the classical HSV segmentation at every level: JSON, "
                "CSV and plots (docs/vision.md, stress)");
  cmd->add_option("SCENE", o.scene, "Scene name or .json")->capture_default_str();
  cmd->add_option("--scenes-dir", o.scenes_dir, "Folder of named scenes")->capture_default_str();
  cmd->add_option("--axis", o.axis, "The degradation varied: noise, blur, jpeg, exposure, vignetting")
      ->check(CLI::IsMember({"noise", "blur", "jpeg", "exposure", "vignetting"}))
      ->capture_default_str();
  cmd->add_option("--levels", flags->levels, "Comma-separated levels of the axis (its unit: docs/scenes.md)")
      ->capture_default_str();
  cmd->add_option("--camera-model", o.base_camera, "The camera model every level starts from (a preset)")
      ->capture_default_str();
  cmd->add_option("--frames", o.frames, "Frames per level")->check(FiniteIn(2, 100000))->capture_default_str();
  cmd->add_option("--size", flags->size, "Frame size WIDTHxHEIGHT")->capture_default_str();
  cmd->add_option("--seed", o.seed, "Seed of every level's run (the same motion at every level)")->capture_default_str();
  cmd->add_option("--out", o.out, "Folder to write (default: out/stress_SCENE_AXIS)");
  cmd->add_flag("--force", flags->force, "Replace an existing --out folder that softbench wrote");
  cmd->add_flag("--no-chan-vese", flags->no_chan_vese, "Leave the Chan-Vese baseline out (faster)");
  cmd->add_flag("--quiet", flags->quiet, "No progress bars");
  cmd->callback([flags] { RunStressCommand(*flags); });
}

}  // namespace softbench::apps
