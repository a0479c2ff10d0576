#include "sim/simulator.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "common/atomic_output.h"
#include "common/error.h"
#include "dataset/truth_checks.h"
#include "sim/dataset_writer.h"
#include "sim/ground_truth.h"
#include "sim/mjcf_builder.h"
#include "sim/scene.h"

namespace softbench::sim {
namespace {
namespace fs = std::filesystem;

Scene ShortScene(const std::string& name, int frames) {
  Scene s = LoadScene(ResolveScene(name, DefaultScenesDir()));
  s.render.width = 160;
  s.render.height = 120;
  s.render.frames = frames;
  return s;
}

// Quiet options for writing a dataset to `out`.
GenerateOptions Options(const fs::path& out, uint64_t seed) {
  GenerateOptions o;
  o.out_dir = out;
  o.seed = seed;
  o.progress = false;
  return o;
}

fs::path TempDir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("softbench_sim_test_" + name);
  fs::remove_all(p);
  return p;
}

// Every file of a folder with its bytes, in path order.
std::string Snapshot(const fs::path& root) {
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (e.is_regular_file()) files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  std::string all;
  for (const fs::path& f : files) all += fs::relative(f, root).string() + "\n" + ReadFile(f);
  return all;
}

TEST(SimulatorTest, SameSceneAndSeedGiveByteIdenticalDatasets) {
  const Scene scene = ShortScene("green_sponge", 12);
  const GenerateOptions a = Options(TempDir("det_a"), 5);
  const GenerateOptions b = Options(TempDir("det_b"), 5);
  GenerateDataset(scene, a);
  GenerateDataset(scene, b);
  EXPECT_EQ(Snapshot(a.out_dir), Snapshot(b.out_dir));
  const GenerateOptions c = Options(TempDir("det_c"), 6);
  GenerateDataset(scene, c);
  EXPECT_NE(ReadFile(c.out_dir / "sensors.csv"), ReadFile(a.out_dir / "sensors.csv"));
}

// All three fingers press the object, each contact pixel lies on the object near its visible outline
// and the silhouette's centroid lies inside their triangle: a squeeze from around.
void ExpectSqueezedFromAround(const FrameRecord& rec) {
  const dataset::StateSample& st = rec.state;
  ASSERT_TRUE(st.has_object_contacts);
  const std::vector<dataset::Point2> contacts(st.contact_px.begin(), st.contact_px.end());
  // The fingertip hides the object where it presses, so the visible outline runs round the finger:
  // its contact, on the finger's axis, lies about half a finger width (~5 px at 160x120) inside it.
  constexpr double kNearOutlinePx = 7;
  const std::vector<double> to_outline = DistanceToBoundary(contacts, rec.mask);
  for (int f = 0; f < 3; ++f) {
    SCOPED_TRACE("finger " + std::to_string(f + 1) + " contact at " + std::to_string(contacts[f].x) + ", " +
                 std::to_string(contacts[f].y));
    ASSERT_GT(st.finger_object_force_N[f], 0.5);
    ASSERT_TRUE(cv::Rect(0, 0, rec.silhouette.cols, rec.silhouette.rows)
                    .contains(cv::Point(cvRound(contacts[f].x), cvRound(contacts[f].y))));
    EXPECT_TRUE(rec.silhouette.at<unsigned char>(cvRound(contacts[f].y), cvRound(contacts[f].x)));
    EXPECT_LE(to_outline[f], kNearOutlinePx);
  }
  const cv::Moments m = cv::moments(rec.silhouette, true);
  const dataset::SqueezeGeometry g =
      dataset::MeasureSqueeze(st.contact_px, st.finger_object_force_N, {m.m10 / m.m00, m.m01 / m.m00});
  EXPECT_TRUE(g.centroid_inside);
  EXPECT_LT(g.max_gap_deg, 180);
}

TEST(SimulatorTest, FramesAndTruthAgree) {
  // long_blue_sponge at frame 25, squeezed: the fingers lie over its long sides.
  constexpr int kFrames = 27, kSqueezed = 25;
  Simulator sim(ShortScene("long_blue_sponge", kFrames), 1);
  FrameRecord rec;
  for (int i = 0; i <= kSqueezed; ++i) ASSERT_TRUE(sim.Next(&rec));
  EXPECT_EQ(rec.image.size(), cv::Size(160, 120));
  EXPECT_EQ(rec.mask.size(), rec.image.size());
  EXPECT_GT(cv::countNonZero(rec.mask), 1000);
  // The hand can only hide object pixels, never add them; here the fingers lie over the sponge's
  // edges, so the silhouette pass (hand left out of the same scene) shows more of it.
  EXPECT_EQ(cv::countNonZero(rec.mask & ~rec.silhouette), 0);
  EXPECT_GT(cv::countNonZero(rec.silhouette & ~rec.mask), 100);
  EXPECT_GT(rec.contour.size(), 50u);
  EXPECT_GE(rec.markers.size(), 50u);  // DESIGN.md: ~50-200 (skin vertices and edge points)
  // A marker is hidden exactly where the hand covers the object: hidden ones lie next to pixels the
  // silhouette has and the visible mask lacks, visible ones are not inside such a patch.
  cv::Mat hidden_area = rec.silhouette & ~rec.mask, near_hidden;
  cv::dilate(hidden_area, near_hidden, cv::Mat::ones(5, 5, CV_8U));
  int hidden = 0;
  for (const dataset::LabeledPoint& p : rec.markers) {
    const cv::Point px(static_cast<int>(std::lround(p.p.x)), static_cast<int>(std::lround(p.p.y)));
    if (!p.visible) {
      ++hidden;
      EXPECT_TRUE(near_hidden.at<unsigned char>(px)) << "marker " << p.id << " hidden away from the hand";
    }
  }
  EXPECT_GT(hidden, 0);  // the fingers lie over the sponge's rim where they press it
  EXPECT_LT(hidden, static_cast<int>(rec.markers.size()));
  ExpectSqueezedFromAround(rec);
  ASSERT_TRUE(sim.Next(&rec));
  EXPECT_FALSE(sim.Next(&rec));
  EXPECT_EQ(rec.frame, kFrames - 1);
  // Every stage of the three frames was timed (sim_bench reports their ratios).
  EXPECT_GT(sim.stage_times().physics_s, 0);
  EXPECT_GT(sim.stage_times().render_s, 0);
  EXPECT_GT(sim.stage_times().truth_s, 0);
}

TEST(SimulatorTest, PedestalIsNeitherObjectNorHand) {
  // round_ball_fixtured stands on a palm-dark pedestal, the open fingers flat outside its outline:
  // at rest nothing hides it, the pedestal (under it) adds no mask pixel, the mask is the ball's colour.
  const Scene scene = ShortScene("round_ball_fixtured", 2);
  ASSERT_TRUE(scene.pedestal.enabled);
  const std::string mjcf = BuildSceneMjcf(scene, "hand.xml");
  EXPECT_THAT(mjcf, ::testing::HasSubstr("name=\"pedestal_plate\""));
  EXPECT_THAT(mjcf, ::testing::HasSubstr("<connect name=\"glue_"));
  EXPECT_THAT(mjcf, ::testing::HasSubstr("iterations=\"60\""));  // the scene's solver_iterations default
  EXPECT_THAT(mjcf, ::testing::HasSubstr("tolerance=\"1e-08\""));  // and solver_tolerance
  Simulator sim(scene, 1);
  FrameRecord rec;
  ASSERT_TRUE(sim.Next(&rec));
  EXPECT_GT(cv::countNonZero(rec.mask), 1000);
  EXPECT_EQ(cv::countNonZero(rec.mask != rec.silhouette), 0);
  // F3's open tip touches the outline, so the markers next to it count as hidden (a nearer hand pixel
  // among their 8 neighbours); all others are visible.
  int hidden = 0;
  for (const dataset::LabeledPoint& p : rec.markers) hidden += p.visible ? 0 : 1;
  EXPECT_LE(hidden, 3);
  // Mask pixels are orange (the ball), not the pedestal's grey: red well above blue everywhere.
  for (int y = 0; y < rec.mask.rows; ++y) {
    for (int x = 0; x < rec.mask.cols; ++x) {
      if (!rec.mask.at<unsigned char>(y, x)) continue;
      const cv::Vec3b bgr = rec.image.at<cv::Vec3b>(y, x);
      ASSERT_GT(int(bgr[2]), int(bgr[0]) + 40) << "mask pixel " << x << "," << y << " is not the ball's colour";
    }
  }
}

// The exact contour's centroid, px.
cv::Point2d Centroid(const std::vector<dataset::Point2>& contour) {
  cv::Point2d c(0, 0);
  for (const dataset::Point2& p : contour) c += cv::Point2d(p.x, p.y);
  return c / static_cast<double>(std::max<size_t>(1, contour.size()));
}

// Replays the frames before `frame` without rendering, then renders `frame` into *rec (rec->frame
// is the last frame done, -1 before the first).
void RenderFrameAfterReplay(Simulator& sim, int frame, FrameRecord* rec) {
  while (rec->frame + 1 < frame) EXPECT_TRUE(sim.Replay(rec));
  EXPECT_TRUE(sim.Next(rec));
  EXPECT_EQ(rec->frame, frame);
}

TEST(SimulatorTest, SpongesOnThePalmStayPutOverRepeatedSqueezes) {
  // Free on the palm, squeezed from around, the blocks come back to the same rest place (the
  // one-sided presses of the old hand model walked them away by ~5 px per cycle at 320x240).
  // Compared: the open hand after the first cycle and after the fourth, which repeats the
  // first's peak (the rest shape after a deeper peak differs by a pixel or two, so rest after
  // different cycles is not compared); the frames in between are replayed without rendering.
  for (const char* name : {"green_sponge", "orange_sponge", "yellow_sponge"}) {
    SCOPED_TRACE(name);
    Scene scene = ShortScene(name, 1);
    const std::vector<CycleSpec>& cycles = scene.script.cycles;
    ASSERT_EQ(cycles.size(), 3u);
    auto period = [](const CycleSpec& c) { return c.close_s + c.hold_s + c.open_s + c.rest_s; };
    const double first_rest_s = period(cycles[0]) - cycles[0].rest_s / 2;
    const double fourth_rest_s = first_rest_s + period(cycles[1]) + period(cycles[2]) + period(cycles[0]);
    const int first = static_cast<int>(first_rest_s * scene.render.fps);
    const int fourth = static_cast<int>(fourth_rest_s * scene.render.fps);
    scene.render.frames = fourth + 1;
    Simulator sim(scene, 1);
    FrameRecord rec;
    auto rest_centroid = [&](int frame) {
      RenderFrameAfterReplay(sim, frame, &rec);
      EXPECT_LT(rec.state.contact_force_N[0] + rec.state.contact_force_N[1], 0.5) << "frame " << frame << " is not at rest";
      return Centroid(rec.contour);
    };
    rec.frame = -1;
    const cv::Point2d after_first = rest_centroid(first);
    const cv::Point2d after_fourth = rest_centroid(fourth);
    EXPECT_LT(cv::norm(after_fourth - after_first), 1.0) << "rest centroid " << after_first << " -> " << after_fourth;
  }
}

// Regions of a binary mask and holes inside them (an 8-connected trace, as the contour is).
struct MaskTopology {
  int regions = 0, holes = 0;
};
MaskTopology Topology(const cv::Mat& mask) {
  std::vector<std::vector<cv::Point>> contours;
  std::vector<cv::Vec4i> hierarchy;
  cv::findContours(mask.clone(), contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE);
  MaskTopology t;
  for (const cv::Vec4i& h : hierarchy) (h[3] < 0 ? t.regions : t.holes)++;
  return t;
}

MaskTopology SilhouetteAtFirstPeak(Scene scene) {
  const CycleSpec& c = scene.script.cycles[0];
  const int peak = static_cast<int>((c.close_s + c.hold_s / 2) * scene.render.fps);
  scene.render.frames = peak + 1;
  Simulator sim(scene, 1);
  FrameRecord rec;
  rec.frame = -1;
  RenderFrameAfterReplay(sim, peak, &rec);
  EXPECT_GT(rec.state.contact_force_N[0], 1.0) << "frame " << peak << " is not squeezed";
  return Topology(rec.silhouette);
}

TEST(SimulatorTest, SqueezedSpongesAreDrawnSolid) {
  // A box skin inflated by the element radius (the old default) has its faces pushed apart along
  // their normals, which opens seams along the edges; the renderer culls the inner side seen through
  // them, so at the peak squeeze the palm showed through the sponge and its bulging front face came
  // out as a separate strip, in the frame and in the exact mask alike.
  for (const char* name : {"green_sponge", "orange_sponge", "yellow_sponge", "long_blue_sponge"}) {
    SCOPED_TRACE(name);
    const MaskTopology t = SilhouetteAtFirstPeak(ShortScene(name, 1));
    EXPECT_EQ(t.regions, 1);
    EXPECT_EQ(t.holes, 0);
  }
  Scene inflated = ShortScene("green_sponge", 1);
  inflated.object.skin_inflate_m = inflated.object.element_radius_m;
  EXPECT_GT(SilhouetteAtFirstPeak(inflated).regions, 1);  // the test sees the seams
}

TEST(SimulatorTest, TruthChecksOfAShortDatasetHold) {
  const Scene scene = ShortScene("orange_sponge", 20);
  const GenerateOptions o = Options(TempDir("truth"), 1);
  GenerateDataset(scene, o);
  const dataset::TruthReport r = dataset::CheckTruth(o.out_dir);
  EXPECT_GT(r.mask_color_agreement, 0.99);
  EXPECT_TRUE(r.grasp_contacts_measured);  // truth/state.csv carries the object contact columns
  // The encoder counts the motor shaft; the link follows it through the gears' stiffness, so the
  // counts and the true angle differ by rounding plus at most the 0.5 degree a loaded worm gear
  // yields (tests/sim/barrett_hand_test.cc): 0.5 deg x 125 x counts per motor radian.
  const double yield_counts = 0.5 * M_PI / 180 * 125 * scene.sensors.encoder_counts_per_rev / (2 * M_PI);
  EXPECT_LE(r.encoder_max_error_counts, 0.5 + yield_counts);
  EXPECT_GE(r.markers, 12);  // rim markers at 160x120 (more at higher resolution)
  // At rest every marker lies on the mask boundary (they are chosen there). Squeezed, the rim
  // markers beside the dents stay on the top face while the side face bulging below them forms the
  // outline, so they end up inside it: not asserted, measured in docs/scenes.md.
  const dataset::DatasetPaths paths{o.out_dir};
  const auto markers = dataset::ReadLabeledPoints(paths.Markers(), scene.render.frames);
  std::vector<dataset::Point2> rest;
  for (const dataset::LabeledPoint& m : markers[0]) rest.push_back(m.p);
  const cv::Mat rest_mask = cv::imread(paths.Mask(0).string(), cv::IMREAD_GRAYSCALE);
  for (double d : DistanceToBoundary(rest, rest_mask)) EXPECT_LE(d, 1.0);
  const dataset::DatasetInfo info = dataset::ReadInfo(o.out_dir / "dataset.json");
  EXPECT_TRUE(info.has_grid);
  EXPECT_EQ(info.frame_count, 20);
  EXPECT_NEAR(info.calibration.distal_ratio, 375, 1e-9);
  EXPECT_EQ(info.calibration.preset, "bh8-262");  // the paper's 8-bit gauges (docs/scenes.md)
  EXPECT_EQ(info.calibration.strain_max_counts, 255);
}

// MuJoCo's stage timers cover the frames (not the settling) and add up: the stages inside mj_step
// never exceed it, and one step a physics step of the scene's timestep.
TEST(SimulatorTest, PhysicsProfileSplitsTheStepsOfTheFrames) {
  const Scene scene = ShortScene("yellow_sponge", 6);
  SimulatorOptions options;
  options.render = false;
  options.profile_physics = true;
  Simulator sim(scene, 1, options);
  EXPECT_EQ(sim.physics_profile().steps, 0);
  FrameRecord rec;
  while (sim.Next(&rec)) {}
  const PhysicsProfile p = sim.physics_profile();
  // Frame f is reached after f / fps of physics: 5 frames of 1/30 s at 2 ms steps.
  EXPECT_NEAR(p.steps, 5.0 / scene.render.fps / scene.timestep_s, 1);
  EXPECT_GT(p.step_s, 0);
  EXPECT_GT(p.collision_s, 0);
  EXPECT_GT(p.solver_s, 0);
  EXPECT_GT(p.frame_forward_s, 0);
  EXPECT_GE(p.integration_s(), 0);
  const double inside = p.kinematics_s + p.inertia_s + p.collision_s + p.make_constraints_s + p.project_s +
                        p.velocity_s + p.actuation_s + p.acceleration_s + p.solver_s;
  EXPECT_LE(inside, p.forward_s * 1.001);
  EXPECT_GT(p.constraints, p.steps);  // the composite's shape constraints, every step
  EXPECT_GT(p.solver_iterations, 0);
}

TEST(SimulatorTest, FailedRunLeavesNoDataset) {
  Scene scene = ShortScene("round_ball", 2);
  const fs::path out = TempDir("nope") / "inner";  // parent missing
  EXPECT_THROW(GenerateDataset(scene, Options(out, 1)), InputError);
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace softbench::sim
