#include "sim/scene.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <type_traits>

#include "common/atomic_output.h"
#include "common/error.h"
#include "common/json_fields.h"
#include "common/output_guard.h"

#ifndef SOFTBENCH_SOURCE_DIR
#define SOFTBENCH_SOURCE_DIR "."
#endif

namespace softbench::sim {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string Num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

}  // namespace

std::array<int, 3> ElementCounts(const ObjectSpec& o) {
  std::array<int, 3> counts{};
  for (int i = 0; i < 3; ++i) {
    counts[i] = static_cast<int>(std::lround(2 * o.size_m[i] / o.element_spacing_m)) + 1;
  }
  return counts;
}

namespace {

// The problems found in a scene, each "field = value, expected ...", reported together.
class Problems {
 public:
  void Need(bool ok, const std::string& field, double value, const std::string& expected) {
    if (!ok || !std::isfinite(value)) Add(field + " = " + Num(value) + ", expected " + expected);
  }
  void Add(std::string problem) { list_.push_back(std::move(problem)); }
  bool empty() const { return list_.empty(); }
  void ThrowIfAny(const std::string& source) const {
    if (list_.empty()) return;
    std::string message = source + ": ";
    for (size_t i = 0; i < list_.size(); ++i) message += (i ? "; " : "") + list_[i];
    throw InputError(message);
  }

