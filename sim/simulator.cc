#include "sim/simulator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <set>
#include <utility>
#include <opencv2/imgproc.hpp>

#include "common/atomic_output.h"
#include "common/error.h"
#include "common/version.h"
#include "geometry/mask_boundary.h"
#include "sim/barrett_hand.h"
#include "sim/ground_truth.h"
#include "sim/hand_sensors.h"
#include "sim/interaction_script.h"
#include "sim/mjcf_builder.h"
#include "sim/model_loader.h"
#include "sim/mujoco_errors.h"
#include "sim/offscreen_renderer.h"

namespace softbench::sim {
namespace fs = std::filesystem;

namespace {

constexpr const char* kSceneFile = "scene.xml";
constexpr int kMaxMarkers = 120;          // rim markers picked at rest (DESIGN.md: ~50–200)
constexpr double kRimTolerancePx = 1.0;   // a rim vertex projects within this of the silhouette edge
constexpr double kMotionThreshold_m = 2e-5;  // body displacement between frames counted as motion
constexpr double kEscapeRadius_m = 0.12;     // object centre farther than this from the palm: escaped
constexpr int kHandGeomGroup = 1;            // models/barrett_bh8.xml puts every hand geom in group 1
constexpr const char* kPalmGeom = "palm";    // the palm's geom in models/barrett_bh8.xml
constexpr double kOccluderMargin_m = 0.003;  // a hand surface this much nearer the camera hides a point
constexpr double kOnOutlineTurnDeg = 10;     // a marker turned further towards the camera left the outline

// A material point of the object's skin: (1 − w)·vertex a + w·vertex b.
struct SkinPoint {
  int a, b;
  float w;
};

// Segmentation ids (segid + 1) under which the last render drew the object's skin.
std::vector<int> SkinSegmentIds(const mjvScene& scene) {
  std::vector<int> ids;
  for (int g = 0; g < scene.ngeom; ++g) {
    if (scene.geoms[g].objtype == mjOBJ_SKIN) ids.push_back(scene.geoms[g].segid + 1);
  }
  return ids;
}

// The depth buffers of a frame's two passes and the hand pixels they give.
struct FrameDepths {
  cv::Mat colour_m;      // CV_32F distance along the optical axis, colour pass (everything drawn)
  cv::Mat silhouette_m;  // CV_32F, the same for the segmentation pass without the hand
  cv::Mat hand_mask;     // 8-bit, 255 where a hand part lies nearer than the object
};

HandParameters HandParametersOf(const HandSpec& spec) {
  HandParameters hp;
  hp.breakaway_torque_Nm = spec.breakaway_torque_Nm;
  hp.stall_torque_Nm = spec.stall_torque_Nm;
  return hp;
}

// Adds the time since the last lap to one StageTimes field.
class StageClock {
 public:
  explicit StageClock(StageTimes* times) : times_(times), last_(std::chrono::steady_clock::now()) {}
  void Lap(double StageTimes::*stage) {
    const auto now = std::chrono::steady_clock::now();
    times_->*stage += std::chrono::duration<double>(now - last_).count();
    last_ = now;
  }

 private:
  StageTimes* times_;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace

struct Simulator::Impl {
  ModelPtr model;
  DataPtr data;
  mjModel* m = nullptr;  // model.get(), data.get(): the short names MuJoCo code reads best with
  mjData* d = nullptr;
  std::unique_ptr<BarrettHand> hand;
  std::unique_ptr<SensorModel> sensors;
  std::unique_ptr<OffscreenRenderer> renderer;
  SimulatorOptions options;
  StageTimes stage_times;
  PhysicsProfile step_counts;  // solver iterations, contacts, constraints since frame 0
  double object_radius_m = 0;  // the object's largest half extent (HiddenBySurfaceInFront)
  PinholeCamera camera;
  mjvOption show_all;       // everything but composite element geoms (group 3) and sites
  mjvOption hide_hand;      // the same without the hand (group 1): silhouette pass
  int camera_id = -1;
  int object_body = -1;
  int object_first_body = -1, object_end_body = -1;  // element bodies of the composite
  int palm_geom = -1;
  int skin_id = -1;
  int background_material = -1;
  int light_id = -1;
  std::vector<SkinPoint> rim_points;   // the markers: skin vertices and edge points on the rest rim
  std::vector<double> rim_rest_facing_deg;  // how far each marker faced the camera at rest
  std::vector<SkinPoint> grid_points;  // skin vertices on printed grid lines (top face)
  std::vector<double> previous_xpos;
  uint64_t seed = 0;                         // the run's seed (camera noise)
  ScriptSpec script;                         // the scene's script with seeded jitter applied
  double t0 = 0;                             // physics time of frame 0
  int next_frame = 0;
  double rest_width_px = 0;
  std::string context;                       // "scene round_ball" for error messages

