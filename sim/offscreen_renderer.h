#pragma once
// Off-screen rendering of a MuJoCo camera with OSMesa (no display, no GLFW): colour frames and
// flat-colour segmentation passes for exact ground truth (DESIGN.md §3).
#include <mujoco/mujoco.h>

#include <functional>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace softbench::sim {

class OffscreenRenderer {
 public:
  // Creates a width×height OSMesa context and MuJoCo render context for `model`; the model's
  // <visual><global offwidth offheight> must be at least that large. Throws SimulationError.
  OffscreenRenderer(const mjModel* model, int width, int height);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }

  // Builds the abstract scene of fixed camera `camera_id` with `option` (skin vertices included).
  // Several Draw calls can then share it: one update per frame instead of one per pass.
  void UpdateScene(mjData* data, int camera_id, const mjvOption& option);

  // Draws the last updated scene into an 8-bit BGR image (OpenCV order), top row first. `segment`
  // renders every object in a flat colour encoding its id (mjRND_IDCOLOR) with no lighting,
  // anti-aliasing or texture: a pixel-exact label image. Leaves out the geoms for which `hide`
  // returns true (the scene itself is left as it was). `depth_m`, when given, gets each pixel's
  // distance from the camera along its optical axis (CV_32F, top row first; the far plane where
  // nothing was drawn).
  using GeomFilter = std::function<bool(const mjvGeom&)>;
  cv::Mat Draw(bool segment, const GeomFilter& hide = nullptr, cv::Mat* depth_m = nullptr);

  // For an image drawn with segment = true: the segmentation id (objid + 1 of the drawn mjvGeom's
  // segid; 0 = nothing) of every pixel.
  static cv::Mat DecodeSegmentIds(const cv::Mat& segment_bgr);

  // The abstract scene of the last UpdateScene (for reading e.g. skin vertex positions).
  const mjvScene& scene() const { return scene_; }

 private:
  struct GlContext;
  const mjModel* model_;
  int width_;
  int height_;
  std::unique_ptr<GlContext> gl_;
  mjvScene scene_;
  mjrContext context_;
  mjvCamera camera_;
  std::vector<mjvGeom> saved_geoms_;  // the scene's geoms while a filtered Draw reorders them
};

// The visible mask compares the colour frame's depth with a segmentation pass's that leaves the hand
// out (Simulator). That holds only while the colour pass writes depth where a segmentation pass of
// the same geoms does and nowhere else: opaque geoms in `hand_geom_group` (MuJoCo writes no depth for
// alpha < 0.995), no skybox, no reflective material. Throws SimulationError naming `context`.
void RequireDepthComparableScene(const mjModel* model, int hand_geom_group, const std::string& context);

}  // namespace softbench::sim
