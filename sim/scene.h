#pragma once
// A scene: the object, the camera, lights, background and the interaction script of one simulated
// experiment, read from scenes/NAME.json (docs/scenes.md). Plain data, validated once on load.
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sim/camera_model.h"

namespace softbench::sim {

using Rgb = std::array<double, 3>;  // linear colour components in [0, 1]

// The soft object: a MuJoCo <composite> body (DESIGN.md §3).
struct ObjectSpec {
  std::string name;                       // e.g. round_ball
  std::string material;                   // free text: foam, rubber, sponge
  std::string shape = "ellipsoid";        // composite type: ellipsoid | box | cylinder
  std::array<double, 3> size_m{};         // half extents along x, y, z (radii for an ellipsoid), m
  double element_spacing_m = 0.016;       // distance between neighbouring composite elements, m
  double element_radius_m = 0.006;        // radius of each element sphere, m
  double skin_inflate_m = 0;              // how far the visible skin lies outside the element grid, m.
                                          // MuJoCo 2.2.2 puts each element sphere one radius inside its
                                          // body, so the grid is the spheres' outer surface: 0 draws the
                                          // skin on what the fingers touch. A box's faces are inflated
                                          // apart, which opens see-through seams along its edges.
  double mass_kg = 0.05;                  // total mass of the elements, kg
  double stiffness_timeconst_s = 0.01;    // solref time constant of the shape-keeping constraints:
                                          // larger is softer (foam) and smaller stiffer (rubber)
  double coupling_timeconst_s = 0.004;    // solref time constant (>= 2 timesteps) of the constraints that couple
                                          // neighbouring elements (smaller: the shell deforms as a
                                          // whole, larger: dents stay local)
  double damping_ratio = 1.0;             // solref damping ratio of those constraints
  double element_stiffness_N_m = 0;       // spring of each element's joints towards its rest place in the
                                          // object's frame, N/m: a stiffness independent of the mass
  double element_armature_kg = 0;         // inertia added to the elements' joints without weight, kg: the
                                          // shape constraints' force scales with it, so it sets the
                                          // material's modulus while mass_kg stays the real mass
  double friction = 0.9;                  // sliding friction against palm and fingers
  std::array<double, 2> position_m{0, 0}; // centre on the palm (x, y), m
  double yaw_deg = 0;                     // rotation about the vertical axis, degrees
  Rgb color{1, 0.5, 0.1};                 // diffuse colour
  // The material the object stands for: apparent Young's modulus and Poisson ratio from published data
  // (`source` cites it), which `softbench material` measures the composite against. 0 = not declared.
  bool has_target = false;                // the scene has an object.target section (all three fields)
  double target_youngs_modulus_kPa = 0;
  double target_poisson_ratio = 0;
  std::string target_source;
  bool grid = false;                      // print a grid of black lines on the object (skin texture)
  int grid_lines = 6;                     // lines per direction on the printed grid
};

// Composite element counts along x, y, z: size = spacing·(count − 1)/2 on each axis.
std::array<int, 3> ElementCounts(const ObjectSpec& object);

// An optional rigid stand under the object, for fixtured variants of a scene (e.g.
// round_ball_fixtured; the default scenes rest free on the palm): a column on the palm and a plate
// the object stands on, its bottom glued to it so it cannot roll or walk. Not part of the object:
// drawn dark like the palm, never in the object's mask nor counted as hand.
struct PedestalSpec {
  bool enabled = false;      // true when the scene has a "pedestal" section
  double height_m = 0;       // height of the plate's top (the object's lowest point) above the palm's top, m
  double radius_m = 0;       // plate radius, m (smaller than the object's horizontal half width, so the
                             // pedestal stays hidden under it in the top view)
  double glue_radius_m = 0;  // bottom elements within this distance of the plate's centre are glued
                             // to it (MuJoCo connect constraints), m; 0 = standing loose
};

struct CameraSpec {
  double height_m = 0.40;  // above the palm centre, looking straight down
  double fovy_deg = 40;    // vertical field of view
};

struct LightingSpec {
  double intensity = 0.7;        // diffuse intensity of the overhead light
  double drift_amplitude = 0.0;  // relative amplitude of a smooth sinusoidal drift (0 = none, < 0.5)
  double drift_period_s = 8.0;   // period of that drift, s
};

// A thing lying on the table in view, not touched by the hand: clutter for the segmentation.
struct DistractorSpec {
  std::string shape = "box";                // box | cylinder | sphere
  Rgb color{0.2, 0.3, 0.8};
  std::array<double, 2> position_m{0.15, 0.1};  // on the table, relative to the palm centre
  std::array<double, 3> size_m{0.02, 0.015, 0.008};  // half sizes (cylinder: radius, -, half height)
};

struct BackgroundSpec {
  Rgb color{0.08, 0.08, 0.09};   // table colour under the hand
  std::string texture = "plain";  // plain | cloth (a woven checker of `color` with random flecks)
  std::vector<DistractorSpec> distractors;  // other things on the table, in view
  bool change = false;           // blend to color2 during the sequence
  double change_start_s = 3.0;   // when the change starts, s
  double change_duration_s = 2.0;  // how long the blend takes, s
  Rgb color2{0.10, 0.12, 0.20};  // background colour after the change
};

// The hand's raw sensors. A preset sets every field as that hand model has it (models/README.md,
// Sensors); fields given beside the preset override it. The defaults are the bh8-262 preset.
struct SensorSpec {
  std::string preset = "bh8-262";        // bh8-262 (8-bit gauges) | bh8-280 (12-bit gauges)
  double encoder_counts_per_rev = 360;   // finger and spread motor encoders, counts per motor turn
  double strain_offset_counts = 120;     // reading at zero torque
  double strain_gain_counts_per_Nm = 100;  // counts per N·m about the distal joint
  double strain_noise_counts = 1.0;      // standard deviation of additive Gaussian noise
  double strain_max_counts = 255;        // ADC full scale
};

// The sensors of a named hand model; throws InputError naming the known presets otherwise.
SensorSpec SensorPreset(const std::string& name, const std::string& source);

struct RenderSpec {
  int width = 320;     // frame width, px (≤ 640)
  int height = 240;    // frame height, px (≤ 480)
  double fps = 30;     // camera frame rate
  int frames = 300;    // sequence length
};

struct HandSpec {
  double spread_deg = 60;              // spread of F1 and F2 (0 = both opposite F3)
  double breakaway_torque_Nm = 0.5;    // TorqueSwitch release torque (proximal-link torque), N·m
  double stall_torque_Nm = 1.5;        // finger motor stall torque reflected to the proximal joint, N·m
};

// One close–squeeze–release cycle of the fingers.
struct CycleSpec {
  double close_s = 1.0;    // time to close from the open pose to the peak
  double hold_s = 0.4;     // time held at the peak
  double open_s = 1.0;     // time to open back
  double rest_s = 0.3;     // time resting open before the next cycle
  double peak_deg = 30;    // commanded proximal-joint angle at the peak (force level of the cycle)
};

struct ScriptSpec {
  double open_deg = 0;                             // proximal angle commanded when open
  bool synchronized = true;                        // all fingers move together
  std::array<double, 3> finger_delay_s{0, 0, 0};   // per-finger time shift when not synchronized
  std::array<double, 3> finger_scale{1, 1, 1};     // per-finger multiplier of each cycle's peak
  double force_scale = 1.0;                        // force level: multiplier of every cycle's squeeze
                                                   // depth (peak_deg − open_deg), all fingers (sweeps)
  double settle_s = 0.3;                           // physics time before the first frame
  std::vector<CycleSpec> cycles;                   // repeated until the sequence ends
};

struct Scene {
  std::string name;
  std::string description;
  ObjectSpec object;
  PedestalSpec pedestal;
  CameraSpec camera;
  CameraModelSpec camera_model;  // what a real camera adds to the rendered frames (off: ideal)
  LightingSpec lighting;
  BackgroundSpec background;
  SensorSpec sensors;
  RenderSpec render;
  HandSpec hand;
  ScriptSpec script;
  double timestep_s = 0.002;  // physics step
  // CG solver iterations per physics step. The solver is most of a large composite's step: on
  // long_blue_sponge 30 instead of 60 moves the markers by 0.04 px and saves a quarter of the
  // physics time (docs/scenes.md, Speed).
  int solver_iterations = 60;
  // The solver stops early once a step's cost improves by less than this (relative): most steps of
  // a settled grasp need far fewer than the iteration cap at 1e-5 (docs/results/speed.md).
  double solver_tolerance = 1e-8;

