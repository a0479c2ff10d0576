#include "geometry/hausdorff.h"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/error.h"
#include "geometry/point_sets.h"

namespace softbench::geometry {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

const Polygon kSquare = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};

Polygon Circle(double cx, double cy, double r, int n = 360) {
  Polygon p;
  for (int i = 0; i < n; ++i) p.emplace_back(cx + r * std::cos(2 * M_PI * i / n), cy + r * std::sin(2 * M_PI * i / n));
  return p;
}

TEST(HausdorffTest, CurvesAndPointSetsAreDifferentDistances) {
  // The edge midpoints of the square lie on it as a curve, but 5 px from its nearest vertex.
  const Polygon midpoints = {{5, 0}, {10, 5}, {5, 10}, {0, 5}};
  for (const cv::Point2d& p : midpoints) EXPECT_DOUBLE_EQ(DistanceToPolygon(p, kSquare), 0.0);
  EXPECT_DOUBLE_EQ(DirectedPointSetHausdorff(midpoints, kSquare), 5.0);
  EXPECT_DOUBLE_EQ(PointSetHausdorff(midpoints, kSquare), 5.0);
  // As curves the midpoints' diamond cuts the corners: its edges' middles are 2.5 px inside the square
  // (sampled every 0.25 px: within a sample of it), the square's corners sqrt(12.5) from the diamond.
  EXPECT_NEAR(DirectedHausdorff(midpoints, kSquare), 2.5, 0.1);
  EXPECT_LE(DirectedHausdorff(midpoints, kSquare), 2.5);
  EXPECT_NEAR(DirectedHausdorff(kSquare, midpoints), std::sqrt(12.5), 1e-12);
  EXPECT_NEAR(Hausdorff(midpoints, kSquare), std::sqrt(12.5), 1e-12);
  // A finer step comes closer.
  EXPECT_NEAR(DirectedHausdorff(midpoints, kSquare, 0.01), 2.5, 0.01);
}

TEST(HausdorffTest, DirectedIsAsymmetricAndTheSymmetricIsTheLarger) {
  const Polygon small = Circle(10, 0, 1, 36), big = Circle(0, 0, 10);
  const double small_to_big = DirectedHausdorff(small, big), big_to_small = DirectedHausdorff(big, small);
  EXPECT_LT(small_to_big, 1.01);
  EXPECT_GT(big_to_small, 15);
  EXPECT_DOUBLE_EQ(Hausdorff(small, big), big_to_small);
  EXPECT_DOUBLE_EQ(Hausdorff(big, small), big_to_small);
  EXPECT_NEAR(Hausdorff(Circle(0, 0, 10), Circle(0, 0, 12)), 2.0, 0.01);
}

TEST(HausdorffTest, PointSetDistanceIsTheWorstNearestPointBothWays) {
  const std::vector<cv::Point2d> with_outlier = {{0, 0}, {10, 0}, {10, 10}, {0, 10}, {5, 25}};
  EXPECT_DOUBLE_EQ(DirectedPointSetHausdorff(kSquare, with_outlier), 0.0);
  EXPECT_DOUBLE_EQ(DirectedPointSetHausdorff(with_outlier, kSquare), std::sqrt(250.0));
  EXPECT_DOUBLE_EQ(PointSetHausdorff(kSquare, with_outlier), std::sqrt(250.0));
}

TEST(HausdorffTest, UnionsUseTheNearestPart) {
  const std::vector<Polygon> exact = {Circle(0, 0, 10), Circle(50, 0, 10)};
  const std::vector<Polygon> tracked = {Circle(0, 0, 11), Circle(50, 0, 12), Polygon{}};  // empty parts left out
  EXPECT_NEAR(Hausdorff(tracked, exact), 2.0, 1e-3);
  EXPECT_GT(Hausdorff({tracked[0]}, exact), 29.0);
  // One part each is the polygons' distance.
  EXPECT_DOUBLE_EQ(Hausdorff(std::vector<Polygon>{kSquare}, std::vector<Polygon>{Circle(5, 5, 4)}),
                   Hausdorff(kSquare, Circle(5, 5, 4)));
}

TEST(HausdorffTest, DatasetPointsGiveTheSameNumbers) {
  const Polygon a = Circle(3, 4, 7, 50), b = Circle(0, 0, 9, 70);
  EXPECT_EQ(PointSetHausdorff(ToPoints(a), ToPoints(b)), PointSetHausdorff(a, b));
  EXPECT_EQ(DirectedPointSetHausdorff(ToPoints(b), ToPoints(a)), DirectedPointSetHausdorff(b, a));
  const std::vector<double> d = DistancesToPolygon(ToPoints(a), ToPoints(b));
  ASSERT_EQ(d.size(), a.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(d[i], DistanceToPolygon(a[i], b)) << i;
}

TEST(HausdorffTest, APixelDistanceMapGivesThePointSetDistance) {
  const std::vector<cv::Point> a = {{2, 3}, {10, 4}, {7, 12}}, b = {{1, 1}, {12, 2}, {5, 9}, {14, 14}};
  std::vector<cv::Point2d> a2(a.begin(), a.end()), b2(b.begin(), b.end());
  const PixelDistanceMap to_b(b, cv::Size(16, 16));
  // Exact distances between pixel centres, in single precision.
  EXPECT_FLOAT_EQ(static_cast<float>(DirectedPointSetHausdorff(a, to_b)),
                  static_cast<float>(DirectedPointSetHausdorff(a2, b2)));
  EXPECT_FLOAT_EQ(to_b.At({5, 9}), 0.0f);
  EXPECT_FLOAT_EQ(to_b.At({8, 9}), 3.0f);
  // Points outside the map are left out, in A and in B.
  EXPECT_FALSE(to_b.Contains({16, 3}));
  EXPECT_DOUBLE_EQ(DirectedPointSetHausdorff(std::vector<cv::Point>{{5, 9}, {40, 40}}, to_b), 0.0);
  EXPECT_DOUBLE_EQ(DirectedPointSetHausdorff(std::vector<cv::Point>{}, to_b), 0.0);
  const PixelDistanceMap to_one(std::vector<cv::Point>{{0, 0}, {-5, 3}}, cv::Size(8, 8));
  EXPECT_FLOAT_EQ(to_one.At({3, 4}), 5.0f);
}

TEST(HausdorffTest, RejectsEmptyInputsNamingWhich) {
  EXPECT_THAT([] { Hausdorff(Polygon{}, kSquare); }, ThrowsMessage<InputError>(HasSubstr("empty contour")));
  EXPECT_THAT([] { Hausdorff(std::vector<Polygon>{Polygon{}}, std::vector<Polygon>{kSquare}); },
              ThrowsMessage<InputError>(HasSubstr("empty contour")));
  EXPECT_THAT([] { PointSetHausdorff(std::vector<cv::Point2d>{}, kSquare); },
              ThrowsMessage<InputError>(HasSubstr("the first point set is empty")));
  EXPECT_THAT([] { PointSetHausdorff(ToPoints(kSquare), {}); },
              ThrowsMessage<InputError>(HasSubstr("the second point set is empty")));
  EXPECT_THAT([] { DistancesToPolygon(ToPoints(kSquare), {}); },
              ThrowsMessage<InputError>(HasSubstr("empty polygon")));
}

}  // namespace
}  // namespace softbench::geometry