  ~Impl() { renderer.reset(); }  // the GL context goes before the model it was made for

  void Step() {
    const double t = d->time - t0;
    const std::array<double, 3> angles = CommandedProximalAngles(script, t);
    std::array<double, 3> motor{};
    for (int f = 0; f < 3; ++f) motor[f] = angles[f] * hand->params().proximal_ratio;
    hand->SetTargets(motor, spread_motor_target);
    hand->ApplyControl(m, d);
    mj_step(m, d);
    CountStep(d, &step_counts);
    ThrowOnMujocoWarnings(d, context + " at t = " + std::to_string(t) + " s");
  }

  double spread_motor_target = 0;

  // Mean position of the composite's element bodies.
  std::array<double, 3> ObjectCentre() const {
    std::array<double, 3> c{};
    for (int b = object_first_body; b < object_end_body; ++b) {
      for (int k = 0; k < 3; ++k) c[k] += d->xpos[3 * b + k];
    }
    const double n = std::max(1, object_end_body - object_first_body);
    for (double& v : c) v /= n;
    return c;
  }

  // Pixel of each material point: its position interpolated on the skin in 3-D, then projected;
  // `depth_m` (optional) gets its distance along the optical axis.
  std::vector<dataset::Point2> ProjectSkinPoints(const mjvScene& scene, const std::vector<SkinPoint>& points,
                                                 std::vector<double>* depth_m = nullptr) const {
    const float* vert = scene.skinvert + 3 * scene.skinvertadr[skin_id];
    std::vector<dataset::Point2> projected;
    projected.reserve(points.size());
    for (const SkinPoint& p : points) {
      double w[3];
      for (int k = 0; k < 3; ++k) w[k] = (1 - p.w) * vert[3 * p.a + k] + p.w * vert[3 * p.b + k];
      double depth = 0;
      projected.push_back(camera.Project(w, &depth));
      if (depth_m) depth_m->push_back(depth);
    }
    return projected;
  }

  // How far each material point's surface faces the camera, degrees: 0 where the line of sight grazes
  // the surface (a rim point, on the outline), 90 where the surface faces the camera straight on.
  std::vector<double> FacingCameraDeg(const mjvScene& scene, const std::vector<SkinPoint>& points) const {
    const float* vert = scene.skinvert + 3 * scene.skinvertadr[skin_id];
    const float* normal = scene.skinnormal + 3 * scene.skinvertadr[skin_id];
    std::vector<double> facing;
    facing.reserve(points.size());
    for (const SkinPoint& p : points) {
      double n[3], sight[3], nn = 0, ns = 0, dot = 0;
      for (int k = 0; k < 3; ++k) {
        n[k] = (1 - p.w) * normal[3 * p.a + k] + p.w * normal[3 * p.b + k];
        sight[k] = (1 - p.w) * vert[3 * p.a + k] + p.w * vert[3 * p.b + k] - camera.position[k];
        nn += n[k] * n[k];
        ns += sight[k] * sight[k];
        dot += n[k] * sight[k];
      }
      const double c = nn > 0 && ns > 0 ? std::fabs(dot) / std::sqrt(nn * ns) : 0;
      facing.push_back(std::asin(std::min(1.0, c)) * 180 / M_PI);
    }
    return facing;
  }

