#include "vision/outline_match.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "synthetic_images.h"
#include "vision/polygon.h"

namespace softbench::vision {
namespace {

using testing::EllipseScene;

// The traced boundary of a synthetic object's mask, as the tracker's contour points are laid out.
PointMatrix Outline(const EllipseScene& s) {
  const Polygon p = ExternalContours(testing::RenderMask(s)).at(0);
  PointMatrix m(static_cast<int>(p.size()), 2);
  for (int i = 0; i < m.rows(); ++i) m.row(i) << static_cast<float>(p[i].x), static_cast<float>(p[i].y);
  return m;
}

int Area(const EllipseScene& s) { return cv::countNonZero(testing::RenderMask(s)); }

OutlineMatcher MatcherOf(const EllipseScene& s) {
  const PointMatrix ref = Outline(s);
  return OutlineMatcher(ref, 0, static_cast<int>(ref.rows()), Area(s), s.size);
}

TEST(ClosedChainLengthTest, IncludesTheClosingEdgeAndOnlyTheRowsAsked) {
  PointMatrix square(6, 2);
  square << 99, 99, 0, 0, 10, 0, 10, 10, 0, 10, 99, 99;  // rows 1..4: a 10 px square
  EXPECT_DOUBLE_EQ(ClosedChainLength(square, 1, 5), 40.0);
  EXPECT_DOUBLE_EQ(ClosedChainLength(square, 1, 2), 0.0);  // one point: no length
  EXPECT_DOUBLE_EQ(ClosedChainLength(square, 3, 3), 0.0);  // no rows
}

TEST(OutlineMatcherTest, AnOutlineMatchesItself) {
  const EllipseScene s;
  const PointMatrix chain = Outline(s);
  const OutlineMatcher m = MatcherOf(s);
  EXPECT_DOUBLE_EQ(m.Distance(chain, 0, static_cast<int>(chain.rows())), 0.0);
  EXPECT_TRUE(m.Matches(chain, 0, static_cast<int>(chain.rows()), Area(s), 1.0));
}

TEST(OutlineMatcherTest, AShiftedOutlineIsAsFarAsItWasShifted) {
  const EllipseScene s;
  EllipseScene moved = s;
  moved.centre.x += 2;
  const PointMatrix chain = Outline(moved);
  const OutlineMatcher m = MatcherOf(s);
  const double d = m.Distance(chain, 0, static_cast<int>(chain.rows()));
  EXPECT_NEAR(d, 2.0, 0.5);
  EXPECT_FALSE(m.Matches(chain, 0, static_cast<int>(chain.rows()), Area(moved), 1.0));
  EXPECT_TRUE(m.Matches(chain, 0, static_cast<int>(chain.rows()), Area(moved), 2.5));
}

TEST(OutlineMatcherTest, ASqueezedOutlineDoesNotMatch) {
  const EllipseScene s;
  const EllipseScene squeezed = testing::Squeezed(s, 0.1);
  const PointMatrix chain = Outline(squeezed);
  EXPECT_FALSE(MatcherOf(s).Matches(chain, 0, static_cast<int>(chain.rows()), Area(squeezed), 1.0));
}

TEST(OutlineMatcherTest, ASmallLoopOnTheOutlineIsNotTheSameOutline) {
  // Every point of a short stretch of the outline lies on it, but it encloses next to nothing.
  const EllipseScene s;
  const PointMatrix chain = Outline(s);
  const OutlineMatcher m = MatcherOf(s);
  EXPECT_DOUBLE_EQ(m.Distance(chain, 0, 10), 0.0);
  EXPECT_FALSE(m.Matches(chain, 0, 10, 12, 1.0));
}

TEST(OutlineMatcherTest, PointsOutsideTheImageAndAnEmptyReferenceNeverMatch) {
  const EllipseScene s;
  PointMatrix chain = Outline(s);
  chain(3, 0) = -5;
  const OutlineMatcher m = MatcherOf(s);
  EXPECT_EQ(m.Distance(chain, 0, static_cast<int>(chain.rows())), std::numeric_limits<double>::infinity());
  EXPECT_FALSE(m.Matches(chain, 0, static_cast<int>(chain.rows()), Area(s), 1.0));
  const OutlineMatcher none;
  EXPECT_TRUE(none.empty());
  EXPECT_FALSE(none.Matches(Outline(s), 0, 10, Area(s), 1.0));
}

}  // namespace
}  // namespace softbench::vision
