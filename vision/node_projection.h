#pragma once
// Emitted contour nodes on the traced boundary and its corners (docs/vision.md, step 11). An NG node is
// the centroid of the contour points it wins: on a cornered or tightly curved stretch that centroid lies
// off the contour, on the stretch's concave side (inside a box's corner, out in a finger's notch), and
// the chord between two nodes that straddle a corner cuts it. The tracker emits its nodes (1) moved
// towards their nearest point of the boundary chains, to within `slack_px`, and (2) where a chord cuts a
// corner, with the nearer node put on it. The NG keeps its own rows, so these moves never accumulate.
#include <vector>

#include "vision/growing_neural_gas.h"  // PointMatrix

namespace softbench::vision {

struct NodeProjectionParams {
  // A node moves onto the chain only from within this distance (one farther off, e.g. a node the order
  // step parked, is left where it is), px.
  float max_px = 4.0f;
  // The chain is the mask's outline to within half a pixel: a node that close is left as it is, a
  // farther one is moved to that distance (no step in its path as the distance crosses it), px.
  float slack_px = 0.5f;
  // A node moves onto a corner that the chord to its id-neighbour cuts by more than this, px.
  float corner_px = 1.0f;
};

// `points`: the boundary chains of the object's parts, part p = rows part_starts[p] ..
// part_starts[p+1]-1, each closed, in tracing order (FrameSegmentation's contour points). `nodes`: K x 2,
// the contour nodes in id order (a closed sequence), moved in place. A node moves at most half a spacing
// along the contour and never past a neighbour, so their order holds.
void ProjectNodesOntoChains(const PointMatrix& points, const std::vector<int>& part_starts, PointMatrix* nodes,
                            const NodeProjectionParams& params = {});

}  // namespace softbench::vision
