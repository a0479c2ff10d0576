#pragma once
// Shape deformation monitoring (Cretu et al. 2012, Table I): step 1 on the first frame finds the
// colour of interest O_c, segments the object and trains a second GNG on its contour points to get
// the compact contour M_GNG (and a third on the grid points of a gridded object); step 2, on every
// later frame where a grey-level frame difference says something moved, segments again at O_c and
// fits a neural gas started from the previous nodes, so node k stays with the same part of the
// contour in every frame. Frames are streamed: the tracker holds one frame's buffers, never the
// sequence.
//
// The Chan-Vese baseline runs through the same tracker (method kChanVese): same segmentation, same
// motion gate, the level set evolved on the pre-segmented image instead of the NG; its node set is the
// first frame's contour GNG, each node then moved to its nearest point on the new level-set contour.
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "dataset/dataset.h"
#include "vision/chan_vese.h"
#include "vision/color_segmentation.h"
#include "vision/growing_neural_gas.h"
#include "vision/neural_gas.h"
#include "vision/node_order.h"
#include "vision/outline_match.h"
#include "vision/polygon.h"

namespace softbench::vision {

enum class TrackMethod { kNeuralGas, kChanVese };

struct ContourTrackerParams {
  TrackMethod method = TrackMethod::kNeuralGas;
  ColorSegmentationParams segmentation;                  // step 1 clustering and per-frame thresholds
  GrowingNeuralGasParams contour_gng = DefaultContourGng();  // M_GNG on the first frame's contour
  NeuralGasParams ng;                                    // the per-frame neural gas
  ChanVeseParams chan_vese;                              // the baseline's level set
  // Node budget of the contour GNG: one node per node_spacing_px of contour (perimeter of the first
  // frame's object, plus grid-line length estimated as grid pixels / 3), within
  // [min_nodes, contour_gng.max_nodes]; 0 = always contour_gng.max_nodes.
  double node_spacing_px = 5.0;  // >= 0
  int min_nodes = 12;            // >= 3
  // Ordered NG: contour inputs and nodes get their arc-length position along the contour (as a
  // point on a circle of radius arc_weight * perimeter / 2 pi) as two extra coordinates, so that nodes
  // keep their order even across narrow notches such as a finger over the object. 0 = plain 2-D NG.
  // Needs ContourPoints::kBoundary (ordered inputs).
  double arc_weight = 0.25;      // >= 0
  // Node order by construction (vision/node_order.h): after every NG fit the contour nodes are
  // related to the parts' boundary chains by an order-preserving assignment, so no two nodes swap
  // along the contour. false: the NG's positions as they are.
  bool keep_order = true;
  NodeOrderParams order;
  // Emitted contour nodes (track.csv, contours()) are the NG nodes moved to within half a pixel of the
  // traced boundary chain (an NG node is a centroid of contour points and lies off a cornered or tightly
  // curved contour), and where the chord between two id-neighbours cuts a corner of the chain by more
  // than 1 px, the nearer of the two put on the corner (if that brings both its chords closer). The
  // NG itself keeps its unmoved nodes. Needs ContourPoints::kBoundary. false: the NG's nodes as they are.
  bool project_nodes = true;
  // Drift correction (vision/outline_match.h): on a fitted frame where the object is one part and its
  // traced boundary lies within realign_px of the first frame's everywhere (the object is back in its
  // first-frame outline), the nodes are put back where they were on the first frame instead of being
  // refitted, so a shift along the rim left by a squeeze does not outlast it. 0 = off. Needs
  // ContourPoints::kBoundary and a first frame where the object is one part.
  double realign_px = 1.0;       // >= 0
  int motion_threshold = 8;      // grey levels: a pixel "changed" when |I_t - I_ref| exceeds this
  int motion_min_pixels = 1;     // motion when at least this many pixels changed, >= 1
  bool search_window = true;     // segment in a window around the last object (whole frame if it
                                 // is not found there or reaches the window's edge)
  bool lose_split_object = false; // true: a frame where the object is seen in several parts (a finger
                                  // lying across it) is lost. Default: the NG fits the boundaries of
                                  // all parts (docs/vision.md, "Occluded and split objects")
  double min_area_ratio = 0.2;   // object area below this fraction of the first frame's: lost, (0, 1]

