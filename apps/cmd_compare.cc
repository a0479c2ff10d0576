// softbench compare: a trained contour model against the simulator on grasps it never saw (Cretu et
// al. 2012, Figs. 11-12): flags -> experiments/unseen_force_comparison.h -> the printed tables, the
// picture and the JSON. Bad input throws InputError (exit 2).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "apps/commands.h"
#include "apps/flag_checks.h"
#include "common/atomic_output.h"
#include "common/error.h"
#include "dataset/image_file.h"
#include "experiments/unseen_force_comparison.h"
#include "learning/samples.h"
#include "sim/scene.h"

namespace softbench::apps {
namespace {
namespace fs = std::filesystem;

struct CompareFlags {
  experiments::UnseenForceOptions options;
  std::string json;
  std::string picture;  // empty: OUT/compare.png
  bool quiet = false;
};

void RunCompare(const CompareFlags& flags) {
  experiments::UnseenForceOptions options = flags.options;
  options.progress = !flags.quiet;
  options.other_outputs = {{"--json", flags.json}, {"--picture", flags.picture}};

  experiments::CompareRun run = experiments::PlanCompareRun(options);
  PrintWarnings(run.warnings);
  experiments::SimulateCompareRun(options, &run);
  const dataset::DatasetInfo& trained = run.sets.info;
  const std::string took =
      run.reused ? "reused" : std::to_string(static_cast<int>(std::lround(run.simulate_seconds))) + " s";
  std::printf("scene %s: trained peaks %s deg -> unseen %s deg; %d frames %dx%d, seed %llu -> %s (%s)\n",
              run.scene.name.c_str(), experiments::JoinDegrees(run.trained_peaks_deg).c_str(),
              experiments::JoinDegrees(run.unseen_peaks_deg).c_str(), run.scene.render.frames, trained.width,
              trained.height, static_cast<unsigned long long>(run.seed), run.out.string().c_str(), took.c_str());

  const experiments::UnseenForceReport report = experiments::ScoreCompareRun(run, options);
  std::fputs(experiments::ScoreTable(run, report).c_str(), stdout);

  const fs::path picture = flags.picture.empty() ? run.out / "compare.png" : fs::path(flags.picture);
  dataset::WriteImageFile(picture, experiments::DrawComparisonPicture(run, report));
  std::printf("picture: %s (frame %d)\n", picture.string().c_str(), report.query_frames[report.shown_query]);
  if (!flags.json.empty()) {
    WriteFileAtomically(flags.json, experiments::ToJson(run, report, options, picture).dump(2) + "\n");
    std::printf("wrote %s\n", flags.json.c_str());
  }
}

}  // namespace

void AddCompareCommand(CLI::App& app) {
  auto flags = std::make_shared<CompareFlags>();
  CLI::App* cmd = app.add_subcommand(
      "compare", "Drive the simulated hand to force levels the model never saw, track them with the same tracker "
                 "and score the predicted contours (network, nearest neighbour, interpolation) against the "
                 "tracked and the exact contours (Cretu et al. 2012, Figs. 11-12)");
  cmd->add_option("model", flags->options.model, "Model file written by `softbench train`")->required();
  cmd->add_option("--scene", flags->options.scene,
                  "Scene name or .json (default: the training dataset's scene, else the model's object)");
  cmd->add_option("--scenes-dir", flags->options.scenes_dir, "Folder of named scenes")->capture_default_str();
  cmd->add_option("--out", flags->options.out, "Compare dataset folder to write (default: out/compare_SCENE)");
  cmd->add_option("--json", flags->json, "Write the numbers as JSON to this file");
  cmd->add_option("--picture", flags->picture, "Fig. 11/12-like picture to write (default: OUT/compare.png)");
  cmd->add_option("--seed", flags->options.seed, "Seed of the compare run (default: the training dataset's seed + 1)");
  cmd->add_option("--frames", flags->options.frames, "Frames to simulate (default: the training dataset's count)")
      ->check(FiniteIn(1, 100000));
  cmd->add_option("--queries", flags->options.queries, "At most this many squeezing frames are queried")->capture_default_str();
  cmd->add_flag("--force", flags->options.force, "Replace an existing non-empty --out folder");
  cmd->add_flag("--reuse", flags->options.reuse,
                "Use an existing --out dataset of the same scene, seed, size, rate and length instead of simulating "
                "it again (e.g. for a second model of the same training dataset)");
  cmd->add_flag("--quiet", flags->quiet, "No progress bars");
  cmd->add_option("--track", flags->options.track,
                  "A track.csv of the compare run made beforehand with `softbench track` (e.g. with --reuse, by "
                  "the tracker that made the training track) instead of tracking it now");
  cmd->add_option("--contour-nodes", flags->options.contour_nodes,
                  "With --track: its first N nodes lie on the contour, the rest are grid nodes (default: the "
                  "model's resampling count, else all)")
      ->check(FiniteIn(1, 100000));
  cmd->callback([flags] {
    const experiments::UnseenForceOptions& o = flags->options;
    if (o.queries < 1) throw InputError("--queries = " + std::to_string(o.queries) + ", expected >= 1");
    if (o.reuse && o.force) throw InputError("--reuse and --force exclude each other");
    if (!o.track.empty() && !o.reuse) {
      throw InputError("--track needs --reuse (a track of a compare run that exists already)");
    }
    RunCompare(*flags);
  });
}

}  // namespace softbench::apps
