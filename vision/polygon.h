#pragma once
// vision's names for geometry's closed polygons (geometry/polygon.h) and mask outlines
// (geometry/mask_boundary.h): the contour type every vision module uses, the nearest point of a
// polygon, arc lengths, resampling, and the outer boundaries of a mask with geometry's one rule for
// the largest region (RegionSize), the rule the simulator's exact contour uses too.
#include "geometry/mask_boundary.h"
#include "geometry/polygon.h"

namespace softbench::vision {

using geometry::Densify;
using geometry::DistanceToPolygon;
using geometry::ExternalContours;
using geometry::LargestContour;
using geometry::Perimeter;
using geometry::Polygon;
using geometry::PolygonProjection;
using geometry::ProjectOntoPolygon;

}  // namespace softbench::vision