 private:
  std::vector<std::string> list_;
};

void CheckObject(const ObjectSpec& o, Problems& p) {
  if (!IsSafePathComponent(o.name)) {
    p.Add("object.name = '" + o.name + "', expected " + kSafePathComponentRule);
  }
  if (o.shape != "ellipsoid" && o.shape != "box" && o.shape != "cylinder") {
    p.Add("object.shape = '" + o.shape + "', expected ellipsoid, box or cylinder");
  }
  for (int i = 0; i < 3; ++i) {
    const std::string idx = "[" + std::to_string(i) + "]";
    p.Need(o.size_m[i] > 0.005 && o.size_m[i] <= 0.15, "object.size_m" + idx, o.size_m[i], "in (0.005, 0.15] m");
  }
  p.Need(o.element_spacing_m >= 0.004 && o.element_spacing_m <= 0.05, "object.element_spacing_m", o.element_spacing_m,
         "in [0.004, 0.05] m");
  if (p.empty()) {
    const std::array<int, 3> counts = ElementCounts(o);
    for (int i = 0; i < 3; ++i) {
      p.Need(counts[i] >= 3 && counts[i] <= 15, "object.size_m[" + std::to_string(i) + "] / element_spacing_m",
             counts[i], "3..15 elements along each axis");
    }
  }
  p.Need(o.element_radius_m > 0 && o.element_radius_m < 0.03, "object.element_radius_m", o.element_radius_m,
         "in (0, 0.03) m");
  p.Need(o.skin_inflate_m >= 0 && o.skin_inflate_m <= o.element_radius_m, "object.skin_inflate_m", o.skin_inflate_m,
         "in [0, element_radius_m] m");
  p.Need(o.mass_kg > 0 && o.mass_kg < 5, "object.mass_kg", o.mass_kg, "in (0, 5) kg");
  p.Need(o.stiffness_timeconst_s > 0 && o.stiffness_timeconst_s < 1, "object.stiffness_timeconst_s",
         o.stiffness_timeconst_s, "in (0, 1) s");
  p.Need(o.coupling_timeconst_s > 0 && o.coupling_timeconst_s < 1, "object.coupling_timeconst_s",
         o.coupling_timeconst_s, "in (0, 1) s");
  p.Need(o.damping_ratio > 0, "object.damping_ratio", o.damping_ratio, "> 0");
  p.Need(o.element_stiffness_N_m >= 0 && o.element_stiffness_N_m <= 1e4, "object.element_stiffness_N_m",
         o.element_stiffness_N_m, "in [0, 10000] N/m");
  p.Need(o.element_armature_kg >= 0 && o.element_armature_kg <= 1, "object.element_armature_kg", o.element_armature_kg,
         "in [0, 1] kg");
  p.Need(o.friction > 0, "object.friction", o.friction, "> 0");
  for (int i = 0; i < 3; ++i) {
    p.Need(o.color[i] >= 0 && o.color[i] <= 1, "object.color[" + std::to_string(i) + "]", o.color[i], "in [0, 1]");
  }
  if (o.has_target) {
    p.Need(o.target_youngs_modulus_kPa >= 0.1 && o.target_youngs_modulus_kPa <= 1e5, "object.target.youngs_modulus_kPa",
           o.target_youngs_modulus_kPa, "in [0.1, 100000] kPa");
    p.Need(o.target_poisson_ratio >= 0 && o.target_poisson_ratio < 0.5, "object.target.poisson_ratio",
           o.target_poisson_ratio, "in [0, 0.5)");
    if (o.target_source.empty()) p.Add("object.target.source is empty, expected the published data it comes from");
  }
  p.Need(o.grid_lines >= 2 && o.grid_lines <= 20, "object.grid_lines", o.grid_lines, "2..20");
}

// The pedestal stays under the object, hidden by it from the top camera.
void CheckPedestal(const PedestalSpec& pedestal, const ObjectSpec& o, Problems& p) {
  if (!pedestal.enabled) return;
  p.Need(pedestal.height_m >= 0.01 && pedestal.height_m <= 0.2, "pedestal.height_m", pedestal.height_m,
         "in [0.01, 0.2] m");
  const double half_width = std::min(o.size_m[0], o.size_m[1]);
  p.Need(pedestal.radius_m >= 0.005 && pedestal.radius_m < half_width, "pedestal.radius_m", pedestal.radius_m,
         "in [0.005, " + Num(half_width) + ") m (under the object: less than its smaller horizontal half size)");
  p.Need(pedestal.glue_radius_m >= 0 && pedestal.glue_radius_m <= pedestal.radius_m, "pedestal.glue_radius_m",
         pedestal.glue_radius_m, "in [0, radius_m] m");
  if (pedestal.glue_radius_m > 0 && o.shape == "cylinder") {
    p.Add("pedestal.glue_radius_m = " + Num(pedestal.glue_radius_m) +
          ", expected 0 for a cylinder (glue is for ellipsoids and boxes)");
  }
}

void CheckCamera(const CameraSpec& camera, const CameraModelSpec& cm, Problems& p) {
  p.Need(camera.height_m > 0.1 && camera.height_m < 3, "camera.height_m", camera.height_m, "in (0.1, 3) m");
  p.Need(camera.fovy_deg > 5 && camera.fovy_deg < 120, "camera.fovy_deg", camera.fovy_deg, "in (5, 120) degrees");
  p.Need(cm.read_noise >= 0 && cm.read_noise <= 64, "camera_model.read_noise", cm.read_noise, "in [0, 64] grey levels");
  p.Need(cm.shot_noise >= 0 && cm.shot_noise <= 16, "camera_model.shot_noise", cm.shot_noise, "in [0, 16] grey levels");
  p.Need(cm.blur_px >= 0 && cm.blur_px <= 10, "camera_model.blur_px", cm.blur_px, "in [0, 10] px");
  p.Need(cm.vignetting >= 0 && cm.vignetting <= 0.8, "camera_model.vignetting", cm.vignetting, "in [0, 0.8]");
  p.Need(cm.exposure_drift >= 0 && cm.exposure_drift < 0.5, "camera_model.exposure_drift", cm.exposure_drift,
         "in [0, 0.5)");
  p.Need(cm.white_balance_drift >= 0 && cm.white_balance_drift < 0.3, "camera_model.white_balance_drift",
         cm.white_balance_drift, "in [0, 0.3)");
  p.Need(cm.drift_period_s > 0 && cm.drift_period_s <= 1e6, "camera_model.drift_period_s", cm.drift_period_s,
         "in (0, 1e6] s");
  p.Need(cm.jpeg_quality >= 0 && cm.jpeg_quality <= 100, "camera_model.jpeg_quality", cm.jpeg_quality,
         "in [0, 100] (0: lossless)");
}

void CheckLook(const LightingSpec& l, const BackgroundSpec& b, Problems& p) {
  p.Need(l.intensity > 0 && l.intensity <= 1.5, "lighting.intensity", l.intensity, "in (0, 1.5]");
  p.Need(l.drift_amplitude >= 0 && l.drift_amplitude < 0.5, "lighting.drift_amplitude", l.drift_amplitude,
         "in [0, 0.5)");
  p.Need(l.drift_period_s > 0, "lighting.drift_period_s", l.drift_period_s, "> 0");
  for (int i = 0; i < 3; ++i) {
    p.Need(b.color[i] >= 0 && b.color[i] <= 1, "background.color[" + std::to_string(i) + "]", b.color[i], "in [0, 1]");
    p.Need(b.color2[i] >= 0 && b.color2[i] <= 1, "background.color2[" + std::to_string(i) + "]", b.color2[i],
           "in [0, 1]");
  }
  p.Need(b.change_start_s >= 0, "background.change_start_s", b.change_start_s, ">= 0");
  if (b.texture != "plain" && b.texture != "cloth") {
    p.Add("background.texture = '" + b.texture + "', expected plain or cloth");
  }
  if (b.distractors.size() > 16) {
    p.Add("background.distractors: " + std::to_string(b.distractors.size()) + ", at most 16");
  }
  for (size_t i = 0; i < b.distractors.size(); ++i) {
    const DistractorSpec& d = b.distractors[i];
    const std::string name = "background.distractors[" + std::to_string(i) + "]";
    if (d.shape != "box" && d.shape != "cylinder" && d.shape != "sphere") {
      p.Add(name + ".shape = '" + d.shape + "', expected box, cylinder or sphere");
    }
    for (int c = 0; c < 3; ++c) {
      p.Need(d.color[c] >= 0 && d.color[c] <= 1, name + ".color[" + std::to_string(c) + "]", d.color[c], "in [0, 1]");
      p.Need(d.size_m[c] > 0 && d.size_m[c] <= 0.1, name + ".size_m[" + std::to_string(c) + "]", d.size_m[c],
             "in (0, 0.1] m");
    }
    for (int c = 0; c < 2; ++c) {
      p.Need(std::abs(d.position_m[c]) <= 0.5, name + ".position_m[" + std::to_string(c) + "]", d.position_m[c],
             "in [-0.5, 0.5] m");
    }
  }
  p.Need(b.change_duration_s > 0, "background.change_duration_s", b.change_duration_s, "> 0");
}

void CheckScript(const ScriptSpec& script, Problems& p) {
  p.Need(script.open_deg >= 0 && script.open_deg < 140, "script.open_deg", script.open_deg, "0..140");
  p.Need(script.settle_s >= 0, "script.settle_s", script.settle_s, ">= 0");
  if (script.cycles.empty()) p.Add("script.cycles is empty, expected at least one cycle");
  for (size_t c = 0; c < script.cycles.size(); ++c) {
    const CycleSpec& cy = script.cycles[c];
    const std::string cycle = "script.cycles[" + std::to_string(c) + "].";
    p.Need(cy.close_s > 0, cycle + "close_s", cy.close_s, "> 0");
    p.Need(cy.open_s > 0, cycle + "open_s", cy.open_s, "> 0");
    p.Need(cy.hold_s >= 0, cycle + "hold_s", cy.hold_s, ">= 0");
    p.Need(cy.rest_s >= 0, cycle + "rest_s", cy.rest_s, ">= 0");
    p.Need(cy.peak_deg > script.open_deg && cy.peak_deg <= 140, cycle + "peak_deg", cy.peak_deg, "in (open_deg, 140]");
    // The deepest squeeze any finger is commanded to must stay within the proximal joint's range.
    const double max_scale = *std::max_element(script.finger_scale.begin(), script.finger_scale.end());
    const double deepest = script.open_deg + (cy.peak_deg - script.open_deg) * max_scale * script.force_scale;
    p.Need(deepest <= 140, cycle + "peak_deg * finger_scale * force_scale", deepest, "<= 140 degrees");
  }
  p.Need(script.force_scale > 0 && script.force_scale <= 2, "script.force_scale", script.force_scale, "in (0, 2]");
  for (int i = 0; i < 3; ++i) {
    p.Need(script.finger_delay_s[i] >= 0, "script.finger_delay_s[" + std::to_string(i) + "]", script.finger_delay_s[i],
           ">= 0");
    p.Need(script.finger_scale[i] > 0 && script.finger_scale[i] <= 2, "script.finger_scale[" + std::to_string(i) + "]",
           script.finger_scale[i], "in (0, 2]");
  }
}

}  // namespace

