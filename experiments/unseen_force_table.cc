#include <fmt/printf.h>

#include <cmath>

#include "experiments/unseen_force_comparison.h"

namespace softbench::experiments {
namespace {

std::string Row(const char* name, const learning::PredictorScore& s) {
  return fmt::sprintf("  %-20s %10.3f %10.3f %10.3f %10.3f\n", name, s.tracked.mean_px, s.tracked.hausdorff_px,
                      s.exact.mean_px, s.exact.hausdorff_px);
}

double Gain(double network, double nn) { return nn > 0 ? 1 - network / nn : NAN; }

// One force level's mean errors of network / nearest neighbour / interpolation over `count` queries.
// A level can get no query: its cycle lies beyond the compared frames, or none of its frames squeezes.
std::string LevelMeans(const PredictorMeans& mean, int count) {
  if (count == 0) return "     n/a (no query)";
  return fmt::sprintf("%8.3f / %8.3f / %8.3f  (%d)", mean[0], mean[1], mean[2], count);
}

}  // namespace

std::string ScoreTable(const CompareRun& run, const UnseenForceReport& report) {
  std::string text;
  const learning::ComparisonResult& result = report.result;
  const NodePairing& pairing = report.pairing;
  text +=
      fmt::sprintf("%d queries (squeezing frames; %d with tracked nodes, %d with an exact contour); node pairing: %s",
                   result.queries, result.tracked_references, result.exact_references, pairing.method.c_str());
  if (pairing.method.find("nearest") != std::string::npos) {
    text += fmt::sprintf(" (mean %.2f px, max %.2f px)", pairing.mean_px, pairing.max_px);
  }
  text += fmt::sprintf("\n  %-20s %10s %10s %10s %10s\n", "px", "tracked", "tracked", "exact", "exact");
  text += fmt::sprintf("  %-20s %10s %10s %10s %10s\n", "predictor", "mean", "Hausdorff", "mean", "Hausdorff");
  text += Row("network", result.network);
  text += Row("nearest_neighbour", result.nearest_neighbour);
  text += Row("interpolation", result.interpolation);
  text += Row("ridge regression", result.ridge);
  if (report.has_grid_nodes) {
    text += fmt::sprintf("  (exact: the %zu contour nodes of the %d; the rest are grid nodes, inside the outline)\n",
                         report.on_contour.size(), run.model.node_count);
  }
  text += fmt::sprintf("  %-20s %10s %10s %10.3f %10.3f\n", "(tracked nodes)", "", "", report.tracker_vs_exact.mean_px,
                       report.tracker_vs_exact.hausdorff_px);
  text += fmt::sprintf("  network gain over nearest neighbour (mean error): tracked %+.1f %%, exact %+.1f %%\n",
                       100 * Gain(result.network.tracked.mean_px, result.nearest_neighbour.tracked.mean_px),
                       100 * Gain(result.network.exact.mean_px, result.nearest_neighbour.exact.mean_px));
  text += fmt::sprintf(
      "  per unseen force level, exact (and tracked) mean px: network / nearest neighbour / interpolation "
      "(queries)\n");
  for (const LevelScore& l : report.levels) {
    text += fmt::sprintf("    %6.2f deg: %s; tracked %s\n", l.peak_deg,
                         LevelMeans(l.exact_mean_px, l.exact_queries).c_str(),
                         LevelMeans(l.tracked_mean_px, l.tracked_queries).c_str());
  }
  text += fmt::sprintf("  queries outside the training input range (> 10 %% of it): %d of %zu (", report.outside_any,
                       report.query_frames.size());
  for (int i = 0; i < learning::kInputCount; ++i) {
    text += fmt::sprintf("%s%s %d", i ? ", " : "", learning::kInputNames[i], report.outside[i]);
  }
  text += fmt::sprintf(")\n");
  const Coverage& c = report.coverage;
  text += fmt::sprintf(
      "  nearest training input (normalised distance): queries median %.4f, p90 %.4f; the model's test "
      "samples median %.4f, p90 %.4f\n",
      c.query_median, c.query_p90, c.test_median, c.test_p90);
  const int counts[2] = {c.near_queries, c.far_queries};
  const PredictorMeans* means[2] = {&c.near_exact_mean_px, &c.far_exact_mean_px};
  for (int g = 0; g < 2; ++g) {
    text += fmt::sprintf(
        "    %s queries (%s the test p90): %d, exact mean px network / NN / interpolation %.3f / %.3f / "
        "%.3f\n",
        g ? "far" : "near", g ? "farther than" : "within", counts[g], (*means[g])[0], (*means[g])[1], (*means[g])[2]);
  }
  if (report.between.empty()) {
    text += "  between two forces (Fig. 11): no two training grasps with the same finger positions\n";
    return text;
  }
  const learning::BetweenForcesCheck& first = report.between[0];
  text += fmt::sprintf(
      "  between two forces (Fig. 11): training frames %d and %d (fingers %.3f apart, forces %.3f, "
      "normalised)\n",
      first.frame_a, first.frame_b, first.finger_distance, first.force_distance);
  for (const auto& b : report.between) {
    if (b.moving_nodes == 0) {
      text += fmt::sprintf(
          "    w = %.2f: no node moves >= 1 px between the two grasps (their forces do not change the "
          "contour); estimate %.2f px from a, %.2f px from b\n",
          b.weight, b.distance_to_a_px, b.distance_to_b_px);
      continue;
    }
    text += fmt::sprintf(
        "    w = %.2f: %d moving nodes, mean position %.2f along a -> b, %.0f %% between, %.2f px to a, "
        "%.2f px to b: %s\n",
        b.weight, b.moving_nodes, b.mean_t, 100 * b.between_fraction, b.distance_to_a_px, b.distance_to_b_px,
        b.nearer_closer ? "nearer the closer force" : "NOT nearer the closer force");
  }
  return text;
}

}  // namespace softbench::experiments
