#pragma once
// Colour segmentation of the object of interest (Cretu et al. 2012, Section II-B and Table I):
//  - first frame (step 1): a growing neural gas clusters the 5-D vectors [H, S, V, X, Y] of the
//    downsampled region of interest; its nodes split into object C_f and background C_b, and the
//    colour of interest O_c is the mean HSV of the object nodes (LearnObjectColor);
//  - every frame: pixels within a tolerance of O_c become 1, the rest 0; a median filter removes
//    isolated patches; the object's areas are merged (every sizeable external region, holes filled:
//    a finger across the object splits it into parts); their edges give the contour points (boundary
//    trace by default, Sobel edge pixels as in the paper on request, see ContourPoints); black
//    pixels inside the object are grid points (ColorSegmenter).
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "vision/growing_neural_gas.h"
#include "vision/hsv_color.h"

namespace softbench::vision {

// How the GNG nodes were split into object and background.
enum class SplitRule {
  kChroma,  // saturated-and-bright nodes (high S*V) are the object: the paper's "background darker"
            // rule, with its swap built in for bright neutral backgrounds
  kValue,   // fallback for neutral objects: the brighter nodes are the object (paper's rule as is)
};

// A region of the thresholded, filtered frame is a part of the object when it holds at least this
// fraction of the largest region's size (and min_area_px); smaller ones are noise.
inline constexpr double kMinPartFraction = 0.05;

// Which points of the object's edge feed the contour GNG and NG.
enum class ContourPoints {
  kBoundary,  // the boundary traced as a chain, resampled every 0.5 px, half a pixel outwards: one
              // point per 0.5 px whatever the edge's direction (default)
  kSobel,     // every pixel where the Sobel gradient of the mask is non-zero (the paper's edge map): a
              // 2-3 px band whose density per unit length depends on the edge's direction (~40% more
              // pixels along diagonals), which makes NG nodes slide as the contour turns
};

struct ColorSegmentationParams {
  // --- Step 1: first-frame clustering ---
  cv::Rect roi;                  // region of interest in full-frame px; empty (0x0) = whole frame
  double downsample = 0.5;       // scale of the clustered image (Table I: 50%), in (0, 1]
  // Feature vector of a pixel: colour_weight * (S cos 2piH, S sin 2piH, V) then position_weight *
  // (X, Y) with X, Y scaled to [0, 1] over the ROI. Hue enters as an angle scaled by S, so hue wraps
  // (red works) and the noisy hue of grey pixels does not matter; colour dominates the clustering.
  double color_weight = 1.0;     // > 0
  double position_weight = 0.2;  // >= 0
  GrowingNeuralGasParams gng = DefaultColorGng();
  double min_object_chroma = 0.15;  // chroma (S*V) the object nodes must reach on average, (0, 1)
  double min_split_gap = 0.1;       // least gap between object and background means, (0, 1)
  double hue_group_width = 0.08;    // object nodes further than this in hue from the dominant hue are
                                    // background (multi-colour scenes), in (0, 0.5]

  // --- Every frame ---
  HsvTolerance tolerance;        // box around O_c that counts as object colour
  // Shaded faces: a face of a saturated object turned away from the light (e.g. a sponge's tilted
  // side face) keeps O_c's hue and saturation but is much darker than the V tolerance allows. Such
  // pixels count as object too: hue within tolerance.h, S at least O_c.s - shade_saturation_tolerance,
  // V from shade_min_value up to the tolerance box. Neutral backgrounds and fingers (S ~ 0) and mixed
  // rim pixels less than ~40% object fail the saturation floor. Applies only when that floor is at
  // least 0.4 (saturated objects); shade_min_value = 0 turns it off.
  double shade_min_value = 0.1;            // [0, 1)
  double shade_saturation_tolerance = 0.1; // [0, 1]
  int median_ksize = 5;          // median filter aperture, odd, >= 1 (1 = off)
  int restore_px = 1;            // after the median, thresholded pixels within this many 3x3 steps of
                                 // its output come back (the corners it rounds off), >= 0 (0 = off)
  int close_ksize = 0;           // morphological closing before the median (bridges grid lines), 0 = off;
                                 // with shaded faces on, it adds only pixels of O_c's hue and saturation
                                 // floor (any V: the dark lines), never neutral background between the
                                 // object and a separate dark sliver of it
  bool merge_regions = true;     // keep the largest region, holes filled (Section II-B: "merge the
                                 // areas of the object prior to the Sobel edge detector")
  ContourPoints contour_points = ContourPoints::kBoundary;
  int min_area_px = 30;          // a smaller object is "not found" in that frame, >= 1
  bool detect_grid = false;      // collect grid points (black within tolerance inside the object)
  double grid_value_ratio = 0.55;  // "black": V at most this fraction of the paper around it (a
                                  // grey-level closing of V: a shaded face is not ink), in (0, 1)
  int grid_window_px = 5;         // half-width of that closing, px (wider than a printed line)
  int grid_margin_px = 3;        // grid pixels closer than this to the object's edge are ignored