void Scene::Validate(const std::string& source) const {
  Problems p;
  if (!IsSafePathComponent(name)) p.Add("name = '" + name + "', expected " + kSafePathComponentRule);
  CheckObject(object, p);
  CheckPedestal(pedestal, object, p);
  CheckCamera(camera, camera_model, p);
  CheckLook(lighting, background, p);
  p.Need(sensors.encoder_counts_per_rev > 0, "sensors.encoder_counts_per_rev", sensors.encoder_counts_per_rev, "> 0");
  p.Need(sensors.strain_gain_counts_per_Nm > 0, "sensors.strain_gain_counts_per_Nm", sensors.strain_gain_counts_per_Nm,
         "> 0");
  p.Need(sensors.strain_noise_counts >= 0, "sensors.strain_noise_counts", sensors.strain_noise_counts, ">= 0");
  p.Need(sensors.strain_max_counts > sensors.strain_offset_counts && sensors.strain_offset_counts >= 0,
         "sensors.strain_max_counts", sensors.strain_max_counts, "> strain_offset_counts >= 0");
  p.Need(render.width >= 16 && render.width <= 640, "render.width", render.width, "16..640");
  p.Need(render.height >= 16 && render.height <= 480, "render.height", render.height, "16..480");
  // At least 1 frame/s: each frame is simulated in full, and 0.0001 frames/s meant hours of physics per frame.
  p.Need(render.fps >= 1 && render.fps <= 240, "render.fps", render.fps, "in [1, 240]");
  p.Need(render.frames >= 1 && render.frames <= 100000, "render.frames", render.frames, "1..100000");
  p.Need(hand.spread_deg >= 0 && hand.spread_deg <= 180, "hand.spread_deg", hand.spread_deg, "0..180");
  p.Need(hand.breakaway_torque_Nm > 0, "hand.breakaway_torque_Nm", hand.breakaway_torque_Nm, "> 0");
  p.Need(hand.stall_torque_Nm > hand.breakaway_torque_Nm && hand.stall_torque_Nm <= 10, "hand.stall_torque_Nm",
         hand.stall_torque_Nm, "in (breakaway_torque_Nm, 10] N.m");
  CheckScript(script, p);
  // MuJoCo clamps solref time constants below two timesteps (its "refsafe"), so smaller values would
  // silently mean the same thing.
  p.Need(object.stiffness_timeconst_s >= 2 * timestep_s, "object.stiffness_timeconst_s", object.stiffness_timeconst_s,
         ">= 2 * timestep_s (MuJoCo clamps smaller time constants)");
  p.Need(object.coupling_timeconst_s >= 2 * timestep_s, "object.coupling_timeconst_s", object.coupling_timeconst_s,
         ">= 2 * timestep_s (MuJoCo clamps smaller time constants)");
  p.Need(timestep_s >= 0.0005 && timestep_s <= 0.005, "timestep_s", timestep_s, "in [0.0005, 0.005] s");
  p.Need(solver_iterations >= 10 && solver_iterations <= 200, "solver_iterations", solver_iterations, "in [10, 200]");
  p.Need(solver_tolerance >= 1e-10 && solver_tolerance <= 1e-3, "solver_tolerance", solver_tolerance,
         "in [1e-10, 1e-3]");
  p.ThrowIfAny(source);
}