  // Where and how hard the fingers and the palm touch the object, into the frame's exact state.
  void RecordObjectContacts(dataset::StateSample* st) const {
    const ObjectContacts contacts =
        MeasureObjectContacts(m, d, *hand, {object_first_body, object_end_body}, palm_geom);
    st->has_object_contacts = true;
    for (int f = 0; f < 3; ++f) {
      st->contact_point_m[f] = contacts.point_m[f];
      st->contact_px[f] = camera.Project(contacts.point_m[f].data());
      st->finger_object_force_N[f] = contacts.finger_force_N[f];
    }
    st->palm_force_N = contacts.palm_force_N;
  }

  // Marker candidates: every skin vertex and the points a third and two thirds along every skin edge
  // (three times as many points on the rim as vertices alone, each still a fixed material point).
  std::vector<SkinPoint> SkinVerticesAndEdgeThirds() const {
    std::vector<SkinPoint> points;
    const int num = m->skin_vertnum[skin_id];
    for (int v = 0; v < num; ++v) points.push_back({v, v, 0.0f});
    std::set<std::pair<int, int>> edges;
    const int* face = m->skin_face + 3 * m->skin_faceadr[skin_id];
    for (int f = 0; f < m->skin_facenum[skin_id]; ++f) {
      for (int k = 0; k < 3; ++k) {
        const int a = face[3 * f + k], b = face[3 * f + (k + 1) % 3];
        edges.insert({std::min(a, b), std::max(a, b)});
      }
    }
    for (const auto& [a, b] : edges) {
      points.push_back({a, b, 1.0f / 3});
      points.push_back({a, b, 2.0f / 3});
    }
    return points;
  }

  // Compiles the generated world, the included hand and the grid texture from memory.
  void CompileWorld(const Scene& scene) {
    std::map<std::string, std::string> files = {{kHandModelFile, ReadFile(DefaultModelsDir() / kHandModelFile)}};
    if (scene.object.grid) files[kGridTexture] = EncodeGridTexture(scene.object.grid_lines, 512);
    model = CompileMjcf(kSceneFile, BuildSceneMjcf(scene, kHandModelFile), files, context);
    m = model.get();
    data.reset(mj_makeData(m));
    d = data.get();
    if (!d) throw SimulationError(context + ": MuJoCo could not allocate mjData");
  }

  // Ids of the named parts of the compiled world; throws when one is missing.
  void FindWorldParts() {
    camera_id = mj_name2id(m, mjOBJ_CAMERA, kTopCamera);
    object_body = mj_name2id(m, mjOBJ_BODY, kObjectBody);
    skin_id = m->nskin > 0 ? 0 : -1;
    background_material = mj_name2id(m, mjOBJ_MATERIAL, "background");
    light_id = mj_name2id(m, mjOBJ_LIGHT, "overhead");
    palm_geom = mj_name2id(m, mjOBJ_GEOM, kPalmGeom);
    if (camera_id < 0 || object_body < 0 || skin_id < 0 || palm_geom < 0) {
      throw SimulationError(context + ": generated model lacks camera, object, skin or palm geom");
    }
    // The composite's element bodies are the object's children, numbered consecutively.
    object_first_body = object_body + 1;
    object_end_body = object_first_body;
    while (object_end_body < m->nbody && m->body_parentid[object_end_body] == object_body) {
      ++object_end_body;
    }
  }

  // Seeded variation between runs: each cycle's peak moves by up to ±1 degree.
  void JitterScript(const ScriptSpec& scene_script, uint64_t run_seed) {
    script = scene_script;
    std::mt19937_64 rng(run_seed ^ 0x5eedf00dULL);
    std::uniform_real_distribution<double> jitter(-1.0, 1.0);
    for (CycleSpec& c : script.cycles) c.peak_deg += jitter(rng);
  }

  // Settle: fingers spread from the start, the object comes to rest on the palm before frame 0.
  void Settle(double settle_end_s) {
    hand->ResetSpread(m, d, spread_motor_target);
    while (d->time < settle_end_s) {
      hand->SetTargets({0, 0, 0}, spread_motor_target);
      hand->ApplyControl(m, d);
      mj_step(m, d);
      ThrowOnMujocoWarnings(d, context + " while settling");
    }
    t0 = d->time;
    mj_forward(m, d);
    ResetPhysicsTimers(d);  // the profile covers the frames, not the settling
    previous_xpos.assign(d->xpos, d->xpos + 3 * m->nbody);
  }

