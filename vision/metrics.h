#pragma once
// Evaluation of segmentation and tracking against exact ground truth (Cretu et al. 2012, Section
// III): the pixel error E (eq. 1), the Hausdorff distance between contours (eqs. 2-3), the per-marker
// error (each tracked node paired with its nearest exact marker in the first frame, then followed)
// and the node-order check (no two nodes swap places along the contour).
#include <limits>
#include <vector>

#include <opencv2/core.hpp>

#include "dataset/dataset.h"
#include "geometry/hausdorff.h"
#include "vision/polygon.h"

namespace softbench::vision {

// Misclassified pixels of one frame.
struct PixelErrorCounts {
  long object_wrong = 0;      // N_ow: object in the truth, background in the result
  long background_wrong = 0;  // N_bw: background in the truth, object in the result
  long pixels = 0;            // N: pixels in the frame
  double Rate() const { return pixels ? double(object_wrong + background_wrong) / double(pixels) : 0; }
};

// Compares a binary result with a binary truth mask (8U, non-zero = object, same size). Throws
// InputError naming both sizes when they differ.
PixelErrorCounts CountPixelErrors(const cv::Mat& result, const cv::Mat& truth);

// E = sum_i (N_ow^i + N_bw^i) / (N f) over the frames added (eq. 1).
class PixelErrorMeter {
 public:
  void Add(const PixelErrorCounts& c);
  double E() const;
  long frames() const { return frames_; }

 private:
  double wrong_ = 0, pixels_ = 0;
  long frames_ = 0;
};

// The Hausdorff distance between contours (eqs. 2-3) is geometry's: closed polygons and unions of
// them taken as curves, A sampled every step_px (geometry/hausdorff.h).
using geometry::DirectedHausdorff;
using geometry::Hausdorff;

// Index of the polygon of `parts` nearest to p (-1 when parts is empty).
int NearestPart(const cv::Point2d& p, const std::vector<Polygon>& parts);

// Tracked contour of an object seen in parts: the nodes (given in id order) grouped by their nearest
// part of `parts`; out[p] is the closed polygon through the nodes nearest to parts[p], in id order
// (empty when no node is nearest to it). Size parts.size().
std::vector<Polygon> GroupByNearestPart(const std::vector<cv::Point2d>& nodes_in_order,
                                        const std::vector<Polygon>& parts);

// Largest distance between two points of a polygon's vertices (the object's diameter), px.
double Diameter(const Polygon& p);

// Which nodes of a track lie on the contour, and their order along it, decided on a reference frame:
// nodes within `max_distance_px` of the exact contour are contour nodes, sorted by arc length.
struct NodeRoles {
  std::vector<int> contour;  // node ids along the contour, in order
  std::vector<int> interior; // the other node ids (grid nodes)
};
NodeRoles ClassifyNodes(const std::vector<dataset::Point2>& nodes, const Polygon& exact_contour,
                        double max_distance_px);

// Number of order violations of nodes that should follow each other along a closed contour: each
// node is projected onto `contour` and the cyclic sequence of arc lengths must be monotone (in either
// direction). 0 = no swaps; each adjacent pair out of order counts 1.
int CountOrderSwaps(const std::vector<cv::Point2d>& nodes_in_order, const Polygon& contour);
// The same on an object seen in parts: each node is counted on its nearest part, and the nodes of each
// part, in id order, must be cyclically monotone along it; the sum over parts.
int CountOrderSwaps(const std::vector<cv::Point2d>& nodes_in_order, const std::vector<Polygon>& parts);

// Per-marker error: node k is paired with its nearest exact marker on the first frame (hidden or
// not: a marker under a finger is still the material point there), then the distance between node k
// and that marker is measured on every frame where the node exists and the marker is visible. The
// displacement error leaves out the first frame's offset between node and marker (which only says how
// far apart the markers are): |(node_t - marker_t) - (node_0 - marker_0)|, i.e. slip and drift.
//
// With a finite `max_pair_px`, a node is paired only with a marker visible on the first frame and
// within that distance of it (a node that does not sit on the rim there, e.g. on the edge of a finger
// lying over the object, has no marker); unpaired nodes are not measured.
class MarkerErrorMeter {
 public:
  // Pairs `nodes` (ids given by `node_ids`) with `markers` on the first frame. Throws InputError when
  // there is no marker.
  MarkerErrorMeter(const std::vector<dataset::Point2>& nodes, const std::vector<int>& node_ids,
                   const std::vector<dataset::LabeledPoint>& markers,
                   double max_pair_px = std::numeric_limits<double>::infinity());
  int pairs() const { return static_cast<int>(node_ids_.size()); }  // nodes paired with a marker
  // Adds one frame; returns its mean error over nodes whose marker is on the outline (NaN when none).
  double Add(const std::vector<dataset::Point2>& nodes, const std::vector<dataset::LabeledPoint>& markers);
  double Mean() const;                 // over every node and frame added
  double MeanOfFirst(int frames) const;  // mean of the per-frame means of the first `frames` frames
  double MeanOfLast(int frames) const;
  double DisplacementMean() const;     // displacement error over every node and frame added
  const std::vector<double>& per_frame() const { return per_frame_; }
  const std::vector<int>& paired_nodes() const { return node_ids_; }    // ids of the paired nodes
  const std::vector<int>& marker_of_node() const { return marker_id_; }  // marker id per paired_nodes()[i]

 private:
  std::vector<int> node_ids_, marker_id_;
  std::vector<cv::Point2d> offset0_;  // node - marker on the first frame, per pair
  std::vector<double> per_frame_;
  double sum_ = 0, displacement_sum_ = 0;
  long count_ = 0;
};

}  // namespace softbench::vision