  // Throws InputError listing every problem, each as "SOURCE: field = value, expected ...".
  void Validate(const std::string& source) const;
};

// Values that replace a scene's (generate's flags, a sweep job's axes); those not set keep the scene's.
// The result is validated by the caller, with the scene (Scene::Validate).
struct SceneOverrides {
  std::optional<int> frames, width, height;
  std::optional<double> fps;
  std::optional<double> lighting_drift;       // lighting.drift_amplitude
  std::optional<double> background_change_s;  // background.change from this time on
  std::optional<double> sensor_noise;         // sensors.strain_noise_counts
  std::optional<double> force_level;          // script.force_scale
  std::string camera_model;                   // a camera_model preset replacing the scene's ("" = keep)
  std::optional<double> camera_noise;         // camera_model.read_noise
  std::optional<double> camera_blur;          // camera_model.blur_px
  std::optional<int> camera_jpeg;             // camera_model.jpeg_quality
  bool clutter = false;                       // AddClutter

  Scene ApplyTo(Scene scene) const;
};

// Reads and validates a scene file. Unknown fields are errors (a typo must not pass silently).
Scene LoadScene(const std::filesystem::path& path);
Scene ParseScene(const std::string& json_text, const std::string& source);

// Four distractors in the frame's corners (blue, green, white, and one of a colour near the
// object's) and the cloth texture: `generate --clutter`.
void AddClutter(Scene* scene);

// The folder of shipped scenes: $SOFTBENCH_SCENES if set, else the source tree's scenes/.
std::filesystem::path DefaultScenesDir();
// Scene names (file stems) in `dir`, sorted.
std::vector<std::string> ListScenes(const std::filesystem::path& dir);
// A scene by name (looked up in `dir`) or by path to a .json file; throws InputError naming the
// known scenes when there is no such scene.
std::filesystem::path ResolveScene(const std::string& name_or_path, const std::filesystem::path& dir);

inline constexpr const char* kDefaultScene = "round_ball";

}  // namespace softbench::sim
