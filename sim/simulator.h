#pragma once
// Runs one scene: steps MuJoCo, drives the hand through the interaction script, renders the top
// camera off-screen and computes, at every camera frame, the sensor readings and the exact truth.
#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <random>
#include <vector>

#include "dataset/dataset.h"
#include "sim/physics_profile.h"
#include "sim/scene.h"

namespace softbench::sim {

// Everything the simulator produces at one camera frame.
struct FrameRecord {
  int frame = 0;
  cv::Mat image;       // BGR camera frame, 8-bit
  cv::Mat mask;        // exact visible-object mask, 8-bit, 255 = object pixel
  cv::Mat silhouette;  // object mask with the hand hidden, 8-bit
  std::vector<dataset::Point2> contour;        // ordered boundary polygon of the visible object
  std::vector<dataset::LabeledPoint> markers;  // rim material points, stable ids
  std::vector<dataset::LabeledPoint> grid;     // grid-line points on the top face (gridded objects)
  dataset::SensorSample sensors;               // what the hand reports
  dataset::StateSample state;                  // exact physical state
};

struct SimulatorOptions {
  bool render = true;        // render frames (false: physics and sensors only, e.g. for benchmarks)
  bool ground_truth = true;  // silhouette pass, masks, contour, markers (needs render)
  bool profile_physics = false;  // time MuJoCo's stages (physics_profile(); sets mjcb_time process-wide)
};

// Wall-clock time spent per stage over all frames so far, s: stepping, sensors and exact state
// (physics), the colour frame (render), the segmentation pass, masks, contour and markers (truth).
// Measured inside the same frames so that their ratios hold even when the machine's speed drifts.
struct StageTimes {
  double physics_s = 0;
  double render_s = 0;
  double truth_s = 0;
};

class Simulator {
 public:
  // Builds and compiles the scene's model (throws InputError for a bad scene, SimulationError for a
  // MuJoCo failure) and settles the object on the palm.
  Simulator(const Scene& scene, uint64_t seed, const SimulatorOptions& options = {});
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  int frame_count() const { return scene_.render.frames; }
  const Scene& scene() const { return scene_; }

  // Advances to the next camera frame and fills `out`; returns false after the last frame.
  bool Next(FrameRecord* out);

  // Advances to the next camera frame exactly as Next does (same physics, same sensor-noise draws)
  // but renders nothing: only `frame`, `sensors` and `state` of `out` are filled. Replaying frames
  // 0..k-1 and then calling Next gives frame k byte for byte as an uninterrupted run (resume).
  bool Replay(FrameRecord* out);

  // dataset.json contents for this run (camera intrinsics and pose, calibration, ...).
  dataset::DatasetInfo Info() const;

  // Width of the object at rest seen from the camera, px (for relative deformation measures).
  double RestWidthPx() const;

  const StageTimes& stage_times() const;

  // MuJoCo's stage timers over the frames so far (zero unless options.profile_physics).
  PhysicsProfile physics_profile() const;

 private:
  struct Impl;
  bool Advance(FrameRecord* out, bool render);
  Scene scene_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace softbench::sim
