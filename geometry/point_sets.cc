#include "geometry/point_sets.h"

#include "common/error.h"
#include "geometry/hausdorff.h"
#include "geometry/polygon.h"

namespace softbench::geometry {

std::vector<double> DistancesToPolygon(const std::vector<Point2>& points, const std::vector<Point2>& polygon) {
  if (polygon.empty()) throw InputError("distance to an empty polygon");
  const Polygon poly = ToPolygon(polygon);
  std::vector<double> out;
  out.reserve(points.size());
  for (const Point2& p : points) out.push_back(DistanceToPolygon({p.x, p.y}, poly));
  return out;
}

double DirectedPointSetHausdorff(const std::vector<Point2>& a, const std::vector<Point2>& b) {
  return DirectedPointSetHausdorff(ToPolygon(a), ToPolygon(b));
}

double PointSetHausdorff(const std::vector<Point2>& a, const std::vector<Point2>& b) {
  return PointSetHausdorff(ToPolygon(a), ToPolygon(b));
}

}  // namespace softbench::geometry
