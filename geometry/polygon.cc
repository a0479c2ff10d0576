#include "geometry/polygon.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace softbench::geometry {

std::vector<Point2> ToPoints(const Polygon& polygon) {
  std::vector<Point2> out;
  out.reserve(polygon.size());
  for (const cv::Point2d& p : polygon) out.push_back({p.x, p.y});
  return out;
}

Polygon ToPolygon(const std::vector<Point2>& points) {
  Polygon out;
  out.reserve(points.size());
  for (const Point2& p : points) out.emplace_back(p.x, p.y);
  return out;
}

PolygonProjection ProjectOntoPolygon(const cv::Point2d& p, const Polygon& polygon) {
  if (polygon.empty()) throw InputError("projection onto an empty polygon");
  PolygonProjection best;
  best.distance = 1e300;
  double arc = 0;
  const size_t n = polygon.size();
  for (size_t i = 0; i < n; ++i) {
    // Foot of p on the segment [a, b], clamped to its ends.
    const cv::Point2d& a = polygon[i];
    const cv::Point2d& b = polygon[(i + 1) % n];
    const cv::Point2d ab = b - a;
    const double len2 = ab.dot(ab);
    double t = len2 > 0 ? (p - a).dot(ab) / len2 : 0;
    t = std::clamp(t, 0.0, 1.0);
    const cv::Point2d q = a + t * ab;
    const double d = std::hypot(p.x - q.x, p.y - q.y);
    const double len = std::sqrt(len2);
    // Strictly nearer only: the earliest edge wins a tie.
    if (d < best.distance) {
      best.distance = d;
      best.point = q;
      best.arc = arc + t * len;
    }
    arc += len;
  }
  return best;
}

double DistanceToPolygon(const cv::Point2d& p, const Polygon& polygon) {
  return ProjectOntoPolygon(p, polygon).distance;
}

double Perimeter(const Polygon& polygon) {
  double s = 0;
  for (size_t i = 0; i < polygon.size(); ++i) {
    const cv::Point2d d = polygon[(i + 1) % polygon.size()] - polygon[i];
    s += std::hypot(d.x, d.y);
  }
  return s;
}

Polygon Densify(const Polygon& polygon, double step) {
  Polygon out;
  const size_t n = polygon.size();
  for (size_t i = 0; i < n; ++i) {
    const cv::Point2d& a = polygon[i];
    const cv::Point2d& b = polygon[(i + 1) % n];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    const int k = std::max(1, static_cast<int>(std::ceil(len / step)));
    for (int j = 0; j < k; ++j) out.push_back(a + (b - a) * (static_cast<double>(j) / k));
  }
  return out;
}

}  // namespace softbench::geometry