void AddClutter(Scene* scene) {
  BackgroundSpec& b = scene->background;
  b.texture = "cloth";
  const Rgb& own = scene->object.color;
  // Near the object's colour: a little darker and less saturated, what a second sponge of the same
  // kind would look like.
  const Rgb near{0.85 * own[0] + 0.05, 0.85 * own[1] + 0.05, 0.85 * own[2] + 0.05};
  // The frame's corners on the table, from the camera (above the object, looking down): clear of the
  // hand, which fills the middle. Sizes scale with the view.
  const double half_h = (0.049 + scene->camera.height_m) * std::tan(0.5 * scene->camera.fovy_deg * M_PI / 180);
  const double half_w = half_h * scene->render.width / scene->render.height;
  const double r = 0.09 * half_h;
  const auto put = [&](const char* shape, Rgb color, double fx, double fy, std::array<double, 3> size) {
    DistractorSpec d;
    d.shape = shape;
    d.color = color;
    d.position_m = {scene->object.position_m[0] + fx * half_w, scene->object.position_m[1] + fy * half_h};
    d.size_m = size;
    b.distractors.push_back(d);
  };
  put("box", {0.15, 0.30, 0.80}, -0.8, 0.75, {1.3 * r, r, 0.004});
  put("cylinder", {0.10, 0.60, 0.20}, 0.8, 0.75, {r, r, 0.004});
  put("sphere", {0.85, 0.85, 0.85}, -0.8, -0.75, {0.9 * r, 0.9 * r, 0.9 * r});
  put("box", near, 0.8, -0.75, {r, r, 0.004});
}

