#include "learning/contour_metrics.h"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/error.h"

namespace softbench::learning {
namespace {
using dataset::Point2;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

const std::vector<Point2> kSquare = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};

TEST(ContourMetricsTest, MeanPointErrorPairsNodesByIndex) {
  std::vector<Point2> shifted = kSquare;
  for (auto& p : shifted) p.x += 3;
  EXPECT_DOUBLE_EQ(MeanPointError(kSquare, shifted), 3.0);
  // The same points in another order are far apart node by node, though equal as sets.
  const std::vector<Point2> rotated = {kSquare[1], kSquare[2], kSquare[3], kSquare[0]};
  EXPECT_DOUBLE_EQ(MeanPointError(kSquare, rotated), 10.0);
  EXPECT_DOUBLE_EQ(HausdorffDistance(kSquare, rotated), 0.0);
}

TEST(ContourMetricsTest, HausdorffIsTheWorstNearestDistanceBothWays) {
  const std::vector<Point2> with_outlier = {{0, 0}, {10, 0}, {10, 10}, {0, 10}, {5, 25}};
  // (5, 25) is sqrt(5² + 15²) from its nearest vertices (0, 10) and (10, 10).
  EXPECT_DOUBLE_EQ(HausdorffDistance(kSquare, with_outlier), std::sqrt(250.0));
  EXPECT_DOUBLE_EQ(HausdorffDistance(with_outlier, kSquare), std::sqrt(250.0));
}

TEST(ContourMetricsTest, DistanceToPolygonUsesItsEdges) {
  const std::vector<Point2> on_edges = {{5, 0}, {10, 5}, {5, 11}};
  EXPECT_DOUBLE_EQ(MeanDistanceToPolygon(on_edges, kSquare), 1.0 / 3.0);
  const ContourError e = CompareToPolygon(on_edges, kSquare);
  EXPECT_DOUBLE_EQ(e.mean_px, 1.0 / 3.0);
  EXPECT_GT(e.hausdorff_px, 5.0);  // vertices of the polygon are far from the three points
}

TEST(ContourMetricsTest, RejectsContoursOfDifferentSizesOrEmpty) {
  EXPECT_THAT([&] { MeanPointError(kSquare, {{0, 0}}); },
              ThrowsMessage<InputError>(HasSubstr("expected 4 points, got 1")));
  EXPECT_THAT([&] { HausdorffDistance(kSquare, {}); },
              ThrowsMessage<InputError>(HasSubstr("the second point set is empty")));
}

}  // namespace
}  // namespace softbench::learning