  // What the two passes draw: no sites, no composite element geoms; the silhouette pass no hand.
  void SetUpViews() {
    mjv_defaultOption(&show_all);
    for (int g = 0; g < mjNGROUP; ++g) show_all.sitegroup[g] = 0;
    show_all.geomgroup[3] = 0;
    hide_hand = show_all;
    hide_hand.geomgroup[kHandGeomGroup] = 0;
    RequireDepthComparableScene(m, kHandGeomGroup, context);
  }

  // Markers: skin points on the rest silhouette that the camera sees, spread evenly around it (a
  // point low on a side wall can project within the tolerance of the rim, under the top face).
  void PickRimMarkers(const ObjectSpec& object) {
    object_radius_m = *std::max_element(object.size_m.begin(), object.size_m.end());
    renderer->UpdateScene(d, camera_id, hide_hand);
    cv::Mat rest_depth_m;
    const cv::Mat seg = renderer->Draw(true, nullptr, &rest_depth_m);
    const cv::Mat silhouette =
        MaskFromSegmentIds(OffscreenRenderer::DecodeSegmentIds(seg), SkinSegmentIds(renderer->scene()));
    std::vector<SkinPoint> candidates;
    std::vector<dataset::Point2> projected;
    {
      const std::vector<SkinPoint> all = SkinVerticesAndEdgeThirds();
      std::vector<double> depth;
      const std::vector<dataset::Point2> all_projected = ProjectSkinPoints(renderer->scene(), all, &depth);
      for (size_t i = 0; i < all.size(); ++i) {
        if (HiddenBySurfaceInFront(rest_depth_m, all_projected[i], depth[i], object_radius_m, camera.fx)) continue;
        candidates.push_back(all[i]);
        projected.push_back(all_projected[i]);
      }
    }
    for (int i : SelectRimPoints(projected, silhouette, kMaxMarkers, kRimTolerancePx)) {
      rim_points.push_back(candidates[i]);
    }
    rim_rest_facing_deg = FacingCameraDeg(renderer->scene(), rim_points);
    const cv::Rect box = cv::boundingRect(silhouette);
    rest_width_px = std::min(box.width, box.height);
  }

  // Grid points: top-face skin vertices whose texture coordinate falls on a printed line (from the
  // rest scene PickRimMarkers rendered).
  void PickGridPoints(const ObjectSpec& object) {
    const int adr = m->skin_vertadr[skin_id], num = m->skin_vertnum[skin_id];
    const float* texcoord = m->skin_texcoord + 2 * m->skin_texcoordadr[skin_id];
    const int lines = object.grid_lines;
    const double top_z = renderer->scene().skinvert[3 * adr + 2];
    double max_z = top_z;
    for (int v = 0; v < num; ++v) max_z = std::max<double>(max_z, renderer->scene().skinvert[3 * (adr + v) + 2]);
    for (int v = 0; v < num; ++v) {
      if (renderer->scene().skinvert[3 * (adr + v) + 2] < max_z - 0.25 * object.element_spacing_m) continue;
      for (int axis = 0; axis < 2; ++axis) {
        const double u = texcoord[2 * v + axis] * lines - 0.5;
        if (std::fabs(u - std::round(u)) < 0.05) {
          grid_points.push_back({v, v, 0.0f});
          break;
        }
      }
    }
  }

  // Steps physics up to the frame at `frame_time` s after frame 0, then computes its exact state.
  void StepToFrame(double frame_time) {
    const double dt = m->opt.timestep;
    while (d->time - t0 < frame_time - 0.5 * dt) Step();
    const double forward_before_s = d->timer[mjTIMER_FORWARD].duration;
    mj_forward(m, d);  // kinematics and contact forces at the frame's exact state
    step_counts.frame_forward_s += d->timer[mjTIMER_FORWARD].duration - forward_before_s;
  }

