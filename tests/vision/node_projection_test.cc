#include "vision/node_projection.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace softbench::vision {
namespace {

// A 40 x 40 px square traced clockwise (image coordinates) every 0.5 px, corners included.
PointMatrix SquareChain() {
  const float corners[5][2] = {{10, 10}, {50, 10}, {50, 50}, {10, 50}, {10, 10}};
  std::vector<std::pair<float, float>> pts;
  for (int s = 0; s < 4; ++s)
    for (int t = 0; t < 80; ++t) {
      const float u = t / 80.f;
      pts.emplace_back(corners[s][0] + u * (corners[s + 1][0] - corners[s][0]),
                       corners[s][1] + u * (corners[s + 1][1] - corners[s][1]));
    }
  PointMatrix m(static_cast<int>(pts.size()), 2);
  for (int i = 0; i < m.rows(); ++i) m.row(i) << pts[i].first, pts[i].second;
  return m;
}

// 32 nodes 5 px apart along the square, none on a corner (each corner halfway between two nodes).
PointMatrix NodesBetweenCorners(const PointMatrix& chain) {
  PointMatrix n(32, 2);
  for (int k = 0; k < 32; ++k) n.row(k) = chain.row(5 + 10 * k);  // 2.5 px + 5 px * k along the chain
  return n;
}

double DistanceToNearestNode(const PointMatrix& nodes, float x, float y) {
  double best = 1e9;
  for (int k = 0; k < nodes.rows(); ++k) {
    best = std::min(best, std::hypot(double(nodes(k, 0) - x), double(nodes(k, 1) - y)));
  }
  return best;
}

TEST(NodeProjectionTest, NodesOffTheChainMoveToWithinTheSlack) {
  const PointMatrix chain = SquareChain();
  PointMatrix nodes = NodesBetweenCorners(chain);
  nodes(3, 1) -= 2.0f;  // 2 px outside the top edge: moved to 0.5 px
  nodes(4, 1) -= 0.3f;  // within the slack: left
  nodes(5, 1) -= 6.0f;  // beyond max_px (4): left
  const PointMatrix before = nodes;
  ProjectNodesOntoChains(chain, {0, static_cast<int>(chain.rows())}, &nodes);
  EXPECT_NEAR(nodes(3, 1), 10.0f - 0.5f, 1e-4);
  EXPECT_FLOAT_EQ(nodes(3, 0), before(3, 0));
  EXPECT_FLOAT_EQ(nodes(4, 1), before(4, 1));
  EXPECT_FLOAT_EQ(nodes(5, 1), before(5, 1));
}

TEST(NodeProjectionTest, ANodeGoesOntoEachCornerTheChordsCut) {
  // Chords between the two nodes beside a corner cut it by 2.5 / sqrt 2 = 1.77 px > corner_px.
  const PointMatrix chain = SquareChain();
  const std::vector<int> starts{0, static_cast<int>(chain.rows())};
  PointMatrix nodes = NodesBetweenCorners(chain);
  ProjectNodesOntoChains(chain, starts, &nodes);
  const float corners[4][2] = {{10, 10}, {50, 10}, {50, 50}, {10, 50}};
  for (const auto& c : corners) EXPECT_LT(DistanceToNearestNode(nodes, c[0], c[1]), 1e-4) << c[0] << "," << c[1];
  // Each move is along the contour by half a spacing at most.
  const PointMatrix start = NodesBetweenCorners(chain);
  for (int k = 0; k < nodes.rows(); ++k) EXPECT_LE((nodes.row(k) - start.row(k)).norm(), 2.5f + 1e-4f) << k;

  // With a corner threshold above the cut, the corners stay cut.
  PointMatrix kept = NodesBetweenCorners(chain);
  NodeProjectionParams lax;
  lax.corner_px = 2.0f;
  ProjectNodesOntoChains(chain, starts, &kept, lax);
  for (const auto& c : corners) EXPECT_NEAR(DistanceToNearestNode(kept, c[0], c[1]), 2.5, 1e-4);
}

}  // namespace
}  // namespace softbench::vision
