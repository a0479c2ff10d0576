#pragma once
// The Hausdorff distance of Cretu et al. 2012, eqs. 2-3, in pixels: the one implementation in
// softbench. Eq. 3, the directed distance, is h(A, B) = max_{a in A} min_{b in B} ||a - b||; eq. 2, the
// symmetric one, is H(A, B) = max(h(A, B), h(B, A)). What A and B are decides which function to call:
//
//   closed polygons taken as CURVES     DirectedHausdorff / Hausdorff (Polygon or unions of Polygons):
//                                       A sampled every `step_px` along its edges, distances to B's
//                                       edges. Tracking vs the exact contour (vision's metrics).
//   POINT SETS (vertices only)          DirectedPointSetHausdorff / PointSetHausdorff: every point of A
//                                       to the nearest point of B. Predicted contour nodes vs tracked
//                                       nodes or the exact contour's vertices (learning's metrics).
//   PIXEL point sets, B as a distance   DirectedPointSetHausdorff(pixels, PixelDistanceMap): the point-
//   map                                 set distance with B's nearest distances read from a distance
//                                       transform (single precision). Deformation of an exact
//                                       silhouette vs the rest one (dataset's truth checks).
//
// All share one max-of-nearest loop (hausdorff.cc); they differ only in how the distance from a point
// of A to B is found.
#include <vector>

#include <opencv2/core.hpp>

#include "geometry/polygon.h"

namespace softbench::geometry {

// h(A, B) (eq. 3) between closed polygons as curves: A is sampled every `step_px` (Densify), distances
// are to B's edges (DistanceToPolygon). Throws InputError when either is empty.
double DirectedHausdorff(const Polygon& a, const Polygon& b, double step_px = 0.25);
// H(A, B) = max(h(A, B), h(B, A)) (eq. 2) between closed polygons as curves.
double Hausdorff(const Polygon& a, const Polygon& b, double step_px = 0.25);

// The same between unions of closed polygons (an object seen in several parts): h(A, B) is the
// largest distance from a point of any polygon of A to the nearest polygon of B; empty polygons are
// left out. Throws InputError when either union holds no vertex.
double DirectedHausdorff(const std::vector<Polygon>& a, const std::vector<Polygon>& b, double step_px = 0.25);
double Hausdorff(const std::vector<Polygon>& a, const std::vector<Polygon>& b, double step_px = 0.25);

// h(A, B) (eq. 3) between point sets: each point of A to the nearest point of B (no edges). Throws
// InputError "... the first point set is empty" / "... the second point set is empty".
double DirectedPointSetHausdorff(const std::vector<cv::Point2d>& a, const std::vector<cv::Point2d>& b);
// H(A, B) (eq. 2) between point sets. Throws as DirectedPointSetHausdorff (A checked first).
double PointSetHausdorff(const std::vector<cv::Point2d>& a, const std::vector<cv::Point2d>& b);

// Distance from every pixel of an image of `size` to the nearest of `points` (those inside the image;
// the others are ignored), exact Euclidean distance between pixel centres (OpenCV's distanceTransform,
// DIST_L2 with DIST_MASK_PRECISE), stored in single precision. A fast "distance to point set B" for
// many queries at pixel positions.
class PixelDistanceMap {
 public:
  PixelDistanceMap(const std::vector<cv::Point>& points, cv::Size size);
  cv::Size size() const { return distance_.size(); }
  bool Contains(const cv::Point& p) const {
    return p.x >= 0 && p.y >= 0 && p.x < distance_.cols && p.y < distance_.rows;
  }
  // Distance from pixel `p` (Contains(p)) to the nearest point, px.
  float At(const cv::Point& p) const { return distance_.at<float>(p); }

 private:
  cv::Mat distance_;  // CV_32F
};

// h(A, B) (eq. 3) between pixel point sets, B given by its distance map: points of A outside the map
// are left out; 0 when none is inside.
double DirectedPointSetHausdorff(const std::vector<cv::Point>& a, const PixelDistanceMap& b);

}  // namespace softbench::geometry