  // Lighting drift and background change: smooth functions of the time t since frame 0, s.
  void VaryAppearance(const Scene& scene, double t) {
    if (light_id >= 0) {
      const double k = scene.lighting.intensity *
                       (1 + scene.lighting.drift_amplitude * std::sin(2 * M_PI * t / scene.lighting.drift_period_s));
      for (int c = 0; c < 3; ++c) m->light_diffuse[3 * light_id + c] = static_cast<float>(k);
    }
    if (background_material >= 0 && scene.background.change) {
      const double u = std::clamp((t - scene.background.change_start_s) / scene.background.change_duration_s, 0.0, 1.0);
      for (int c = 0; c < 3; ++c) {
        m->mat_rgba[4 * background_material + c] =
            static_cast<float>((1 - u) * scene.background.color[c] + u * scene.background.color2[c]);
      }
    }
  }

  // Exact state and sensors. The sensor model draws its noise in a fixed order: per finger encoder
  // then strain, then the spread encoder.
  void MeasureStateAndSensors(int frame, double frame_time, FrameRecord* out) {
    dataset::StateSample& st = out->state;
    st = {};
    st.frame = frame;
    st.time_s = frame_time;
    const FingerLoads loads = MeasureFingerLoads(m, d, *hand);
    const std::array<double, 3> motor = hand->FingerMotorAngles();
    dataset::SensorSample& sn = out->sensors;
    sn = {};
    sn.frame = frame;
    sn.time_s = frame_time;
    for (int f = 0; f < 3; ++f) {
      st.proximal_rad[f] = hand->ProximalAngle(d, f);
      st.distal_rad[f] = hand->DistalAngle(d, f);
      st.contact_force_N[f] = loads.tip_force_N[f];
      st.distal_torque_Nm[f] = loads.distal_torque_Nm[f];
      st.breakaway[f] = hand->drive(f).broken_away ? 1 : 0;
      sn.finger_counts[f] = sensors->EncoderCounts(motor[f]);
      sn.strain_counts[f] = sensors->StrainCounts(loads.distal_torque_Nm[f]);
    }
    st.spread_rad = hand->SpreadAngle(d);
    RecordObjectContacts(&st);
    sn.spread_counts = sensors->EncoderCounts(hand->SpreadMotorAngle(d));
    double moved = 0;
    for (int i = 0; i < 3 * m->nbody; ++i) moved = std::max(moved, std::fabs(d->xpos[i] - previous_xpos[i]));
    st.motion = frame == 0 || moved > kMotionThreshold_m;
    previous_xpos.assign(d->xpos, d->xpos + 3 * m->nbody);
  }

  // The object must stay in the hand: above the palm and near its centre.
  // On a pedestal the object's centre must also stay above its plate (fallen off it otherwise).
  void RequireObjectInHand(const PedestalSpec& pedestal, double t) const {
    const std::array<double, 3> c = ObjectCentre();
    const double floor_z = pedestal.enabled ? kPalmTopZ + pedestal.height_m : kPalmTopZ;
    if (c[2] < floor_z || std::hypot(c[0], c[1]) > kEscapeRadius_m) {
      throw SimulationError(context + ": the object escaped the hand at t = " + std::to_string(t) +
                            " s (centre at " + std::to_string(c[0]) + ", " + std::to_string(c[1]) + ", " +
                            std::to_string(c[2]) + " m)");
    }
  }

  // The segmentation pass without the hand after the colour pass (`depths->colour_m` filled): the
  // silhouette, the visible mask and its contour. Both passes rasterise the same geoms at the same
  // pixel centres (no multisampling), so where the object is nearest both depths are equal; a nearer
  // colour depth can only come from a hand part, the one thing this pass leaves out. That gives the
  // visible mask and the hand's pixels exactly, without a third pass drawing the hand again.
  void DrawTruthMasks(FrameDepths* depths, FrameRecord* out) {
    const std::vector<int> skin_ids = SkinSegmentIds(renderer->scene());
    const auto is_hand = [&](const mjvGeom& g) {
      return g.objtype == mjOBJ_GEOM && m->geom_group[g.objid] == kHandGeomGroup;
    };
    const cv::Mat sil_ids = OffscreenRenderer::DecodeSegmentIds(renderer->Draw(true, is_hand, &depths->silhouette_m));
    out->silhouette = MaskFromSegmentIds(sil_ids, skin_ids);
    depths->hand_mask = depths->colour_m < depths->silhouette_m;
    out->mask = out->silhouette & ~depths->hand_mask;
    // truth/contours.csv: the largest visible region's outer boundary, by the rule measurement uses too.
    out->contour = geometry::ToPoints(geometry::LargestContour(out->mask));
  }

