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
using experiments::PredictorMeans;

struct CompareFlags {
  std::string model;
  std::string scene;  // empty: the training dataset's scene, else the model's object
  std::string scenes_dir = sim::DefaultScenesDir().string();
  std::string out;      // empty: out/compare_SCENE
  std::string json;
  std::string picture;  // empty: OUT/compare.png
  std::optional<uint64_t> seed;  // default: the training dataset's seed + 1
  std::optional<int> frames;     // default: the training dataset's frame count
  int queries = 300;
  bool force = false;
  bool reuse = false;  // an existing compare dataset of the same scene, seed, size, rate and length is used as is
  bool quiet = false;
  std::string track;       // empty: track the compare run now; else a track.csv of it made beforehand
  std::optional<int> contour_nodes;  // with --track: its leading contour nodes (default: the model's, else all)
};

void PrintRow(const char* name, const learning::PredictorScore& s) {
  std::printf("  %-20s %10.3f %10.3f %10.3f %10.3f\n", name, s.tracked.mean_px, s.tracked.hausdorff_px,
              s.exact.mean_px, s.exact.hausdorff_px);
}

double Gain(double network, double nn) { return nn > 0 ? 1 - network / nn : NAN; }

// One force level's mean errors of network / nearest neighbour / interpolation over `count` queries.
// A level can get no query: its cycle lies beyond the compared frames, or none of its frames squeezes.
std::string LevelMeans(const PredictorMeans& mean, int count) {
  if (count == 0) return "     n/a (no query)";
  char text[64];
  std::snprintf(text, sizeof text, "%8.3f / %8.3f / %8.3f  (%d)", mean[0], mean[1], mean[2], count);
  return text;
}

void PrintScores(const experiments::CompareRun& run, const experiments::UnseenForceReport& report) {
  const learning::ComparisonResult& result = report.result;
  const experiments::NodePairing& pairing = report.pairing;
  std::printf("%d queries (squeezing frames; %d with tracked nodes, %d with an exact contour); node pairing: %s",
              result.queries, result.tracked_references, result.exact_references, pairing.method.c_str());
  if (pairing.method.find("nearest") != std::string::npos) {
    std::printf(" (mean %.2f px, max %.2f px)", pairing.mean_px, pairing.max_px);
  }
  std::printf("\n  %-20s %10s %10s %10s %10s\n", "px", "tracked", "tracked", "exact", "exact");
  std::printf("  %-20s %10s %10s %10s %10s\n", "predictor", "mean", "Hausdorff", "mean", "Hausdorff");
  PrintRow("network", result.network);
  PrintRow("nearest_neighbour", result.nearest_neighbour);
  PrintRow("interpolation", result.interpolation);
  if (report.has_grid_nodes) {
    std::printf("  (exact: the %zu contour nodes of the %d; the rest are grid nodes, inside the outline)\n",
                report.on_contour.size(), run.model.node_count);
  }
  std::printf("  %-20s %10s %10s %10.3f %10.3f\n", "(tracked nodes)", "", "", report.tracker_vs_exact.mean_px,
              report.tracker_vs_exact.hausdorff_px);
  std::printf("  network gain over nearest neighbour (mean error): tracked %+.1f %%, exact %+.1f %%\n",
              100 * Gain(result.network.tracked.mean_px, result.nearest_neighbour.tracked.mean_px),
              100 * Gain(result.network.exact.mean_px, result.nearest_neighbour.exact.mean_px));
  std::printf("  per unseen force level, exact (and tracked) mean px: network / nearest neighbour / interpolation "
              "(queries)\n");
  for (const experiments::LevelScore& l : report.levels) {
    std::printf("    %6.2f deg: %s; tracked %s\n", l.peak_deg, LevelMeans(l.exact_mean_px, l.exact_queries).c_str(),
                LevelMeans(l.tracked_mean_px, l.tracked_queries).c_str());
  }
  std::printf("  queries outside the training input range (> 10 %% of it): %d of %zu (", report.outside_any,
              report.query_frames.size());
  for (int i = 0; i < learning::kInputCount; ++i) {
    std::printf("%s%s %d", i ? ", " : "", learning::kInputNames[i], report.outside[i]);
  }
  std::printf(")\n");
  const experiments::Coverage& c = report.coverage;
  std::printf("  nearest training input (normalised distance): queries median %.4f, p90 %.4f; the model's test "
              "samples median %.4f, p90 %.4f\n",
              c.query_median, c.query_p90, c.test_median, c.test_p90);
  const int counts[2] = {c.near_queries, c.far_queries};
  const PredictorMeans* means[2] = {&c.near_exact_mean_px, &c.far_exact_mean_px};
  for (int g = 0; g < 2; ++g) {
    std::printf("    %s queries (%s the test p90): %d, exact mean px network / NN / interpolation %.3f / %.3f / "
                "%.3f\n",
                g ? "far" : "near", g ? "farther than" : "within", counts[g], (*means[g])[0], (*means[g])[1],
                (*means[g])[2]);
  }
  if (report.between.empty()) {
    std::printf("  between two forces (Fig. 11): no two training grasps with the same finger positions\n");
    return;
  }
  const learning::BetweenForcesCheck& first = report.between[0];
  std::printf("  between two forces (Fig. 11): training frames %d and %d (fingers %.3f apart, forces %.3f, "
              "normalised)\n",
              first.frame_a, first.frame_b, first.finger_distance, first.force_distance);
  for (const auto& b : report.between) {
    if (b.moving_nodes == 0) {
      std::printf("    w = %.2f: no node moves >= 1 px between the two grasps (their forces do not change the "
                  "contour); estimate %.2f px from a, %.2f px from b\n",
                  b.weight, b.distance_to_a_px, b.distance_to_b_px);
      continue;
    }
    std::printf("    w = %.2f: %d moving nodes, mean position %.2f along a -> b, %.0f %% between, %.2f px to a, "
                "%.2f px to b: %s\n",
                b.weight, b.moving_nodes, b.mean_t, 100 * b.between_fraction, b.distance_to_a_px, b.distance_to_b_px,
                b.nearer_closer ? "nearer the closer force" : "NOT nearer the closer force");
  }
}