  static GrowingNeuralGasParams DefaultColorGng();
  // Throws InputError listing every invalid field.
  void Validate() const;
};

// Result of step 1.
struct ObjectColorModel {
  HsvColor color;                  // O_c: mean HSV of the object nodes
  std::vector<HsvColor> node_colors;  // HSV of every GNG node
  std::vector<cv::Point2f> node_positions;  // position of every GNG node, full-frame px
  std::vector<bool> is_object;     // C_f membership of every node
  std::vector<int> node_pixels;    // pixels of the clustered image won by every node
  SplitRule rule = SplitRule::kChroma;
  long gng_steps = 0;
};

// Step 1 on an 8-bit BGR frame. Throws InputError when the frame is empty or not 8-bit BGR, when the
// ROI is outside it, or when no object colour is found ("no object colour found: ...").
ObjectColorModel LearnObjectColor(const cv::Mat& bgr, const ColorSegmentationParams& params);

// Output of one frame's segmentation. Buffers are reused from call to call.
struct FrameSegmentation {
  cv::Mat hsv;        // 8UC3 HSV (full hue circle) of the frame
  cv::Mat raw;        // 8U, 255 where the colour is within tolerance of O_c
  cv::Mat filtered;   // 8U, raw after the median filter: the "pre-segmented image" (Chan-Vese input)
  cv::Mat mask;       // 8U, object mask: filtered, closed, merged (every sizeable region, holes filled)
  cv::Mat edges;      // 8U, 255 on Sobel edges of the mask (kSobel only; zeros otherwise)
  PointMatrix contour_points;  // n x 2 (x, y) px: points on the object's edge (see ContourPoints)
  // Parts of the contour: rows part_starts[p] .. part_starts[p+1]-1 of contour_points are the closed
  // boundary chain of part p (kBoundary: one chain per region of `mask`, largest first; kSobel: a single
  // unordered part). Size parts + 1; {0} when there is no contour point.
  std::vector<int> part_starts;
  PointMatrix grid_points;     // g x 2 (x, y) px: black pixels inside the object (detect_grid)
  int area_px = 0;    // object pixels in `mask`
  int regions = 0;    // separate sizeable regions in `mask` (> 1: e.g. a finger across the object)
  bool found = false; // area_px >= min_area_px
  cv::Rect box;       // bounding box of the object mask (empty when nothing was found)
  bool touches_window = false;  // the object reached the search window's edge (window given)
};

// Wall-clock time of each per-frame stage, seconds (accumulated over calls).
struct SegmentationTimes {
  double threshold_s = 0;  // HSV conversion and thresholding
  double median_s = 0;     // median filter
  double edges_s = 0;      // merging, Sobel edges, contour and grid points
};

// Per-frame segmentation at a fixed colour of interest.
class ColorSegmenter {
 public:
  // Throws InputError on invalid parameters.
  ColorSegmenter(const HsvColor& color, const ColorSegmentationParams& params);

  // Segments an 8-bit BGR frame. Throws InputError when the frame is empty or not 8-bit BGR.
  // `window` (optional) limits every stage to a search window around where the object was last seen
  // (pixels outside are background); `out->touches_window` then says whether the object reached the
  // window's edge (the caller should segment the whole frame again).
  void Segment(const cv::Mat& bgr, FrameSegmentation* out, SegmentationTimes* times = nullptr,
               const cv::Rect* window = nullptr) const;

  const HsvColor& color() const { return color_; }
  const ColorSegmentationParams& params() const { return params_; }

 private:
  HsvColor color_;
  ColorSegmentationParams params_;
  bool shade_ = false;  // the shaded-face box is in use (bit 2 of the tables)
  uchar lut_h_[256], lut_s_[256], lut_v_[256];
};

}  // namespace softbench::vision