Scene SceneOverrides::ApplyTo(Scene scene) const {
  if (frames) scene.render.frames = *frames;
  if (width) scene.render.width = *width;
  if (height) scene.render.height = *height;
  if (fps) scene.render.fps = *fps;
  if (lighting_drift) scene.lighting.drift_amplitude = *lighting_drift;
  if (background_change_s) {
    scene.background.change = true;
    scene.background.change_start_s = *background_change_s;
  }
  if (sensor_noise) scene.sensors.strain_noise_counts = *sensor_noise;
  if (force_level) scene.script.force_scale = *force_level;
  if (!camera_model.empty()) scene.camera_model = CameraModelPreset(camera_model, "--camera-model");
  if (camera_noise) scene.camera_model.read_noise = *camera_noise;
  if (camera_blur) scene.camera_model.blur_px = *camera_blur;
  if (camera_jpeg) scene.camera_model.jpeg_quality = *camera_jpeg;
  if (clutter) AddClutter(&scene);
  return scene;
}

SensorSpec SensorPreset(const std::string& name, const std::string& source) {
  // Barrett's figures, each with its source, are in models/README.md (Sensors). The paper's F values,
  // 160-228, are readings of the 8-bit gauges (a 12-bit gauge reads about 2000 unloaded).
  SensorSpec s;  // SensorSpec's defaults are the bh8-262 preset
  s.preset = name;
  if (name == "bh8-262") return s;
  if (name != "bh8-280") throw InputError(source + ": sensors.preset = '" + name + "', expected bh8-262 or bh8-280");
  s.encoder_counts_per_rev = 4096;
  s.strain_offset_counts = 2000;
  s.strain_gain_counts_per_Nm = 1200;
  s.strain_noise_counts = 4;
  s.strain_max_counts = 4095;
  return s;
}

