#include "learning/contour_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.h"
#include "geometry/point_sets.h"

namespace softbench::learning {

using dataset::Point2;

namespace {

double Distance(const Point2& a, const Point2& b) { return std::hypot(a.x - b.x, a.y - b.y); }

void RequireNonEmpty(const std::vector<Point2>& v, const char* what) {
  if (v.empty()) throw InputError(std::string("contour comparison: ") + what + " is empty");
}

}  // namespace

double MeanPointError(const std::vector<Point2>& a, const std::vector<Point2>& b) {
  RequireNonEmpty(a, "the first contour");
  if (a.size() != b.size()) {
    throw InputError("contour comparison: expected " + std::to_string(a.size()) + " points, got " +
                     std::to_string(b.size()));
  }
  double sum = 0;
  for (size_t k = 0; k < a.size(); ++k) sum += Distance(a[k], b[k]);
  return sum / static_cast<double>(a.size());
}

double MeanDistanceToPolygon(const std::vector<Point2>& points, const std::vector<Point2>& polygon) {
  RequireNonEmpty(points, "the point set");
  RequireNonEmpty(polygon, "the polygon");
  double sum = 0;
  for (double d : geometry::DistancesToPolygon(points, polygon)) sum += d;
  return sum / static_cast<double>(points.size());
}

double HausdorffDistance(const std::vector<Point2>& a, const std::vector<Point2>& b) {
  return geometry::PointSetHausdorff(a, b);
}

ContourError CompareToNodes(const std::vector<Point2>& predicted, const std::vector<Point2>& reference) {
  return {MeanPointError(predicted, reference), HausdorffDistance(predicted, reference)};
}

ContourError CompareToPolygon(const std::vector<Point2>& predicted, const std::vector<Point2>& polygon) {
  return {MeanDistanceToPolygon(predicted, polygon), HausdorffDistance(predicted, polygon)};
}

}  // namespace softbench::learning
