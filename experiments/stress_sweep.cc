#include "experiments/stress_sweep.h"

#include <cmath>
#include <cstdio>

#include "common/error.h"
#include "common/json_number.h"
#include "dataset/dataset.h"
#include "sim/dataset_writer.h"
#include "vision/dataset_evaluation.h"
#include "vision/tracker_settings.h"

namespace softbench::experiments {
namespace fs = std::filesystem;

namespace {

std::string LevelName(const std::string& axis, double level) {
  char text[64];
  std::snprintf(text, sizeof text, "%s_%g", axis.c_str(), level);
  return text;
}

}  // namespace

// The scene of one level: the base scene at the sweep's size and length, its camera model the base
// preset with the axis set to `level`. Throws InputError naming the level when it is out of range.
sim::Scene LevelScene(const sim::Scene& base, const StressOptions& o, double level) {
  sim::Scene scene = base;
  scene.render.frames = o.frames;
  scene.render.width = o.width;
  scene.render.height = o.height;
  scene.camera_model = sim::CameraModelPreset(o.base_camera, "--camera-model");
  SetStressAxis(o.axis, level, &scene.camera_model);
  char where[96];
  std::snprintf(where, sizeof where, " at %s level %g", o.axis.c_str(), level);
  scene.Validate("scene " + scene.name + where);
  return scene;
}

void SetStressAxis(const std::string& axis, double level, sim::CameraModelSpec* camera) {
  if (axis == "noise") {
    camera->read_noise = level;
  } else if (axis == "blur") {
    camera->blur_px = level;
  } else if (axis == "jpeg") {
    camera->jpeg_quality = static_cast<int>(std::lround(level));
  } else if (axis == "exposure") {
    camera->exposure_drift = level;
  } else if (axis == "vignetting") {
    camera->vignetting = level;
  } else {
    throw InputError("--axis = '" + axis + "', expected noise, blur, jpeg, exposure or vignetting");
  }
}

void ValidateStressOptions(const StressOptions& o) {
  sim::CameraModelSpec probe;
  SetStressAxis(o.axis, 0, &probe);  // the axis exists
  if (o.levels.empty() || o.levels.size() > 50) {
    throw InputError("--levels: " + std::to_string(o.levels.size()) + " levels, expected 1 to 50");
  }
  if (o.axis == "jpeg") {
    for (double l : o.levels) {
      if (l != std::round(l)) throw InputError("--levels: JPEG quality " + std::to_string(l) + " is not an integer");
    }
  }
  // Each level's scene must be valid: the scene file, the size, the length, the level's range.
  const sim::Scene base = sim::LoadScene(sim::ResolveScene(o.scene, o.scenes_dir));
  for (double l : o.levels) LevelScene(base, o, l);
}

StressResult RunStress(const StressOptions& o, const fs::path& folder) {
  ValidateStressOptions(o);
  const sim::Scene base = sim::LoadScene(sim::ResolveScene(o.scene, o.scenes_dir));
  StressResult result;
  result.scene = base.name;
  result.axis = o.axis;
  result.base_camera = o.base_camera;
  result.frames = o.frames;
  result.width = o.width;
  result.height = o.height;
  result.seed = o.seed;
  for (size_t i = 0; i < o.levels.size(); ++i) {
    const double level = o.levels[i];
    const sim::Scene scene = LevelScene(base, o, level);
    StressLevel l;
    l.level = level;
    l.dataset = LevelName(o.axis, level);
    sim::GenerateOptions generate;
    generate.out_dir = folder / l.dataset;
    generate.seed = o.seed;
    generate.progress = o.progress;
    const sim::GenerateSummary made = sim::GenerateDataset(scene, generate);
    vision::EvaluationOptions eval;
    const dataset::DatasetInfo info = dataset::ReadInfo(dataset::DatasetPaths{generate.out_dir}.Info());
    eval.params = vision::MakeParams(vision::TrackerSettings{}, info);
    eval.chan_vese = o.chan_vese;
    eval.progress = o.progress;
    const vision::DatasetEvaluation ev = vision::EvaluateDataset(generate.out_dir, eval);
    l.ng_hausdorff_px = ev.ng.Mean();
    l.chan_vese_hausdorff_px = ev.chan_vese ? ev.chan_vese->Mean() : NAN;
    l.e_proposed = ev.e_proposed;
    l.e_classical = ev.e_classical;
    l.marker_mean_px = ev.markers ? ev.markers->mean_px : NAN;
    l.ng_lost = ev.ng.lost;
    l.chan_vese_lost = ev.chan_vese ? ev.chan_vese->lost : 0;
    result.levels.push_back(l);
    if (o.say) {
      char line[256];
      std::snprintf(line, sizeof line,
                    "[%zu/%zu] %s %g: simulated in %.1f s; Hausdorff NG %.3f px, Chan-Vese %.3f px; E %.2e (HSV %.2e)",
                    i + 1, o.levels.size(), o.axis.c_str(), level, made.seconds, l.ng_hausdorff_px,
                    l.chan_vese_hausdorff_px, l.e_proposed, l.e_classical);
      o.say(line);
    }
  }
  return result;
}

nlohmann::json StressToJson(const StressResult& r) {
  nlohmann::json levels = nlohmann::json::array();
  for (const StressLevel& l : r.levels) {
    levels.push_back({{"level", l.level},
                      {"dataset", l.dataset},
                      {"ng_hausdorff_px", NumberOrNull(l.ng_hausdorff_px)},
                      {"chan_vese_hausdorff_px", NumberOrNull(l.chan_vese_hausdorff_px)},
                      {"e_proposed", NumberOrNull(l.e_proposed)},
                      {"e_classical", NumberOrNull(l.e_classical)},
                      {"marker_mean_px", NumberOrNull(l.marker_mean_px)},
                      {"ng_lost_frames", l.ng_lost},
                      {"chan_vese_lost_frames", l.chan_vese_lost}});
  }
  return {{"scene", r.scene}, {"axis", r.axis},     {"base_camera", r.base_camera}, {"frames", r.frames},
          {"width", r.width}, {"height", r.height}, {"seed", r.seed},              {"levels", levels}};
}

std::string StressToCsv(const StressResult& r) {
  std::string csv = "level,ng_hausdorff_px,chan_vese_hausdorff_px,e_proposed,e_classical,marker_mean_px,ng_lost,"
                    "chan_vese_lost\n";
  auto num = [](double v) {
    char text[32] = "";
    if (std::isfinite(v)) std::snprintf(text, sizeof text, "%.6g", v);
    return std::string(text);
  };
  for (const StressLevel& l : r.levels) {
    csv += num(l.level) + "," + num(l.ng_hausdorff_px) + "," + num(l.chan_vese_hausdorff_px) + "," +
           num(l.e_proposed) + "," + num(l.e_classical) + "," + num(l.marker_mean_px) + "," +
           std::to_string(l.ng_lost) + "," + std::to_string(l.chan_vese_lost) + "\n";
  }
  return csv;
}

std::vector<PlotJob> StressPlots(const StressResult& r, const fs::path& folder) {
  const std::string x_label = r.axis == "noise"      ? "read noise (grey levels)"
                              : r.axis == "blur"     ? "blur sigma (px)"
                              : r.axis == "jpeg"     ? "JPEG quality (0 = lossless)"
                              : r.axis == "exposure" ? "exposure drift (relative amplitude)"
                                                     : "vignetting (share lost at the corners)";
  const auto series = [&](const std::string& title, double StressLevel::*field, const std::string& color) {
    PlotSeries s;
    s.title = title;
    s.style = "linespoints";
    s.color = color;
    for (const StressLevel& l : r.levels) {
      s.x.push_back(l.level);
      s.y.push_back(l.*field);
    }
    return s;
  };
  PlotJob errors;
  errors.plot.title = r.scene + ": tracking error against " + x_label;
  errors.plot.x_label = x_label;
  errors.plot.y_label = "px";
  errors.plot.height_px = 420;
  errors.plot.series = {series("Hausdorff, NG", &StressLevel::ng_hausdorff_px, "#1f77b4"),
                        series("Hausdorff, Chan-Vese", &StressLevel::chan_vese_hausdorff_px, "#9467bd"),
                        series("per-marker error, NG", &StressLevel::marker_mean_px, "#d62728")};
  errors.png = folder / "stress_tracking.png";
  PlotJob e;
  e.plot.title = r.scene + ": segmentation error E (eq. 1) against " + x_label;
  e.plot.x_label = x_label;
  e.plot.y_label = "E (misclassified share of the frame)";
  e.plot.height_px = 420;
  e.plot.series = {series("E, GNG colour (proposed)", &StressLevel::e_proposed, "#1f77b4"),
                   series("E, classical HSV", &StressLevel::e_classical, "#ff7f0e")};
  e.png = folder / "stress_segmentation.png";
  return {errors, e};
}

}  // namespace softbench::experiments
