#include "geometry/mask_boundary.h"

#include <algorithm>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace softbench::geometry {
namespace {

// The rule sim/ground_truth.cc (truth/contours.csv) and dataset/truth_checks.cc used before there was
// one: the region whose outer chain encloses the largest area, the first of equals.
int LargestByAreaAlone(const std::vector<PixelChain>& chains) {
  return static_cast<int>(std::max_element(chains.begin(), chains.end(), [](const auto& a, const auto& b) {
                            return cv::contourArea(a) < cv::contourArea(b);
                          }) - chains.begin());
}

TEST(MaskBoundaryTest, RegionSizeIsAreaPlusChainPoints) {
  cv::Mat m = cv::Mat::zeros(20, 20, CV_8U);
  m(cv::Rect(2, 2, 5, 5)) = 255;  // 5x5: the chain through its 16 boundary pixel centres encloses 4x4
  const std::vector<PixelChain> chains = ExternalContourChains(m);
  ASSERT_EQ(chains.size(), 1u);
  EXPECT_EQ(chains[0].size(), 16u);
  EXPECT_DOUBLE_EQ(RegionSize(chains[0]), 16.0 + 16.0);
}

// Where the two old rules differed: a straight sliver one pixel thick encloses no area, so by area
// alone a small blob was "the largest"; by RegionSize (vision's rule, now the only one) the sliver is,
// and it does have more pixels. The shipped scenes' masks never hold two regions (docs/vision.md), so
// the choice changed no dataset byte.
TEST(MaskBoundaryTest, ASliverOutranksASmallBlobUnlikeByAreaAlone) {
  cv::Mat m = cv::Mat::zeros(30, 60, CV_8U);
  m(cv::Rect(5, 20, 40, 1)) = 255;  // 40 pixels, area 0, 78 chain points
  m(cv::Rect(50, 2, 4, 4)) = 255;   // 16 pixels, area 9, 12 chain points
  std::vector<PixelChain> traced;
  cv::findContours(m, traced, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  ASSERT_EQ(traced.size(), 2u);
  const int blob = traced[0].size() == 12u ? 0 : 1;
  EXPECT_EQ(LargestByAreaAlone(traced), blob);
  EXPECT_EQ(LargestFirst(traced).front(), 1 - blob);
  const Polygon largest = LargestContour(m);
  ASSERT_EQ(largest.size(), 78u);
  for (const cv::Point2d& p : largest) EXPECT_EQ(p.y, 20.0);
  EXPECT_EQ(LargestContourChain(m).size(), 78u);
  EXPECT_EQ(ExternalContours(m).at(1).size(), 12u);
}

TEST(MaskBoundaryTest, OnCompactRegionsBothRulesAgree) {
  cv::Mat m = cv::Mat::zeros(60, 100, CV_8U);
  m(cv::Rect(5, 5, 30, 30)) = 255;
  m(cv::Rect(50, 5, 10, 10)) = 255;
  std::vector<PixelChain> traced;
  cv::findContours(m, traced, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  EXPECT_EQ(LargestFirst(traced).front(), LargestByAreaAlone(traced));
}

TEST(MaskBoundaryTest, EqualRegionsKeepTheTracingOrder) {
  cv::Mat m = cv::Mat::zeros(20, 40, CV_8U);
  m(cv::Rect(2, 2, 6, 6)) = 255;
  m(cv::Rect(20, 10, 6, 6)) = 255;
  m(cv::Rect(30, 1, 3, 3)) = 255;
  std::vector<PixelChain> traced;
  cv::findContours(m, traced, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  ASSERT_EQ(traced.size(), 3u);
  std::vector<int> big;
  for (int i = 0; i < 3; ++i)
    if (traced[i].size() == 20u) big.push_back(i);
  ASSERT_EQ(big.size(), 2u);
  const std::vector<int> order = LargestFirst(traced);
  EXPECT_EQ(order[0], big[0]);
  EXPECT_EQ(order[1], big[1]);
  EXPECT_EQ(LargestContourChain(m), traced[big[0]]);
}

TEST(MaskBoundaryTest, ExternalContoursKeepSizeablePartsLargestFirst) {
  cv::Mat m = cv::Mat::zeros(60, 100, CV_8U);
  m(cv::Rect(50, 5, 10, 10)) = 255;  // 36 chain points + 81
  m(cv::Rect(5, 5, 30, 30)) = 255;   // largest: 116 + 841
  m(cv::Rect(80, 40, 2, 2)) = 255;   // 4 + 1
  m(cv::Rect(10, 10, 5, 5)) = 0;     // a hole is no boundary
  const std::vector<Polygon> all = ExternalContours(m);
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(all[0].size(), 116u);
  EXPECT_EQ(all[1].size(), 36u);
  EXPECT_EQ(all[2].size(), 4u);
  EXPECT_EQ(ExternalContours(m, 30, 0.05).size(), 2u);  // the 2x2 sliver is below 30
  EXPECT_EQ(ExternalContours(m, 0, 0.2).size(), 1u);    // 117 < 0.2 * 957
  EXPECT_EQ(ExternalContours(m, 1e9, 1).size(), 1u);    // the largest is always kept
  EXPECT_EQ(all[0].front(), cv::Point2d(5, 5));         // through pixel centres
}

TEST(MaskBoundaryTest, AnEmptyMaskHasNoBoundary) {
  const cv::Mat empty = cv::Mat::zeros(5, 5, CV_8U);
  EXPECT_TRUE(ExternalContourChains(empty).empty());
  EXPECT_TRUE(ExternalContours(empty).empty());
  EXPECT_TRUE(LargestContour(empty).empty());
  EXPECT_TRUE(LargestContourChain(empty).empty());
  EXPECT_TRUE(LargestFirst({}).empty());
}

}  // namespace
}  // namespace softbench::geometry