void RunCompare(const CompareFlags& flags) {
  experiments::UnseenForceOptions options;
  options.model = flags.model;
  options.scene = flags.scene;
  options.scenes_dir = flags.scenes_dir;
  options.out = flags.out;
  options.seed = flags.seed;
  options.frames = flags.frames;
  options.queries = flags.queries;
  options.force = flags.force;
  options.reuse = flags.reuse;
  options.progress = !flags.quiet;
  options.track = flags.track;
  options.contour_nodes = flags.contour_nodes;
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
  PrintScores(run, report);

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
  cmd->add_option("model", flags->model, "Model file written by `softbench train`")->required();
  cmd->add_option("--scene", flags->scene,
                  "Scene name or .json (default: the training dataset's scene, else the model's object)");
  cmd->add_option("--scenes-dir", flags->scenes_dir, "Folder of named scenes")->capture_default_str();
  cmd->add_option("--out", flags->out, "Compare dataset folder to write (default: out/compare_SCENE)");
  cmd->add_option("--json", flags->json, "Write the numbers as JSON to this file");
  cmd->add_option("--picture", flags->picture, "Fig. 11/12-like picture to write (default: OUT/compare.png)");
  cmd->add_option("--seed", flags->seed, "Seed of the compare run (default: the training dataset's seed + 1)");
  cmd->add_option("--frames", flags->frames, "Frames to simulate (default: the training dataset's count)")
      ->check(FiniteIn(1, 100000));
  cmd->add_option("--queries", flags->queries, "At most this many squeezing frames are queried")->capture_default_str();
  cmd->add_flag("--force", flags->force, "Replace an existing non-empty --out folder");
  cmd->add_flag("--reuse", flags->reuse,
                "Use an existing --out dataset of the same scene, seed, size, rate and length instead of simulating "
                "it again (e.g. for a second model of the same training dataset)");
  cmd->add_flag("--quiet", flags->quiet, "No progress bars");
  cmd->add_option("--track", flags->track,
                  "A track.csv of the compare run made beforehand with `softbench track` (e.g. with --reuse, by "
                  "the tracker that made the training track) instead of tracking it now");
  cmd->add_option("--contour-nodes", flags->contour_nodes,
                  "With --track: its first N nodes lie on the contour, the rest are grid nodes (default: the "
                  "model's resampling count, else all)")
      ->check(FiniteIn(1, 100000));
  cmd->callback([flags] {
    if (flags->queries < 1) throw InputError("--queries = " + std::to_string(flags->queries) + ", expected >= 1");
    if (flags->reuse && flags->force) throw InputError("--reuse and --force exclude each other");
    if (!flags->track.empty() && !flags->reuse) {
      throw InputError("--track needs --reuse (a track of a compare run that exists already)");
    }
    RunCompare(*flags);
  });
}

}  // namespace softbench::apps
