#include "vision/color_segmentation.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/error.h"
#include "synthetic_images.h"
#include "vision/hsv_threshold.h"
#include "vision/metrics.h"

namespace softbench::vision {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using testing::EllipseScene;

// Segments a frame at the colour learnt from it; returns E (eq. 1) against the exact mask.
double SegmentationError(const EllipseScene& s, const ColorSegmentationParams& p = {}) {
  const cv::Mat frame = testing::RenderFrame(s);
  const ObjectColorModel model = LearnObjectColor(frame, p);
  ColorSegmenter seg(model.color, p);
  FrameSegmentation out;
  seg.Segment(frame, &out);
  return CountPixelErrors(out.mask, testing::RenderMask(s)).Rate();
}

// The rim's anti-aliased pixels can fall on either side: at most about one pixel per rim pixel.
double RimBound(const EllipseScene& s) {
  return 2 * M_PI * std::max(s.a, s.b) / (s.size.area());
}

TEST(ColorSegmentationTest, LearnsTheColourOfADiscOnADarkBackground) {
  EllipseScene s;
  s.colour = {200, 80, 40};  // BGR: a blue
  const ObjectColorModel m = LearnObjectColor(testing::RenderFrame(s), {});
  const HsvColor truth = MeanHsvOfPixels(testing::RenderFrame(s), testing::RenderMask(s));
  EXPECT_EQ(m.rule, SplitRule::kChroma);
  EXPECT_LT(HueDistance(m.color.h, truth.h), 0.02);
  EXPECT_NEAR(m.color.s, truth.s, 0.1);
  EXPECT_NEAR(m.color.v, truth.v, 0.15);
  int objects = 0;
  for (bool b : m.is_object) objects += b;
  EXPECT_GT(objects, 0);
  EXPECT_LT(objects, static_cast<int>(m.is_object.size()));
}

TEST(ColorSegmentationTest, SegmentsADiscWithinTheRimPixels) {
  EllipseScene s;
  EXPECT_LT(SegmentationError(s), RimBound(s));
}

TEST(ColorSegmentationTest, SegmentsARedObjectAcrossTheHueWrap) {
  // Pixels of hue 350..10 degrees: a mean taken on [0, 1) without wrapping would be cyan-ish.
  EllipseScene s;
  s.colour = {30, 10, 220};  // BGR: red with a slight magenta side
  cv::Mat frame = testing::RenderFrame(s);
  // Shift the right half's hue to the orange side of red.
  for (int y = 0; y < frame.rows; ++y)
    for (int x = 80; x < frame.cols; ++x) {
      cv::Vec3b& p = frame.at<cv::Vec3b>(y, x);
      if (p[2] > 100) p = cv::Vec3b(10, 40, p[2]);
    }
  const ObjectColorModel m = LearnObjectColor(frame, {});
  EXPECT_LT(HueDistance(m.color.h, 0.0), 0.03) << ToString(m.color);
  ColorSegmenter seg(m.color, {});
  FrameSegmentation out;
  seg.Segment(frame, &out);
  EXPECT_LT(CountPixelErrors(out.mask, testing::RenderMask(s)).Rate(), RimBound(s));
}

TEST(ColorSegmentationTest, FindsADarkSaturatedObjectOnABrightNeutralBackground) {
  // The paper's "background darker" assumption fails here: the swap must happen.
  EllipseScene s;
  s.colour = {120, 40, 20};         // dark blue
  s.background = {200, 200, 200};   // light grey
  EXPECT_LT(SegmentationError(s), RimBound(s));
}

TEST(ColorSegmentationTest, UsesOnlyTheRegionOfInterest) {
  EllipseScene s;
  cv::Mat frame = testing::RenderFrame(s);
  cv::rectangle(frame, {0, 0, 30, 30}, cv::Scalar(0, 255, 0), cv::FILLED);  // a green distractor
  ColorSegmentationParams p;
  p.roi = {40, 20, 80, 80};
  const ObjectColorModel m = LearnObjectColor(frame, p);
  const HsvColor truth = MeanHsvOfPixels(testing::RenderFrame(s), testing::RenderMask(s));
  EXPECT_LT(HueDistance(m.color.h, truth.h), 0.02);
}

TEST(ColorSegmentationTest, GridClosingBridgesBlackLinesButNotTheTableBesideADarkSliver) {
  // A green top face (V 0.62) crossed by a black line, and 3 px of grey table (S 0, V 0.17) away a
  // 4-px strip of its dark side face (same hue and saturation, V 0.16): the closing that bridges grid
  // lines must close the black line but not join the strip to the face across the table.
  cv::Mat frame(100, 120, CV_8UC3, cv::Scalar(43, 43, 43));
  cv::Mat face(frame.size(), CV_8UC1, cv::Scalar(0));
  cv::rectangle(face, cv::Rect(20, 20, 61, 41), 255, cv::FILLED);
  frame.setTo(cv::Scalar(40, 158, 37), face);
  const HsvColor color = MeanHsvOfPixels(frame, face);
  cv::rectangle(frame, cv::Rect(50, 20, 2, 41), cv::Scalar(0, 0, 0), cv::FILLED);
  cv::rectangle(frame, cv::Rect(84, 20, 4, 41), cv::Scalar(10, 40, 9), cv::FILLED);
  ColorSegmentationParams p;
  p.close_ksize = 7;
  ColorSegmenter seg(color, p);
  FrameSegmentation out;
  seg.Segment(frame, &out);
  EXPECT_EQ(out.mask.at<uchar>(40, 50), 255);  // the black line is bridged
  EXPECT_EQ(out.mask.at<uchar>(40, 51), 255);
  for (int x = 81; x <= 83; ++x) EXPECT_EQ(out.mask.at<uchar>(40, x), 0) << x;  // the table stays table
  EXPECT_EQ(out.mask.at<uchar>(40, 85), 255);  // the strip is object (shaded face)
}

TEST(ColorSegmentationTest, MergesGridLinesIntoTheObjectAndReturnsThemAsGridPoints) {
  EllipseScene s;
  s.grid = true;
  s.a = s.b = 40;
  ColorSegmentationParams p;
  p.detect_grid = true;
  p.close_ksize = 5;
  const cv::Mat frame = testing::RenderFrame(s);
  const ObjectColorModel m = LearnObjectColor(frame, p);
  ColorSegmenter seg(m.color, p);
  FrameSegmentation out;
  seg.Segment(frame, &out);
  EXPECT_LT(CountPixelErrors(out.mask, testing::RenderMask(s)).Rate(), 2 * RimBound(s));
  ASSERT_GT(out.grid_points.rows(), 100);
  for (int i = 0; i < out.grid_points.rows(); ++i) {
    const int gx = static_cast<int>(out.grid_points(i, 0) - s.centre.x + 600) % 12;
    const int gy = static_cast<int>(out.grid_points(i, 1) - s.centre.y + 600) % 12;
    EXPECT_TRUE(gx < 3 || gy < 3 || gx == 11 || gy == 11) << out.grid_points.row(i);
  }
}

TEST(ColorSegmentationTest, GridPointsAreTheLinesOnAShadedFaceNotTheFace) {
  // A lit green top face (V 0.62) and, below it, its dark front face (same hue and saturation, V 0.19,
  // the squeezed sponge's band), each crossed by a printed line darkened to a fifth of its face. An
  // absolute "black" threshold took the whole dark face for ink; the lines alone are ink.
  cv::Mat frame(100, 120, CV_8UC3, cv::Scalar(43, 43, 43));
  cv::rectangle(frame, cv::Rect(20, 20, 81, 41), cv::Scalar(40, 158, 37), cv::FILLED);
  cv::rectangle(frame, cv::Rect(20, 61, 81, 14), cv::Scalar(12, 48, 11), cv::FILLED);
  cv::Mat face(frame.size(), CV_8UC1, cv::Scalar(0));
  cv::rectangle(face, cv::Rect(20, 20, 81, 41), 255, cv::FILLED);
  const HsvColor color = MeanHsvOfPixels(frame, face);
  cv::rectangle(frame, cv::Rect(60, 20, 2, 41), cv::Scalar(8, 32, 7), cv::FILLED);  // line on the lit face
  cv::rectangle(frame, cv::Rect(60, 61, 2, 14), cv::Scalar(2, 10, 2), cv::FILLED);  // line on the dark face
  ColorSegmentationParams p;
  p.detect_grid = true;
  p.grid_margin_px = 2;
  ColorSegmenter seg(color, p);
  FrameSegmentation out;
  seg.Segment(frame, &out);
  ASSERT_EQ(out.mask.at<uchar>(68, 40), 255);  // the dark face is object (shaded-face rule)
  int on_lines = 0, on_dark_face = 0;
  bool line_on_dark_face = false;
  for (int i = 0; i < out.grid_points.rows(); ++i) {
    const int x = static_cast<int>(out.grid_points(i, 0)), y = static_cast<int>(out.grid_points(i, 1));
    if (x == 60 || x == 61) {
      ++on_lines;
      line_on_dark_face |= x == 60 && y >= 63;
    } else {
      EXPECT_LT(y, 61) << "grid point on the dark face at " << x << "," << y;
      on_dark_face += y >= 61;
    }
  }
  EXPECT_GT(on_lines, 40);
  EXPECT_EQ(on_dark_face, 0);
  EXPECT_TRUE(line_on_dark_face);
}

TEST(ColorSegmentationTest, ContourPointsLieOnTheExactContour) {
  EllipseScene s = testing::Squeezed(EllipseScene{}, 0.2);
  const cv::Mat frame = testing::RenderFrame(s);
  const ObjectColorModel m = LearnObjectColor(frame, {});
  ColorSegmenter seg(m.color, {});
  FrameSegmentation out;
  seg.Segment(frame, &out);
  const Polygon exact = testing::ExactContour(s);
  ASSERT_GT(out.contour_points.rows(), 100);
  // Sobel (3x3) marks the pixels on both sides of the rim, diagonal neighbours included: each
  // within sqrt(2) px plus half a pixel of it.
  constexpr double kSobelBandPx = 1.92;
  for (int i = 0; i < out.contour_points.rows(); ++i) {
    EXPECT_LT(ProjectOntoPolygon({out.contour_points(i, 0), out.contour_points(i, 1)}, exact).distance, kSobelBandPx);
  }
}

TEST(ColorSegmentationTest, KeepsABoxsCornersThroughTheMedianButNotASpeckBesideIt) {
  // A green box on a dark table, and a 2 x 2 px speck of its colour 2 px off its right edge.
  cv::Mat frame(120, 160, CV_8UC3, cv::Scalar(30, 30, 30));
  const cv::Rect box(40, 30, 80, 50);
  frame(box).setTo(cv::Scalar(50, 170, 40));
  frame(cv::Rect(box.br().x + 2, 50, 2, 2)).setTo(cv::Scalar(50, 170, 40));
  const ObjectColorModel m = LearnObjectColor(frame, {});
  cv::Mat exact = cv::Mat::zeros(frame.size(), CV_8UC1);
  exact(box).setTo(255);
  for (int restore : {0, 1}) {
    ColorSegmentationParams p;
    p.restore_px = restore;
    ColorSegmenter seg(m.color, p);
    FrameSegmentation out;
    seg.Segment(frame, &out);
    const PixelErrorCounts e = CountPixelErrors(out.mask, exact);
    SCOPED_TRACE("restore_px " + std::to_string(restore));
    // The 5 x 5 median takes each corner pixel and its two edge neighbours (fewer than 13 of their 25
    // window pixels inside), and the speck (4 of 25).
    EXPECT_EQ(e.background_wrong, 0);
    EXPECT_EQ(e.object_wrong, restore == 0 ? 4 * 3 : 0);
  }
}

TEST(ColorSegmentationTest, GivesEachPartOfASplitObjectItsOwnContourChain) {
  const EllipseScene s;
  cv::Mat frame = testing::RenderFrame(s);
  const ObjectColorModel m = LearnObjectColor(frame, {});
  cv::rectangle(frame, {0, 55, 160, 10}, cv::Scalar(60, 60, 60), cv::FILLED);  // a finger across
  ColorSegmenter seg(m.color, {});
  FrameSegmentation out;
  seg.Segment(frame, &out);
  EXPECT_EQ(out.regions, 2);
  ASSERT_EQ(out.part_starts.size(), 3u);
  EXPECT_EQ(out.part_starts.front(), 0);
  EXPECT_EQ(out.part_starts.back(), out.contour_points.rows());
  // Part 0's chain lies above the finger (or below), part 1's on the other side; each chain closes.
  for (int p = 0; p < 2; ++p) {
    const int a = out.part_starts[p], b = out.part_starts[p + 1];
    ASSERT_GT(b - a, 50);
    const bool above = out.contour_points(a, 1) < 60;
    for (int i = a; i < b; ++i) EXPECT_EQ(out.contour_points(i, 1) < 60, above) << "part " << p << " point " << i;
    EXPECT_LT(std::hypot(out.contour_points(b - 1, 0) - out.contour_points(a, 0),
                         out.contour_points(b - 1, 1) - out.contour_points(a, 1)), 1.5);
  }
}

TEST(ColorSegmentationTest, ReportsNoObjectColourOnAUniformFrame) {
  const cv::Mat grey(60, 80, CV_8UC3, cv::Scalar(90, 90, 90));
  EXPECT_THAT([&] { LearnObjectColor(grey, {}); },
              ThrowsMessage<InputError>(HasSubstr("first frame: no object colour found")));
}

TEST(ColorSegmentationTest, ReportsAnObjectNotFoundInAFrame) {
  EllipseScene s;
  const ObjectColorModel m = LearnObjectColor(testing::RenderFrame(s), {});
  ColorSegmenter seg(m.color, {});
  FrameSegmentation out;
  seg.Segment(cv::Mat(120, 160, CV_8UC3, cv::Scalar(30, 30, 30)), &out);
  EXPECT_FALSE(out.found);
  EXPECT_EQ(out.area_px, 0);
  EXPECT_EQ(out.contour_points.rows(), 0);
}

TEST(ColorSegmentationTest, RejectsBadInputWithMessages) {
  ColorSegmentationParams p;
  p.roi = {100, 100, 200, 200};
  EXPECT_THAT([&] { LearnObjectColor(cv::Mat(120, 160, CV_8UC3, cv::Scalar(0)), p); },
              ThrowsMessage<InputError>(HasSubstr("is not inside the 160x120 frame")));
  EXPECT_THAT([&] { LearnObjectColor(cv::Mat(), {}); },
              ThrowsMessage<InputError>(HasSubstr("expected a non-empty 8-bit 3-channel")));
  ColorSegmentationParams q;
  q.median_ksize = 4;
  q.restore_px = -1;
  q.tolerance.h = 0.7;
  EXPECT_THAT([&] { q.Validate(); },
              ThrowsMessage<InputError>(AllOf(HasSubstr("median_ksize = 4, expected an odd number >= 1"),
                                              HasSubstr("restore_px = -1, expected >= 0"),
                                              HasSubstr("h = 0.7, expected in (0, 0.5]"))));
}

TEST(ColorSegmentationTest, BeatsClassicalHsvUnderShadingAndALightingDrift) {
  // O_c from the GNG is the mean over the whole object, shaded rim included; the classical colour
  // comes from a rectangle at the bright centre. Same tolerance, filters and merging for both; the
  // light varies by +-20% over the sequence.
  for (const cv::Vec3b& colour : {cv::Vec3b(40, 60, 220), cv::Vec3b(40, 200, 60), cv::Vec3b(200, 90, 20)}) {
    EllipseScene s;
    s.size = {320, 240};
    s.centre = {160, 120};
    s.a = 70;
    s.b = 55;
    s.shading = 0.45;
    s.colour = colour;
    const cv::Mat first = testing::RenderFrame(s);
    const ColorSegmenter proposed(LearnObjectColor(first, {}).color, {});
    const ColorSegmenter classical = MakeHsvThresholdSegmenter(first, RectangleInsideMask(testing::RenderMask(s)), {});
    PixelErrorMeter e_proposed, e_classical;
    FrameSegmentation out;
    for (int i = 0; i < 12; ++i) {
      EllipseScene t = s;
      t.light = 1.0 + 0.2 * std::sin(i * 0.5);
      const cv::Mat frame = testing::RenderFrame(t), truth = testing::RenderMask(t);
      proposed.Segment(frame, &out);
      e_proposed.Add(CountPixelErrors(out.mask, truth));
      classical.Segment(frame, &out);
      e_classical.Add(CountPixelErrors(out.mask, truth));
    }
    EXPECT_LT(e_proposed.E(), 0.002) << colour;
    EXPECT_LT(e_proposed.E(), e_classical.E()) << colour;
  }
}

TEST(HsvThresholdTest, BaselineUsesTheRectanglesMeanColour) {
  EllipseScene s;
  const cv::Mat frame = testing::RenderFrame(s);
  const cv::Rect r = RectangleInsideMask(testing::RenderMask(s));
  EXPECT_GT(r.area(), 25);
  EXPECT_EQ(cv::countNonZero(testing::RenderMask(s)(r)), r.area());
  const HsvColor c = MeanColorInRectangle(frame, r);
  const HsvColor truth = MeanHsvOfPixels(frame(r).clone());
  EXPECT_NEAR(c.v, truth.v, 1e-9);
  ColorSegmenter seg = MakeHsvThresholdSegmenter(frame, r, {});
  FrameSegmentation out;
  seg.Segment(frame, &out);
  EXPECT_LT(CountPixelErrors(out.mask, testing::RenderMask(s)).Rate(), 0.05);
}

TEST(HsvThresholdTest, RejectsARectangleOutsideTheFrame) {
  EXPECT_THAT([&] { MeanColorInRectangle(cv::Mat(120, 160, CV_8UC3), {150, 10, 50, 50}); },
              ThrowsMessage<InputError>(HasSubstr("HSV rectangle 150,10 50x50 is not")));
}

}  // namespace
}  // namespace softbench::vision
