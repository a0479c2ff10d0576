#pragma once
// geometry/polygon.h and geometry/hausdorff.h for contours held as geometry::Point2 (dataset::Point2),
// without OpenCV in the interface: learning/ uses these. Each converts its arguments and calls the
// one implementation there, so the numbers are the same to the bit.
#include <vector>

#include "geometry/point.h"

namespace softbench::geometry {

// Distance from each of `points` to the closed polygon `polygon` (its edges, not only its vertices),
// px, in the order of `points` (DistanceToPolygon). Throws InputError when `polygon` is empty.
std::vector<double> DistancesToPolygon(const std::vector<Point2>& points, const std::vector<Point2>& polygon);

// h(A, B) and H(A, B) (eqs. 3 and 2) between POINT SETS (vertices only), as DirectedPointSetHausdorff
// and PointSetHausdorff of geometry/hausdorff.h; they throw as those do.
double DirectedPointSetHausdorff(const std::vector<Point2>& a, const std::vector<Point2>& b);
double PointSetHausdorff(const std::vector<Point2>& a, const std::vector<Point2>& b);

}  // namespace softbench::geometry
