#include "geometry/polygon.h"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/error.h"

namespace softbench::geometry {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

const Polygon kSquare = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};  // closed: (0, 10) joins (0, 0)

TEST(PolygonTest, ProjectsOntoTheNearestEdgeWithItsArcLength) {
  const PolygonProjection q = ProjectOntoPolygon({12, 4}, kSquare);
  EXPECT_DOUBLE_EQ(q.distance, 2.0);
  EXPECT_DOUBLE_EQ(q.point.x, 10.0);
  EXPECT_DOUBLE_EQ(q.point.y, 4.0);
  EXPECT_DOUBLE_EQ(q.arc, 14.0);  // 10 along the first edge, 4 along the second
  // The closing edge (0, 10) -> (0, 0) counts too.
  const PolygonProjection c = ProjectOntoPolygon({-3, 5}, kSquare);
  EXPECT_DOUBLE_EQ(c.distance, 3.0);
  EXPECT_DOUBLE_EQ(c.arc, 35.0);
  EXPECT_DOUBLE_EQ(DistanceToPolygon({-3, 5}, kSquare), 3.0);
}

TEST(PolygonTest, DistanceIsToEdgesNotOnlyVertices) {
  // The middle of an edge is 5 px from every vertex but on the polygon.
  EXPECT_DOUBLE_EQ(DistanceToPolygon({5, 0}, kSquare), 0.0);
  EXPECT_DOUBLE_EQ(DistanceToPolygon({5, 5}, kSquare), 5.0);  // inside: distance to the boundary
}

TEST(PolygonTest, ATieGoesToTheEarliestEdge) {
  // (15, -5) is 5·sqrt(2) from the corner (10, 0), the end of edge 0 and the start of edge 1.
  const PolygonProjection q = ProjectOntoPolygon({15, -5}, kSquare);
  EXPECT_DOUBLE_EQ(q.distance, std::hypot(5.0, 5.0));
  EXPECT_DOUBLE_EQ(q.arc, 10.0);
}

TEST(PolygonTest, OneVertexIsAPoint) {
  EXPECT_DOUBLE_EQ(DistanceToPolygon({3, 4}, Polygon{{0, 0}}), 5.0);
  EXPECT_DOUBLE_EQ(Perimeter(Polygon{{0, 0}}), 0.0);
}

TEST(PolygonTest, PerimeterIncludesTheClosingEdge) { EXPECT_DOUBLE_EQ(Perimeter(kSquare), 40.0); }

TEST(PolygonTest, DensifyKeepsVerticesAndCutsEdgesEvenly) {
  const Polygon d = Densify(kSquare, 3.0);  // each 10-px edge in ceil(10/3) = 4 pieces of 2.5 px
  ASSERT_EQ(d.size(), 16u);
  EXPECT_EQ(d[0], cv::Point2d(0, 0));
  EXPECT_EQ(d[1], cv::Point2d(2.5, 0));
  EXPECT_EQ(d[4], cv::Point2d(10, 0));
  for (size_t i = 0; i < d.size(); ++i) {
    const cv::Point2d s = d[(i + 1) % d.size()] - d[i];
    EXPECT_DOUBLE_EQ(std::hypot(s.x, s.y), 2.5) << i;
  }
  EXPECT_EQ(Densify(kSquare, 100).size(), 4u);  // at least one piece per edge
}

TEST(PolygonTest, ConvertsToAndFromDatasetPoints) {
  const std::vector<Point2> points = ToPoints(kSquare);
  ASSERT_EQ(points.size(), 4u);
  EXPECT_DOUBLE_EQ(points[2].x, 10.0);
  EXPECT_DOUBLE_EQ(points[2].y, 10.0);
  EXPECT_EQ(ToPolygon(points), kSquare);
}

TEST(PolygonTest, RejectsAnEmptyPolygon) {
  EXPECT_THAT([] { ProjectOntoPolygon({0, 0}, Polygon{}); },
              ThrowsMessage<InputError>(HasSubstr("empty polygon")));
  EXPECT_THAT([] { DistanceToPolygon({0, 0}, Polygon{}); },
              ThrowsMessage<InputError>(HasSubstr("empty polygon")));
}

}  // namespace
}  // namespace softbench::geometry
