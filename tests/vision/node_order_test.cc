#include "vision/node_order.h"

#include <cmath>

#include <gtest/gtest.h>

#include "vision/metrics.h"
#include "vision/polygon.h"

namespace softbench::vision {
namespace {

Polygon Circle(double cx, double cy, double r, int n) {
  Polygon p;
  for (int i = 0; i < n; ++i) p.emplace_back(cx + r * std::cos(2 * M_PI * i / n), cy + r * std::sin(2 * M_PI * i / n));
  return p;
}

// Boundary chains of the parts (each densely sampled), as FrameSegmentation holds them.
void Chains(const std::vector<Polygon>& parts, PointMatrix* points, std::vector<int>* starts) {
  int n = 0;
  for (const Polygon& p : parts) n += static_cast<int>(p.size());
  points->resize(n, 2);
  starts->clear();
  int k = 0;
  for (const Polygon& p : parts) {
    starts->push_back(k);
    for (const cv::Point2d& q : p) (*points)(k, 0) = static_cast<float>(q.x), (*points)(k++, 1) = static_cast<float>(q.y);
  }
  starts->push_back(k);
}

std::vector<cv::Point2d> Points(const PointMatrix& nodes) {
  std::vector<cv::Point2d> out;
  for (int i = 0; i < nodes.rows(); ++i) out.emplace_back(nodes(i, 0), nodes(i, 1));
  return out;
}

PointMatrix NodesOn(const Polygon& p, int k, double phase = 0) {
  PointMatrix w(k, 4);
  for (int i = 0; i < k; ++i) {
    const cv::Point2d q = p[static_cast<int>(std::lround(p.size() * (i / double(k) + phase))) % p.size()];
    w.row(i) << static_cast<float>(q.x), static_cast<float>(q.y), 7.f, 9.f;
  }
  return w;
}

TEST(NodeOrderTest, LeavesNodesInOrderWhereTheyAre) {
  const Polygon c = Circle(50, 50, 30, 400);
  PointMatrix pts;
  std::vector<int> starts;
  Chains({c}, &pts, &starts);
  for (int dir : {1, -1}) {
    PointMatrix w = NodesOn(c, 24, 0.3);
    if (dir < 0) w = w.colwise().reverse().eval();
    const PointMatrix before = w;
    const NodeOrderResult r = EnforceNodeOrder(pts, starts, &w);
    EXPECT_EQ(r.moved, 0);
    EXPECT_EQ(r.direction, dir);
    EXPECT_EQ(w, before);  // the extra columns too
  }
}

TEST(NodeOrderTest, RepairsTwoSwappedNodesOntoTheContourBetweenTheirNeighbours) {
  const Polygon c = Circle(50, 50, 30, 400);
  PointMatrix pts;
  std::vector<int> starts;
  Chains({c}, &pts, &starts);
  PointMatrix w = NodesOn(c, 24);
  w.row(5).swap(w.row(6));
  w.row(17).swap(w.row(19));
  ASSERT_GT(CountOrderSwaps(Points(w), c), 0);
  const NodeOrderResult r = EnforceNodeOrder(pts, starts, &w);
  EXPECT_EQ(CountOrderSwaps(Points(w), c), 0);
  EXPECT_LE(r.moved, 4);
  // Re-placed nodes lie on the contour between their neighbours: within one node spacing of their
  // own places (which of two swapped nodes keeps its place is a tie).
  const PointMatrix exact = NodesOn(c, 24);
  const double spacing = 2 * M_PI * 30 / 24;
  for (int i = 0; i < 24; ++i) {
    EXPECT_LT(ProjectOntoPolygon({w(i, 0), w(i, 1)}, c).distance, 0.1) << i;
    EXPECT_LT(std::hypot(w(i, 0) - exact(i, 0), w(i, 1) - exact(i, 1)), 1.1 * spacing) << i;
  }
  EXPECT_EQ(w(5, 2), 7.f);  // other columns untouched
}

TEST(NodeOrderTest, GivesEachPartOneContiguousBlockOfNodesInOrder) {
  // Nodes on two parts, interleaved in id order (as the NG leaves them when two fingertips meet):
  // ids 0-9 on A, 10-13 on B, 14-17 on A, 18-29 on B.
  const Polygon a = Circle(30, 50, 20, 300), b = Circle(90, 50, 20, 300);
  PointMatrix pts;
  std::vector<int> starts;
  Chains({a, b}, &pts, &starts);
  PointMatrix w(30, 2);
  for (int i = 0; i < 30; ++i) {
    const bool on_a = i < 10 || (i >= 14 && i < 18);
    const Polygon& p = on_a ? a : b;
    const cv::Point2d q = p[(i * 37) % p.size()];
    w.row(i) << static_cast<float>(q.x), static_cast<float>(q.y);
  }
  const std::vector<Polygon> parts = {a, b};
  ASSERT_GT(CountOrderSwaps(Points(w), parts), 0);
  const NodeOrderResult r = EnforceNodeOrder(pts, starts, &w);
  EXPECT_EQ(r.parts, 2);
  EXPECT_EQ(CountOrderSwaps(Points(w), parts), 0);
  // Each part's nodes are one cyclic run of ids, at least 5 of them, all on the part.
  std::vector<int> part(30);
  for (int i = 0; i < 30; ++i) {
    part[i] = NearestPart({w(i, 0), w(i, 1)}, parts);
    EXPECT_LT(ProjectOntoPolygon({w(i, 0), w(i, 1)}, parts[part[i]]).distance, 0.1);
  }
  int changes = 0, on_a = 0;
  for (int i = 0; i < 30; ++i) changes += part[i] != part[(i + 1) % 30], on_a += part[i] == 0;
  EXPECT_EQ(changes, 2);
  EXPECT_GE(on_a, 5);
  EXPECT_LE(on_a, 25);
  // Their polygons in id order follow the parts.
  EXPECT_LT(Hausdorff(GroupByNearestPart(Points(w), parts), parts), 8.0);
}

TEST(NodeOrderTest, ANewPartGetsNodesSpreadRoundIt) {
  // All nodes on A; a second part B of half A's length appears: it gets at least its minimum share.
  const Polygon a = Circle(30, 50, 20, 300), b = Circle(90, 50, 10, 150);
  PointMatrix pts;
  std::vector<int> starts;
  Chains({a, b}, &pts, &starts);
  PointMatrix w = NodesOn(a, 30);
  const std::vector<Polygon> parts = {a, b};
  const NodeOrderResult r = EnforceNodeOrder(pts, starts, &w);
  EXPECT_EQ(r.parts, 2);
  EXPECT_EQ(CountOrderSwaps(Points(w), parts), 0);
  const std::vector<Polygon> groups = GroupByNearestPart(Points(w), parts);
  EXPECT_GE(groups[1].size(), 5u);  // 0.5 x its share of 10
  EXPECT_LT(DirectedHausdorff(b, groups[1]), 3.0);
}

// Closed axis-aligned rectangle outline, clockwise in image coordinates, sampled every `step` px.
Polygon Rectangle(double x0, double y0, double w, double h, double step = 0.5) {
  Polygon p;
  for (double x = x0; x < x0 + w; x += step) p.emplace_back(x, y0);
  for (double y = y0; y < y0 + h; y += step) p.emplace_back(x0 + w, y);
  for (double x = x0 + w; x > x0; x -= step) p.emplace_back(x, y0 + h);
  for (double y = y0 + h; y > y0; y -= step) p.emplace_back(x0, y);
  return p;
}

TEST(NodeOrderTest, TellsThinPartsByTheirMeanWidth) {
  PointMatrix pts;
  std::vector<int> starts;
  Chains({Rectangle(10, 10, 100, 60), Rectangle(10, 80, 100, 6), Rectangle(130, 10, 40, 40)}, &pts, &starts);
  const NodeOrderParams params;
  // Mean width 2A/L: 2*6000/320 = 37.5 px, 2*600/212 = 5.7 px (< 0.4 x 37.5), 2*1600/160 = 20 px.
  EXPECT_FALSE(IsThinPart(pts, starts, 0, params));  // the largest part never is
  EXPECT_TRUE(IsThinPart(pts, starts, 1, params));
  EXPECT_FALSE(IsThinPart(pts, starts, 2, params));
  NodeOrderParams off;
  off.thin_width_fraction = 0;
  EXPECT_FALSE(IsThinPart(pts, starts, 1, off));
}

TEST(NodeOrderTest, AThinStripGetsTheNodesNearestItOnItsCornersAndGivesThemBack) {
  // A sponge's top face (100 x 60 px) with 64 nodes in order on it; a strip of side face (100 x 6 px)
  // appears 7 px below it (the tilted tower). The strip gets 4 nodes (its outline's vertices), taken
  // from the body's bottom edge next to it; every other node stays exactly where it was.
  const Polygon body = Rectangle(10, 10, 100, 60), strip = Rectangle(10, 77, 100, 6);
  PointMatrix pts;
  std::vector<int> starts;
  Chains({body, strip}, &pts, &starts);
  const PointMatrix rest = NodesOn(body, 64, 0.01);
  PointMatrix w = rest;
  const NodeOrderResult r = EnforceNodeOrder(pts, starts, &w);
  EXPECT_EQ(r.parts, 2);
  EXPECT_EQ(r.thin_parts, 1);
  const std::vector<Polygon> parts = {body, strip};
  EXPECT_EQ(CountOrderSwaps(Points(w), parts), 0);
  std::vector<int> on_strip;
  for (int i = 0; i < 64; ++i) {
    if (NearestPart({w(i, 0), w(i, 1)}, parts) == 1) {
      on_strip.push_back(i);
      EXPECT_GT(rest(i, 1), 69.0) << "node " << i << " came from the bottom edge";  // y = 70 there
    } else {
      EXPECT_EQ(w(i, 0), rest(i, 0)) << i;
      EXPECT_EQ(w(i, 1), rest(i, 1)) << i;
    }
  }
  ASSERT_EQ(on_strip.size(), 4u);
  for (size_t k = 1; k < on_strip.size(); ++k) EXPECT_EQ(on_strip[k], on_strip[k - 1] + 1);  // one block
  // On the strip's corners: its outline is matched to a fraction of a pixel.
  const std::vector<Polygon> groups = GroupByNearestPart(Points(w), parts);
  EXPECT_LT(Hausdorff(groups[1], strip), 0.6);
  // The body's polygon follows it as well as before (the nodes 5 px apart cut its corners by up to
  // 1.8 px at rest; the 4 nodes taken leave a chord along the straight bottom edge).
  EXPECT_LT(Hausdorff(groups[0], body), Hausdorff(Points(rest), body) + 0.05);

  // The strip vanishes: its nodes go back between their neighbours, near where they were.
  Chains({body}, &pts, &starts);
  const NodeOrderResult back = EnforceNodeOrder(pts, starts, &w);
  EXPECT_EQ(back.parts, 1);
  for (int i = 0; i < 64; ++i) EXPECT_LT(std::hypot(w(i, 0) - rest(i, 0), w(i, 1) - rest(i, 1)), 0.6) << i;
}

TEST(NodeOrderTest, IsDeterministic) {
  const Polygon a = Circle(30, 50, 20, 300), b = Circle(90, 50, 20, 300);
  PointMatrix pts;
  std::vector<int> starts;
  Chains({a, b}, &pts, &starts);
  PointMatrix w1(20, 2);
  for (int i = 0; i < 20; ++i) {
    const Polygon& p = (i * 7) % 3 ? a : b;
    w1.row(i) << static_cast<float>(p[(i * 53) % 300].x), static_cast<float>(p[(i * 53) % 300].y);
  }
  PointMatrix w2 = w1;
  EnforceNodeOrder(pts, starts, &w1);
  EnforceNodeOrder(pts, starts, &w2);
  EXPECT_EQ(w1, w2);
}

}  // namespace
}  // namespace softbench::vision