namespace {

// The scene file's "camera_model" section: a preset, then fields overriding it.
CameraModelSpec ReadCameraModel(const JsonFields& k) {
  CameraModelSpec c;
  k.Read("preset", c.preset);
  c = CameraModelPreset(c.preset, k.source());
  k.Read("read_noise", c.read_noise);
  k.Read("shot_noise", c.shot_noise);
  k.Read("blur_px", c.blur_px);
  k.Read("vignetting", c.vignetting);
  k.Read("exposure_drift", c.exposure_drift);
  k.Read("white_balance_drift", c.white_balance_drift);
  k.Read("drift_period_s", c.drift_period_s);
  k.Read("jpeg_quality", c.jpeg_quality);
  k.RejectUnknown();
  return c;
}

// The scene file's "background" section, with its distractors.
BackgroundSpec ReadBackground(const JsonFields& b) {
  BackgroundSpec g;
  b.Read("color", g.color);
  b.Read("change", g.change);
  b.Read("change_start_s", g.change_start_s);
  b.Read("change_duration_s", g.change_duration_s);
  b.Read("color2", g.color2);
  b.Read("texture", g.texture);
  if (b.Has("distractors")) {
    const json& list = b.Array("distractors");
    for (size_t i = 0; i < list.size(); ++i) {
      const JsonFields d(list[i], b.source(), b.Name("distractors") + "[" + std::to_string(i) + "]");
      DistractorSpec x;
      d.Read("shape", x.shape);
      d.Read("color", x.color);
      d.Read("position_m", x.position_m);
      d.Read("size_m", x.size_m);
      d.RejectUnknown();
      g.distractors.push_back(x);
    }
  }
  b.RejectUnknown();
  return g;
}

// The scene file's "object" section, with its optional material target.
ObjectSpec ReadObject(const JsonFields& o) {
  ObjectSpec x;
  o.Read("name", x.name);
  o.Read("material", x.material);
  o.Read("shape", x.shape);
  o.Read("size_m", x.size_m);
  o.Read("element_spacing_m", x.element_spacing_m);
  o.Read("element_radius_m", x.element_radius_m);
  o.Read("skin_inflate_m", x.skin_inflate_m);
  o.Read("mass_kg", x.mass_kg);
  o.Read("stiffness_timeconst_s", x.stiffness_timeconst_s);
  o.Read("coupling_timeconst_s", x.coupling_timeconst_s);
  o.Read("damping_ratio", x.damping_ratio);
  o.Read("element_stiffness_N_m", x.element_stiffness_N_m);
  o.Read("element_armature_kg", x.element_armature_kg);
  o.Read("friction", x.friction);
  o.Read("position_m", x.position_m);
  o.Read("yaw_deg", x.yaw_deg);
  o.Read("color", x.color);
  if (o.Has("target")) {
    x.has_target = true;
    const JsonFields t = o.Child("target");
    x.target_youngs_modulus_kPa = t.Get<double>("youngs_modulus_kPa");
    x.target_poisson_ratio = t.Get<double>("poisson_ratio");
    t.Read("source", x.target_source);
    t.RejectUnknown();
  }
  o.Read("grid", x.grid);
  o.Read("grid_lines", x.grid_lines);
  o.RejectUnknown();
  return x;
}

// The scene file's "sensors" section: a preset, then fields overriding it.
SensorSpec ReadSensors(const JsonFields& n) {
  SensorSpec x;
  n.Read("preset", x.preset);
  x = SensorPreset(x.preset, n.source());
  n.Read("encoder_counts_per_rev", x.encoder_counts_per_rev);
  n.Read("strain_offset_counts", x.strain_offset_counts);
  n.Read("strain_gain_counts_per_Nm", x.strain_gain_counts_per_Nm);
  n.Read("strain_noise_counts", x.strain_noise_counts);
  n.Read("strain_max_counts", x.strain_max_counts);
  n.RejectUnknown();
  return x;
}

// The scene file's "script" section: the squeeze cycles.
ScriptSpec ReadScript(const JsonFields& sc) {
  ScriptSpec x;
  sc.Read("open_deg", x.open_deg);
  sc.Read("synchronized", x.synchronized);
  sc.Read("finger_delay_s", x.finger_delay_s);
  sc.Read("finger_scale", x.finger_scale);
  sc.Read("force_scale", x.force_scale);
  sc.Read("settle_s", x.settle_s);
  if (sc.Has("cycles")) {
    const json& cycles = sc.Array("cycles");
    for (size_t c = 0; c < cycles.size(); ++c) {
      const JsonFields cy(cycles[c], sc.source(), sc.Name("cycles") + "[" + std::to_string(c) + "]");
      CycleSpec spec;
      cy.Read("close_s", spec.close_s);
      cy.Read("hold_s", spec.hold_s);
      cy.Read("open_s", spec.open_s);
      cy.Read("rest_s", spec.rest_s);
      cy.Read("peak_deg", spec.peak_deg);
      cy.RejectUnknown();
      x.cycles.push_back(spec);
    }
  }
  sc.RejectUnknown();
  if (x.synchronized) x.finger_delay_s = {0, 0, 0};
  return x;
}

}  // namespace

