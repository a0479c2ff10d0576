#pragma once
// `softbench stress` (issue 20, part 3): the trackers against a camera degradation. One scene is
// simulated at each level of one camera-model axis (read noise, blur, JPEG quality, exposure drift,
// vignetting; sim/camera_model.h), each dataset is evaluated with the NG tracker, Chan-Vese and the
// classical HSV segmentation (vision::EvaluateDataset), and the figures are gathered per level: a
// JSON, a CSV and gnuplot plots of Hausdorff, E and per-marker error against the level.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/gnuplot_plot.h"
#include "sim/camera_model.h"
#include "sim/scene.h"

namespace softbench::experiments {

// The axes a sweep may vary, as named on the command line.
inline constexpr const char* kStressAxes[] = {"noise", "blur", "jpeg", "exposure", "vignetting"};

// Sets axis `axis` of `camera` to `level`: noise = read_noise (grey levels), blur = blur_px,
// jpeg = jpeg_quality (0 = lossless), exposure = exposure_drift, vignetting = vignetting. Throws
// InputError naming the axis when it is unknown.
void SetStressAxis(const std::string& axis, double level, sim::CameraModelSpec* camera);

struct StressOptions {
  std::string scene = sim::kDefaultScene;
  std::filesystem::path scenes_dir = sim::DefaultScenesDir();
  std::string axis = "noise";
  std::vector<double> levels = {0, 2, 4, 8, 16};
  // Every level starts from this camera model (a preset), the axis set on top of it.
  std::string base_camera = "ideal";
  int frames = 120;
  int width = 320, height = 240;
  uint64_t seed = 1;
  bool chan_vese = true;
  bool progress = true;
  std::filesystem::path out;  // the sweep's folder: a dataset per level, stress.json/.csv, plots
  std::function<void(const std::string&)> say;  // one line per step (may be empty)
};

// One level's figures (NaN where not measured).
struct StressLevel {
  double level = 0;
  std::string dataset;            // the level's dataset folder, relative to the sweep's folder
  double ng_hausdorff_px = 0;     // mean Hausdorff of the NG tracker
  double chan_vese_hausdorff_px = 0;
  double e_proposed = 0;          // segmentation error E (eq. 1), GNG colour
  double e_classical = 0;         // E, classical HSV
  double marker_mean_px = 0;      // per-marker error of the NG nodes
  long ng_lost = 0, chan_vese_lost = 0;
};

struct StressResult {
  std::string scene;
  std::string axis;
  std::string base_camera;
  int frames = 0, width = 0, height = 0;
  uint64_t seed = 0;
  std::vector<StressLevel> levels;
};

// The scene of one level: `base` at the sweep's size and length, its camera model the base preset
// with the axis set to `level`. Throws InputError naming the level when that scene is invalid.
sim::Scene LevelScene(const sim::Scene& base, const StressOptions& options, double level);

// Checks the options (scene, axis, levels, size) and throws InputError listing what is wrong.
void ValidateStressOptions(const StressOptions& options);

// Simulates and evaluates every level into `folder` (a dataset `LEVEL_NAME/` per level).
StressResult RunStress(const StressOptions& options, const std::filesystem::path& folder);

nlohmann::json StressToJson(const StressResult& result);
// level,ng_hausdorff_px,chan_vese_hausdorff_px,e_proposed,e_classical,marker_mean_px,ng_lost,chan_vese_lost
std::string StressToCsv(const StressResult& result);
// Hausdorff (NG, Chan-Vese), per-marker error and E (proposed, classical) against the level.
std::vector<PlotJob> StressPlots(const StressResult& result, const std::filesystem::path& folder);

}  // namespace softbench::experiments