  // A point is hidden when a hand part (finger, knuckle or palm) drawn at its pixel or a direct
  // neighbour lies in front of it: the depth test keeps the palm around and under the object, and a
  // finger behind it, from hiding rim points they only border. It is also hidden when the object's
  // own surface lies in front of it (a rim point a fingertip dents in under the bulge above it).
  bool Visible(const FrameDepths& depths, const dataset::Point2& p, double depth) const {
    const cv::Mat& hand_mask = depths.hand_mask;
    const int x = static_cast<int>(std::lround(p.x)), y = static_cast<int>(std::lround(p.y));
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int xx = x + dx, yy = y + dy;
        if (xx < 0 || yy < 0 || xx >= hand_mask.cols || yy >= hand_mask.rows) return false;
        if (hand_mask.at<unsigned char>(yy, xx) && depths.colour_m.at<float>(yy, xx) < depth - kOccluderMargin_m) return false;
      }
    }
    return !HiddenBySurfaceInFront(depths.silhouette_m, p, depth, object_radius_m, camera.fx);
  }

  // The rim markers' pixels, whether each is seen and whether it is still on the outline.
  void LabelMarkers(const FrameDepths& depths, FrameRecord* out) const {
    const mjvScene& scn = renderer->scene();
    out->markers.clear();
    std::vector<double> depth;
    const std::vector<dataset::Point2> rim = ProjectSkinPoints(scn, rim_points, &depth);
    const std::vector<double> facing = FacingCameraDeg(scn, rim_points);
    for (size_t i = 0; i < rim.size(); ++i) {
      const bool seen = Visible(depths, rim[i], depth[i]);
      // A marker stays on the outline while its surface has not turned towards the camera: once it
      // has (a dented box edge tipping onto the top face, a rolling ball carrying it up), the outline
      // is formed by other material and the marker lies inside it.
      const bool on_outline = seen && facing[i] - rim_rest_facing_deg[i] < kOnOutlineTurnDeg;
      out->markers.push_back({static_cast<int>(i), rim[i], seen, on_outline});
    }
  }