Scene ParseScene(const std::string& text, const std::string& source) {
  const json j = ParseJson(text, source);
  const JsonFields root(j, source);
  Scene s;
  root.Read("name", s.name);
  root.Read("description", s.description);
  root.Read("timestep_s", s.timestep_s);
  root.Read("solver_iterations", s.solver_iterations);
  root.Read("solver_tolerance", s.solver_tolerance);
  s.object = ReadObject(root.OptionalChild("object"));
  if (root.Has("pedestal")) {
    const JsonFields p = root.Child("pedestal");
    s.pedestal.enabled = true;
    p.Read("height_m", s.pedestal.height_m);
    p.Read("radius_m", s.pedestal.radius_m);
    p.Read("glue_radius_m", s.pedestal.glue_radius_m);
    p.RejectUnknown();
  }
  const JsonFields c = root.OptionalChild("camera");
  c.Read("height_m", s.camera.height_m);
  c.Read("fovy_deg", s.camera.fovy_deg);
  c.RejectUnknown();
  if (root.Has("camera_model")) s.camera_model = ReadCameraModel(root.Child("camera_model"));
  const JsonFields l = root.OptionalChild("lighting");
  l.Read("intensity", s.lighting.intensity);
  l.Read("drift_amplitude", s.lighting.drift_amplitude);
  l.Read("drift_period_s", s.lighting.drift_period_s);
  l.RejectUnknown();
  s.background = ReadBackground(root.OptionalChild("background"));
  s.sensors = ReadSensors(root.OptionalChild("sensors"));
  const JsonFields r = root.OptionalChild("render");
  r.Read("width", s.render.width);
  r.Read("height", s.render.height);
  r.Read("fps", s.render.fps);
  r.Read("frames", s.render.frames);
  r.RejectUnknown();
  const JsonFields h = root.OptionalChild("hand");
  h.Read("spread_deg", s.hand.spread_deg);
  h.Read("breakaway_torque_Nm", s.hand.breakaway_torque_Nm);
  h.Read("stall_torque_Nm", s.hand.stall_torque_Nm);
  h.RejectUnknown();
  s.script = ReadScript(root.OptionalChild("script"));
  root.RejectUnknown();
  if (s.name.empty()) s.name = fs::path(source).stem().string();
  s.Validate(source);
  return s;
}

Scene LoadScene(const fs::path& path) { return ParseScene(ReadFile(path, kMaxJsonFileBytes), path.string()); }

fs::path DefaultScenesDir() {
  if (const char* env = std::getenv("SOFTBENCH_SCENES")) return env;
  return fs::path(SOFTBENCH_SOURCE_DIR) / "scenes";
}

std::vector<std::string> ListScenes(const fs::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (entry.path().extension() == ".json") names.push_back(entry.path().stem().string());
  }
  if (ec) throw InputError("scenes folder " + dir.string() + ": " + ec.message());
  std::sort(names.begin(), names.end());
  return names;
}

fs::path ResolveScene(const std::string& name_or_path, const fs::path& dir) {
  const fs::path as_path(name_or_path);
  // error_code: a name the system refuses (longer than a file name may be) is bad input, not a
  // filesystem_error.
  std::error_code ec;
  if (as_path.extension() == ".json" || name_or_path.find('/') != std::string::npos) {
    if (!fs::exists(as_path, ec)) {
      throw InputError("scene " + name_or_path + ": " + (ec ? "cannot open (" + ec.message() + ")" : "no such file"));
    }
    return as_path;
  }
  const fs::path in_dir = dir / (name_or_path + ".json");
  if (fs::exists(in_dir, ec)) return in_dir;
  std::string known;
  for (const std::string& n : ListScenes(dir)) known += (known.empty() ? "" : ", ") + n;
  throw InputError("scene '" + name_or_path + "': unknown scene (known: " + known + ")");
}

}  // namespace softbench::sim