  static GrowingNeuralGasParams DefaultContourGng();
  // Throws InputError listing every invalid field.
  void Validate() const;
};

// Accumulated wall-clock time of each stage, seconds, and frame counts.
struct TrackerTimes {
  double first_frame_s = 0;    // step 1 (colour GNG, segmentation, contour GNG)
  double color_gng_s = 0;      // colour GNG alone (part of first_frame_s)
  double contour_gng_s = 0;    // contour GNG alone (part of first_frame_s)
  double motion_s = 0;         // grey-level frame difference
  SegmentationTimes segmentation;  // threshold, median, edges (motion frames)
  double fit_s = 0;            // NG (or Chan-Vese) fit, motion frames
  long frames = 0;             // frames seen, the first included
  long fitted = 0;             // frames fitted (motion, object found)
  long held = 0;               // frames held (no motion)
  long lost = 0;               // frames lost
  long realigned = 0;          // fitted frames whose nodes were put back to the first frame's (realign_px)
};

class ContourTracker {
 public:
  // Throws InputError on invalid parameters.
  explicit ContourTracker(const ContourTrackerParams& params);

  // Step 1 on the first frame (8-bit BGR). O_c is learnt by the colour GNG unless `color` is given
  // (the classical-HSV variant). Throws InputError when the frame is not 8-bit colour, when no object
  // colour is found, or when the object or its contour is not found in the first frame.
  dataset::TrackFrame Start(const cv::Mat& bgr, const HsvColor* color = nullptr);

  // Step 2 on the next frame: kFitted (moved and refitted), kHeld (no motion: nodes kept) or kLost
  // (object or contour not found, or too small: no nodes; tracking resumes from the last nodes). An
  // object seen in several parts is fitted on the boundaries of all of them.
  // Throws InputError when the frame's size or type differs from the first frame's.
  dataset::TrackFrame Next(const cv::Mat& bgr);

  int node_count() const { return static_cast<int>(nodes_.rows()); }
  // Nodes 0..contour_node_count()-1 lie on the contour, in order along it; the rest are grid nodes.
  int contour_node_count() const { return contour_nodes_; }
  const HsvColor& color() const { return color_; }
  const ObjectColorModel& color_model() const { return color_model_; }  // empty when color was given
  const FrameSegmentation& segmentation() const { return seg_; }       // of the last segmented frame
  // The tracked contour of the last fitted frame: ordered contour nodes (NG) or the level-set
  // contour (Chan-Vese), px. contour(): the largest part; contours(): every part, largest first (NG:
  // the nodes nearest to each part of the segmented object, in id order).
  const Polygon& contour() const { return contours_.empty() ? empty_ : contours_[0]; }
  const std::vector<Polygon>& contours() const { return contours_; }
  const TrackerTimes& times() const { return times_; }
  const ContourTrackerParams& params() const { return params_; }

 private:
  void SetContourFromNodes();
  void UpdateWindow();
  void CollectNodes();
  void ProjectNodesOntoContour();
  void ArcCoordinates(const PointMatrix& points, const std::vector<int>& part_starts, PointMatrix* out);
  void KeepOrder();
  void SettleFirstFrame(const PointMatrix& contour_samples);
  bool RealignToFirstFrame();
  void RestoreThinNodes();
  void RefitUntilSettled(const PointMatrix& samples, const std::vector<int>& part_starts, long frame);
  bool Fit(const cv::Mat& bgr, long frame);
  dataset::TrackFrame Emit(dataset::TrackStatus status) const;

  ContourTrackerParams params_;
  HsvColor color_;
  ObjectColorModel color_model_;
  std::unique_ptr<ColorSegmenter> segmenter_;
  std::unique_ptr<NeuralGas> ng_;       // contour nodes
  std::unique_ptr<NeuralGas> grid_ng_;  // grid nodes (gridded objects)
  std::unique_ptr<ChanVeseSegmenter> chan_vese_;
  FrameSegmentation seg_;
  PointMatrix nodes_;
  int contour_nodes_ = 0;
  bool ordered_ = false;            // contour NG in 4-D (x, y, arc position)
  double arc_scale_ = 1;            // radius of the arc-position circle of the last inputs, px
  PointMatrix ordered_samples_;     // the last 4-D inputs
  bool uniform_arc_on_one_part_ = false;  // single-part frames: uniform arc positions (keep_order off)
  int order_direction_ = 1;         // node ids along (+1) or against (-1) the traced chains
  // Nodes the order step placed on thin parts (node_order.h) on the last fitted frame, and their NG
  // rows as fitted on the largest part's boundary: the NG goes on fitting them there (so the nodes
  // beside them keep their material points), while the output shows them on the thin part.
  std::vector<int> thin_nodes_;
  PointMatrix thin_rows_;
  int first_area_px_ = 0;
  // The first frame's outline and NG rows (contour, grid), for the drift correction (realign_px).
  OutlineMatcher first_outline_;
  PointMatrix first_rows_, first_grid_rows_;
  double first_arc_scale_ = 1;
  std::vector<Polygon> contours_;
  Polygon empty_;
  cv::Mat gray_, reference_gray_;
  cv::Size size_;
  cv::Rect window_;
  bool lost_ = false;
  long frame_ = 0;
  TrackerTimes times_;
};

}  // namespace softbench::vision
