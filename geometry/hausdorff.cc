#include "geometry/hausdorff.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <opencv2/imgproc.hpp>

#include "common/error.h"

namespace softbench::geometry {

namespace {

// Eq. 3's outer max: the largest of `nearest(a)` over the points a of A, where `nearest` is the
// distance from a to B (a point set, a polygon, a union of polygons, a distance map). 0 for an empty A.
template <class Points, class NearestDistance>
double MaxOfNearest(const Points& a, NearestDistance nearest) {
  double worst = 0;
  for (const auto& p : a) worst = std::max(worst, nearest(p));
  return worst;
}

bool NoVertex(const std::vector<Polygon>& u) {
  return std::all_of(u.begin(), u.end(), [](const Polygon& p) { return p.empty(); });
}

// The points of a union, each part sampled every `step_px`.
Polygon DensifyUnion(const std::vector<Polygon>& u, double step_px) {
  Polygon out;
  for (const Polygon& p : u) {
    if (p.empty()) continue;
    const Polygon dense = Densify(p, step_px);
    out.insert(out.end(), dense.begin(), dense.end());
  }
  return out;
}

void RequirePoints(const std::vector<cv::Point2d>& v, const char* which) {
  if (v.empty()) throw InputError(std::string("Hausdorff distance: the ") + which + " point set is empty");
}

}  // namespace

double DirectedHausdorff(const Polygon& a, const Polygon& b, double step_px) {
  if (a.empty() || b.empty()) throw InputError("Hausdorff distance of an empty contour");
  return MaxOfNearest(Densify(a, step_px), [&](const cv::Point2d& p) { return DistanceToPolygon(p, b); });
}

double Hausdorff(const Polygon& a, const Polygon& b, double step_px) {
  return std::max(DirectedHausdorff(a, b, step_px), DirectedHausdorff(b, a, step_px));
}

double DirectedHausdorff(const std::vector<Polygon>& a, const std::vector<Polygon>& b, double step_px) {
  if (NoVertex(a) || NoVertex(b)) throw InputError("Hausdorff distance of an empty contour");
  return MaxOfNearest(DensifyUnion(a, step_px), [&](const cv::Point2d& p) {
    double d = std::numeric_limits<double>::infinity();
    for (const Polygon& pb : b)
      if (!pb.empty()) d = std::min(d, DistanceToPolygon(p, pb));
    return d;
  });
}

double Hausdorff(const std::vector<Polygon>& a, const std::vector<Polygon>& b, double step_px) {
  return std::max(DirectedHausdorff(a, b, step_px), DirectedHausdorff(b, a, step_px));
}

double DirectedPointSetHausdorff(const std::vector<cv::Point2d>& a, const std::vector<cv::Point2d>& b) {
  RequirePoints(a, "first");
  RequirePoints(b, "second");
  return MaxOfNearest(a, [&](const cv::Point2d& p) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const cv::Point2d& q : b) nearest = std::min(nearest, std::hypot(p.x - q.x, p.y - q.y));
    return nearest;
  });
}

double PointSetHausdorff(const std::vector<cv::Point2d>& a, const std::vector<cv::Point2d>& b) {
  RequirePoints(a, "first");
  RequirePoints(b, "second");
  return std::max(DirectedPointSetHausdorff(a, b), DirectedPointSetHausdorff(b, a));
}

PixelDistanceMap::PixelDistanceMap(const std::vector<cv::Point>& points, cv::Size size) {
  // Zero at the points, then the distance transform of the rest.
  cv::Mat target(size, CV_8U, cv::Scalar(255));
  const cv::Rect inside(0, 0, size.width, size.height);
  for (const cv::Point& p : points)
    if (inside.contains(p)) target.at<unsigned char>(p) = 0;
  cv::distanceTransform(target, distance_, cv::DIST_L2, cv::DIST_MASK_PRECISE);
}

double DirectedPointSetHausdorff(const std::vector<cv::Point>& a, const PixelDistanceMap& b) {
  // A point outside the map has no distance there; 0 leaves the maximum as it is.
  return MaxOfNearest(a, [&](const cv::Point& p) { return b.Contains(p) ? double(b.At(p)) : 0.0; });
}

}  // namespace softbench::geometry
