#pragma once
// Closed polygons in pixel coordinates (x right, y down): the nearest point of a polygon to a point
// (point-to-polyline distance), arc-length positions, perimeter, resampling. The one implementation
// of these for softbench: vision orders and projects contour nodes with it, the Hausdorff distance of
// geometry/hausdorff.h measures with it, learning's distances to an exact contour go through
// geometry/point_sets.h to it.
#include <vector>

#include <opencv2/core.hpp>

#include "geometry/point.h"

namespace softbench::geometry {

using Polygon = std::vector<cv::Point2d>;  // closed: the last vertex joins the first

// The same points as Point2 (the dataset types) and back, in order.
std::vector<Point2> ToPoints(const Polygon& polygon);
Polygon ToPolygon(const std::vector<Point2>& points);

// Nearest point of a closed polygon to a query point.
struct PolygonProjection {
  cv::Point2d point;     // nearest point on the polygon (on its edges, not only its vertices)
  double distance = 0;   // distance from the query to `point`, px
  double arc = 0;        // arc length from vertex 0 to `point` along the polygon, px
};

// The nearest point of `polygon`'s edges (the segment from each vertex to the next, the last to the
// first) to `p`; on a tie the earliest edge. A polygon of one vertex is that point. Throws InputError
// when `polygon` is empty.
PolygonProjection ProjectOntoPolygon(const cv::Point2d& p, const Polygon& polygon);

// Distance from `p` to the closed polygon's edges, px (ProjectOntoPolygon(p, polygon).distance).
// Throws InputError when `polygon` is empty.
double DistanceToPolygon(const cv::Point2d& p, const Polygon& polygon);

// Perimeter of a closed polygon, px.
double Perimeter(const Polygon& polygon);

// Points along a closed polygon at most `step` px apart, vertices included (each edge cut into
// ceil(length / step) equal pieces, at least one).
Polygon Densify(const Polygon& polygon, double step);

}  // namespace softbench::geometry
