#pragma once
// Distances between contours, in pixels, for comparing a predicted contour with a tracked or an exact
// one (issue 4, `softbench compare`).
#include <vector>

#include "dataset/dataset.h"

namespace softbench::learning {

// Mean distance between corresponding points of two ordered contours of the same node set:
// (1/K) Σ_k |a_k − b_k|. Throws InputError when the sizes differ ("expected K points, got M") or are 0.
double MeanPointError(const std::vector<dataset::Point2>& a, const std::vector<dataset::Point2>& b);

// Mean distance from each point of `points` to the closed polygon `polygon` (its edges, not only its
// vertices; geometry::DistancesToPolygon): the mean point error against an exact contour that has other
// vertices than the node set.
// Throws InputError when either is empty.
double MeanDistanceToPolygon(const std::vector<dataset::Point2>& points,
                             const std::vector<dataset::Point2>& polygon);

// Symmetric Hausdorff distance between two POINT SETS (vertices only, no edges), H = max(h(A,B), h(B,A))
// with h(A,B) = max_a min_b |a − b| (Cretu et al. 2012, eqs. 2–3): geometry::PointSetHausdorff
// (geometry/hausdorff.h has the one implementation). Throws InputError when either is empty.
double HausdorffDistance(const std::vector<dataset::Point2>& a, const std::vector<dataset::Point2>& b);

// The mean distance and the Hausdorff distance of one predicted contour against one reference.
struct ContourError {
  double mean_px = 0;       // mean point error (same node set) or mean distance to polygon
  double hausdorff_px = 0;  // symmetric Hausdorff distance
};

// Against a reference with the same node set (a tracked contour): MeanPointError + Hausdorff.
ContourError CompareToNodes(const std::vector<dataset::Point2>& predicted,
                            const std::vector<dataset::Point2>& reference);
// Against an exact polygon: MeanDistanceToPolygon + Hausdorff between the nodes and the polygon vertices.
ContourError CompareToPolygon(const std::vector<dataset::Point2>& predicted,
                              const std::vector<dataset::Point2>& polygon);

}  // namespace softbench::learning