  // The grid points' pixels and whether each is seen.
  void LabelGridPoints(const FrameDepths& depths, FrameRecord* out) const {
    out->grid.clear();
    std::vector<double> depth;
    const std::vector<dataset::Point2> grid = ProjectSkinPoints(renderer->scene(), grid_points, &depth);
    for (size_t i = 0; i < grid.size(); ++i) out->grid.push_back({static_cast<int>(i), grid[i], Visible(depths, grid[i], depth[i])});
  }
};

Simulator::Simulator(const Scene& scene, uint64_t seed, const SimulatorOptions& options)
    : scene_(scene), impl_(std::make_unique<Impl>()) {
  InstallMujocoErrorHandlers();
  scene_.Validate("scene " + scene_.name);
  Impl& s = *impl_;
  s.options = options;
  if (options.profile_physics) EnableMujocoTimers();
  s.options.ground_truth = options.ground_truth && options.render;
  s.context = "scene " + scene_.name;

  s.CompileWorld(scene_);
  const HandParameters hp = HandParametersOf(scene_.hand);
  s.hand = std::make_unique<BarrettHand>(s.m, hp);
  s.sensors = std::make_unique<SensorModel>(scene_.sensors, seed);
  s.seed = seed;
  s.FindWorldParts();
  s.JitterScript(scene_.script, seed);
  s.spread_motor_target = scene_.hand.spread_deg * M_PI / 180.0 * hp.spread_ratio;
  s.Settle(scene_.script.settle_s);
  s.SetUpViews();

  // The camera projects the exact state's contact points even when nothing is rendered.
  s.camera = PinholeCamera::FromMujoco(s.d->cam_xpos + 3 * s.camera_id, s.d->cam_xmat + 9 * s.camera_id,
                                       s.m->cam_fovy[s.camera_id], scene_.render.width, scene_.render.height);
  if (s.options.render) {
    s.renderer = std::make_unique<OffscreenRenderer>(s.m, scene_.render.width, scene_.render.height);
  }
  if (s.options.ground_truth) {
    s.PickRimMarkers(scene_.object);
    if (scene_.object.grid) s.PickGridPoints(scene_.object);
  }
}

Simulator::~Simulator() = default;

double Simulator::RestWidthPx() const { return impl_->rest_width_px; }

bool Simulator::Next(FrameRecord* out) { return Advance(out, true); }

bool Simulator::Replay(FrameRecord* out) { return Advance(out, false); }

const StageTimes& Simulator::stage_times() const { return impl_->stage_times; }

PhysicsProfile Simulator::physics_profile() const { return ReadPhysicsProfile(impl_->d, impl_->step_counts); }

bool Simulator::Advance(FrameRecord* out, bool render) {
  Impl& s = *impl_;
  if (s.next_frame >= scene_.render.frames) return false;
  StageClock stage_clock(&s.stage_times);
  const int frame = s.next_frame++;
  const double frame_time = frame / scene_.render.fps;
  s.StepToFrame(frame_time);
  const double t = s.d->time - s.t0;
  s.VaryAppearance(scene_, t);
  out->frame = frame;
  s.MeasureStateAndSensors(frame, frame_time, out);
  s.RequireObjectInHand(scene_.pedestal, t);
  stage_clock.Lap(&StageTimes::physics_s);
  if (!s.options.render || !render) return true;

  // One scene update per frame, drawn twice: the colour frame, then (for truth) a segmentation pass
  // without the hand. Both keep their depth.
  s.renderer->UpdateScene(s.d, s.camera_id, s.show_all);
  FrameDepths depths;
  out->image = s.renderer->Draw(false, nullptr, s.options.ground_truth ? &depths.colour_m : nullptr);
  // The camera's own effects touch the colour frame only; truth below comes from the scene itself.
  ApplyCameraModel(scene_.camera_model, out->state.time_s, s.seed, out->frame, &out->image);
  stage_clock.Lap(&StageTimes::render_s);
  if (!s.options.ground_truth) return true;
  s.DrawTruthMasks(&depths, out);
  s.LabelMarkers(depths, out);
  s.LabelGridPoints(depths, out);
  stage_clock.Lap(&StageTimes::truth_s);
  return true;
}

dataset::DatasetInfo Simulator::Info() const {
  const Impl& s = *impl_;
  dataset::DatasetInfo info;
  info.scene = scene_.name;
  info.object = scene_.object.name;
  info.fps = scene_.render.fps;
  info.width = scene_.render.width;
  info.height = scene_.render.height;
  info.frame_count = scene_.render.frames;
  info.has_grid = scene_.object.grid;
  info.intrinsics = {s.camera.fx, s.camera.fy, s.camera.cx, s.camera.cy};
  info.camera_pose.position_m = s.camera.position;
  info.camera_pose.rotation = s.camera.rotation;
  dataset::SensorCalibration& k = info.calibration;
  k.preset = scene_.sensors.preset;
  k.finger_counts_per_motor_rad = s.sensors->counts_per_rad();
  k.spread_counts_per_motor_rad = s.sensors->counts_per_rad();
  k.proximal_ratio = s.hand->params().proximal_ratio;
  k.distal_ratio = s.hand->params().DistalRelativeRatio();
  k.spread_ratio = s.hand->params().spread_ratio;
  k.strain_offset_counts = scene_.sensors.strain_offset_counts;
  k.strain_gain_counts_per_Nm = scene_.sensors.strain_gain_counts_per_Nm;
  k.strain_noise_counts = scene_.sensors.strain_noise_counts;
  k.strain_max_counts = scene_.sensors.strain_max_counts;
  info.software_version = kSoftwareVersion;
  info.camera_model = CameraModelSummary(scene_.camera_model);
  return info;
}

}  // namespace softbench::sim
