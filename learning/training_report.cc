#include "learning/training_report.h"

#include <fmt/printf.h>

#include "learning/contour_resampling.h"

namespace softbench::learning {
namespace {

std::string Sci(double v) { return fmt::sprintf("%.3g", v); }

}  // namespace

std::string TrainingReport(const TrainTestSets& sets, const ContourModel& model, const std::string& split,
                           uint64_t seed, int skip_cycles) {
  std::string text;
  text += fmt::sprintf("samples: %d train, %d test (split %s, seed %llu); %d lost frames skipped", sets.train.size(),
                       sets.test.size(), split.c_str(), static_cast<unsigned long long>(seed), sets.lost_frames);
  if (skip_cycles > 0) {
    text += fmt::sprintf(", %d frames of the first %d squeeze cycle(s) left out", sets.skipped_frames, skip_cycles);
  }
  text += "\n";
  if (sets.resampling.enabled()) {
    const ContourResampling& r = sets.resampling;
    text += fmt::sprintf("contours resampled (%s): %d of %d track nodes -> %d nodes about the centre (%.2f, %.2f) px",
                         ToString(r.mode), r.contour_nodes, r.input_nodes, r.points, r.centre_x, r.centre_y);
    if (r.input_nodes > r.contour_nodes) {
      text += fmt::sprintf(", %d grid nodes passed through", r.input_nodes - r.contour_nodes);
    }
    text += "\n";
  }
  text +=
      fmt::sprintf("network: 6 -> %d tanh -> %d linear; %d epochs (%s), %.1f s\n", model.network.shape().hidden,
                   2 * model.node_count, model.training.epochs, model.training.status.c_str(), model.training.seconds);
  text += fmt::sprintf("train MSE %s, test MSE %s (normalised outputs); RMS error %.2f px train, %.2f px test\n",
                       Sci(model.training.train_mse).c_str(), Sci(model.training.test_mse).c_str(),
                       RmsErrorPx(model, sets.train), RmsErrorPx(model, sets.test));
  // What the data allow: contours of (nearly) the same inputs that disagree cannot all be fitted.
  // An upper estimate of the noise: it includes the contour's change across the pairs' input distances,
  // so it is given at three radii; where it does not fall as the radius shrinks, it is noise or history
  // (no function of the six inputs fits below it), where it does, the smallest radius is the closer one.
  bool header = false;
  for (const double radius : {0.02, 0.01, 0.005}) {
    const RepeatabilityFloor floor = EstimateRepeatabilityFloor(model, sets.all, radius);
    if (floor.pairs == 0) continue;
    text += fmt::sprintf("%s%d pairs within %g: MSE %s (RMS %.2f px)",
                         header ? "; " : "repeatability floor (upper estimate: pairs of samples with inputs within r, normalised): ",
                         floor.pairs, radius, Sci(floor.normalized_mse).c_str(), floor.rms_px);
    header = true;
  }
  if (header) text += "\n";
  return text;
}

}  // namespace softbench::learning
