#include "vision/chan_vese.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/error.h"
#include "synthetic_images.h"
#include "tests/common/matchers.h"
#include "vision/metrics.h"

namespace softbench::vision {
namespace {

TEST(ChanVeseTest, ShrinksFromTheBorderOntoADisc) {
  testing::EllipseScene s;
  ChanVeseSegmenter cv(ChanVeseParams{});
  cv.Segment(testing::RenderMask(s));
  EXPECT_TRUE(cv.converged());
  EXPECT_LT(CountPixelErrors(cv.Mask(), testing::RenderMask(s)).Rate(), 0.002);
  EXPECT_LT(Hausdorff(cv.Contour(), testing::ExactContour(s)), 1.0);
}

TEST(ChanVeseTest, FollowsASqueezedEllipseFromThePreviousContourInFewerIterations) {
  testing::EllipseScene s;
  ChanVeseSegmenter cv(ChanVeseParams{});
  const int first = cv.Segment(testing::RenderMask(s));
  const testing::EllipseScene t = testing::Squeezed(s, 0.1);
  const int next = cv.Segment(testing::RenderMask(t));
  EXPECT_LT(next, first / 2);
  EXPECT_LT(Hausdorff(cv.Contour(), testing::ExactContour(t)), 1.0);
}

TEST(ChanVeseTest, FindsARegionThatAppearsAwayFromTheFront) {
  // Frame 1: a 60 x 40 block. Frame 2: the same block and, 7 px below it, a 60 x 6 strip (a tilted
  // sponge's side face): beyond the narrow band, yet the level set must find it as a second region.
  cv::Mat a(120, 160, CV_8U, cv::Scalar(0));
  cv::rectangle(a, cv::Rect(50, 30, 60, 40), 255, cv::FILLED);
  cv::Mat b = a.clone();
  cv::rectangle(b, cv::Rect(50, 77, 60, 6), 255, cv::FILLED);
  ChanVeseSegmenter cv(ChanVeseParams{});
  cv.Segment(a);
  ASSERT_EQ(cv.Contours(30, 0.05).size(), 1u);
  cv.Segment(b);
  EXPECT_LT(CountPixelErrors(cv.Mask(), b).Rate(), 0.002);
  const std::vector<Polygon> parts = cv.Contours(30, 0.05);
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_LT(Hausdorff(parts, ExternalContours(b, 30, 0.05)), 1.0);
}

TEST(ChanVeseTest, ShrinksByCurvatureAloneWhenTheObjectVanishes) {
  // A uniform image leaves only the length term: the region shrinks, never grows or crashes (the
  // tracker reports such a frame as lost before running the level set).
  ChanVeseSegmenter cv(ChanVeseParams{});
  cv.Segment(testing::RenderMask(testing::EllipseScene{}));
  const int before = cv::countNonZero(cv.Mask());
  cv.Segment(cv::Mat::zeros(120, 160, CV_8U));
  EXPECT_LT(cv::countNonZero(cv.Mask()), before);
}

TEST(ChanVeseTest, RejectsAFrameOfAnotherSize) {
  ChanVeseSegmenter cv(ChanVeseParams{});
  cv.Segment(testing::RenderMask(testing::EllipseScene{}));
  EXPECT_THAT([&] { cv.Segment(cv::Mat::zeros(100, 160, CV_8U)); },
              ThrowsMessage<InputError>(HasSubstr("image is 160x100, expected 160x120")));
  ChanVeseParams p;
  p.dt = -1;
  EXPECT_THAT([&] { ChanVeseSegmenter{p}; }, ThrowsMessage<InputError>(HasSubstr("dt = -1, expected > 0")));
}

}  // namespace
}  // namespace softbench::vision
