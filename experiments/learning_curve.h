#pragma once
// `softbench learn-curve` (issue 21): how much measured data the contour network needs, and where it
// earns its place over look-up. From one scene it simulates a training run of N squeeze cycles whose
// force levels (peak finger angles) spread over a range, and three test runs: force levels between the
// trained ones (interpolation), beyond them (extrapolation) and the trained range with another finger
// spread (a changed grasp). For K = 1, 2, 4, ... cycles of the training run it trains a network on the
// exact markers of those cycles, predicts every squeezing frame of each test run from its sensors with
// the network, nearest neighbour, linear interpolation and ridge regression (learning/baselines.h), and
// scores each against the frame's exact visible boundary.
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/gnuplot_plot.h"
#include "sim/scene.h"

namespace softbench::experiments {

struct LearningCurveOptions {
  std::string scene = sim::kDefaultScene;
  std::filesystem::path scenes_dir = sim::DefaultScenesDir();
  std::vector<int> cycle_counts{1, 2, 4, 8};  // K: training cycles per model, each <= levels
  int levels = 8;                 // force levels (cycles) of the training run
  double half_range_deg = 5;      // trained peaks: the scene's mean peak ± this
  double grasp_spread_deg = 10;   // the changed grasp: the scene's finger spread plus this
  int width = 160, height = 120;
  uint64_t seed = 1;
  int hidden = 20;
  int epochs = 3000;
  int early_stop = 300;           // epochs without a better held-out error (1/4 of the K cycles' frames)
  bool progress = true;
  std::function<void(const std::string&)> say;  // one line per step; may be empty
};

// The predictors, in this order everywhere.
inline constexpr std::array<const char*, 4> kCurvePredictors = {"network", "nearest_neighbour", "interpolation",
                                                                 "ridge"};

// One model (K cycles) on one test set, over the test set's squeezing frames: each predictor's mean
// distance (px) of its contour to the exact visible boundary, and its mean node-to-node error against
// the frame's exact markers (what the model predicts; no floor: hidden markers count as they are; NaN on
// the changed grasp, whose rest pose picks other markers).
struct CurvePoint {
  int cycles = 0;
  std::string test_set;  // "interpolation", "extrapolation", "grasp"
  int queries = 0;
  std::array<double, 4> exact_mean_px{};
  std::array<double, 4> marker_mean_px{};
  double train_mse = 0;  // the network's, normalised outputs
};

struct LearningCurveResult {
  std::string scene;
  std::vector<double> trained_peaks_deg;                 // the training run's levels, cycle order
  std::vector<std::pair<std::string, std::vector<double>>> test_peaks_deg;  // per test set
  std::vector<std::pair<std::string, double>> marker_floor_px;  // per test set: the exact markers' own
                                                                // mean distance to the exact boundary
  std::vector<CurvePoint> points;
};

// Checks the options (the scene loads, K in 1..levels, the levels' peaks valid). Throws InputError.
void ValidateLearningCurveOptions(const LearningCurveOptions& options);

// Simulates the four runs into `folder` (train, interpolation, extrapolation, grasp) and fills the curve.
LearningCurveResult RunLearningCurve(const LearningCurveOptions& options, const std::filesystem::path& folder);

nlohmann::json LearningCurveToJson(const LearningCurveResult& result);

// Mean error against K, one curve per predictor and the exact markers' floor, one plot per test set
// (learn_curve_SET.png in `folder`).
std::vector<PlotJob> LearningCurvePlots(const LearningCurveResult& result, const std::filesystem::path& folder);

// What `learn-curve` prints: one row per K and test set.
std::string LearningCurveTable(const LearningCurveResult& result);

}  // namespace softbench::experiments
