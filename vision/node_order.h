#pragma once
// Node order by construction (docs/vision.md, "Node order"): after each frame's NG fit, the contour
// nodes (a closed sequence in id order) are related to the traced boundary chains of the object's
// parts by an order-preserving assignment, so that no two nodes can swap along the contour:
//  1. each part gets one cyclically contiguous block of node ids (the blocks in some cyclic order of
//     the parts, each at least a minimum size proportional to its part's length), chosen to keep as
//     many nodes as possible on the part they already lie on (dynamic programming over the cycle);
//  2. within its block, the nodes that lie on their part (within `anchor_px`) and form the longest
//     cyclically monotone run along it (longest increasing subsequence over every rotation, in the
//     chain's direction or against it) keep their NG positions;
//  3. every other node of the block is placed on the part's chain, spaced evenly in arc length
//     between its neighbouring kept nodes (in id order); a block without kept nodes is spread evenly
//     round its part from the point nearest its first node.
// Nodes whose part vanished or merged thus follow the boundary; a frame where the NG kept the order
// is left as the NG fitted it.
#include <vector>

#include "vision/growing_neural_gas.h"  // PointMatrix

namespace softbench::vision {

struct NodeOrderParams {
  double anchor_px = 3.0;        // a node farther than this from its part is re-placed
  double min_block_fraction = 0.5;  // each part's block holds at least this fraction of its
                                    // length-proportional share of the nodes (and >= min_block)
  int min_block = 3;
  // Kept nodes k block positions apart must lie >= min_gap_fraction * k * (part length / block
  // size) apart along the part: room for the nodes between them (piled-up nodes are spread out).
  double min_gap_fraction = 0.3;
  int max_parts = 6;             // parts beyond the largest max_parts get no nodes
  // Thin parts: a part other than the largest whose mean width (2 x area / length) is below
  // thin_width_fraction of the largest part's, e.g. the strip of side face a tilted sponge shows
  // below its top face. Its length-proportional share of nodes would take many rim nodes off their
  // material points; it gets only the nodes its outline needs instead: one per vertex of its chain
  // simplified to within thin_tolerance_px (Douglas-Peucker), at least min_block, at most its share;
  // they are placed on those vertices. Its block is where the nodes lie nearest to it. 0 = off
  // (every part by share).
  double thin_width_fraction = 0.4;
  double thin_tolerance_px = 1.0;
};

// True when part p (p >= 1) of the chains (rows part_starts[p] .. part_starts[p+1]-1 of `points`,
// part 0 the largest) is a thin part: mean width 2 x area / length below
// params.thin_width_fraction x part 0's (false when that is 0).
bool IsThinPart(const PointMatrix& points, const std::vector<int>& part_starts, int p, const NodeOrderParams& params);

struct NodeOrderResult {
  int moved = 0;          // nodes re-placed
  int relabelled = 0;     // nodes moved to another part than their nearest
  int parts = 0;          // parts that got nodes
  int thin_parts = 0;     // of which thin parts (nodes on their outline's vertices)
  std::vector<int> thin_nodes;  // ids of the nodes placed on thin parts
  int direction = 1;      // +1: node ids go along the chains' direction, -1 against it
};

// `points`: the boundary chains of all parts, part p = rows part_starts[p] .. part_starts[p+1]-1,
// each a closed chain in tracing order, parts largest first (FrameSegmentation's contour points).
// `nodes`: K x (>= 2) matrix, columns 0-1 the contour nodes' x, y in id order (other columns, e.g.
// the ordered NG's arc coordinates, are left alone). `direction_hint`: the direction used for a
// block without kept nodes (+1 or -1); the result's direction is the one found on the largest block.
NodeOrderResult EnforceNodeOrder(const PointMatrix& points, const std::vector<int>& part_starts, PointMatrix* nodes,
                                 int direction_hint = 1, const NodeOrderParams& params = {});

}  // namespace softbench::vision
