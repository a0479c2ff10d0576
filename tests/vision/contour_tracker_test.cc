#include "vision/contour_tracker.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/error.h"
#include "synthetic_images.h"
#include "vision/metrics.h"

namespace softbench::vision {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using dataset::TrackStatus;
using testing::EllipseScene;

// A box's corner is cut this much less with emitted nodes on the boundary and its corners (px; measured
// 2.00 -> 1.73, EmittedNodesSitOnSharpCornersOfABox) and the markers may move this much (px).
constexpr double kCornerGainPx = 0.15;
constexpr double kCornerMarkerCostPx = 0.3;

Polygon ContourOf(const dataset::TrackFrame& f, int n) {
  Polygon p;
  for (int i = 0; i < n; ++i) p.emplace_back(f.nodes[i].x, f.nodes[i].y);
  return p;
}

// A 30-frame squeeze to `amount` and back: the paper's probing motion on a synthetic disc.
std::vector<EllipseScene> SqueezeSequence(EllipseScene base, int frames = 30, double amount = 0.25) {
  std::vector<EllipseScene> seq;
  for (int f = 0; f < frames; ++f) {
    const double phase = static_cast<double>(f) / (frames - 1);
    seq.push_back(testing::Squeezed(base, amount * std::sin(M_PI * phase)));
  }
  return seq;
}

struct RunResult {
  double max_hausdorff = 0, mean_marker = 0, first_marker = 0, last_marker = 0;
  int swaps = 0;
  int fitted = 0;
};

RunResult TrackSequence(const std::vector<EllipseScene>& seq, ContourTrackerParams p = {}) {
  ContourTracker t(p);
  RunResult r;
  dataset::TrackFrame f = t.Start(testing::RenderFrame(seq[0]));
  const int n = t.contour_node_count();
  EXPECT_GE(n, 12);
  MarkerErrorMeter markers(f.nodes, [&] {
    std::vector<int> ids(n);
    for (int i = 0; i < n; ++i) ids[i] = i;
    return ids;
  }(), testing::Markers(seq[0]));
  for (size_t i = 0; i < seq.size(); ++i) {
    if (i > 0) f = t.Next(testing::RenderFrame(seq[i]));
    EXPECT_NE(f.status, TrackStatus::kLost) << "frame " << i;
    if (f.status == TrackStatus::kLost) continue;
    r.fitted += f.status == TrackStatus::kFitted;
    const Polygon exact = testing::ExactContour(seq[i]);
    r.max_hausdorff = std::max(r.max_hausdorff, Hausdorff(ContourOf(f, n), exact));
    r.swaps += CountOrderSwaps(ContourOf(f, n), exact);
    markers.Add(f.nodes, testing::Markers(seq[i]));
  }
  r.mean_marker = markers.Mean();
  r.first_marker = markers.MeanOfFirst(5);
  r.last_marker = markers.MeanOfLast(5);
  return r;
}

TEST(ContourTrackerTest, TracksAnEllipseSqueezedByKnownAmounts) {
  for (const double amount : {0.1, 0.25}) {
    const RunResult r = TrackSequence(SqueezeSequence(EllipseScene{}, 30, amount));
    // Tolerances: nodes ~5 px apart on a 30 px disc cut the rim by < 0.2 px; pixel-level
    // segmentation adds up to ~1 px.
    EXPECT_LT(r.max_hausdorff, 1.5) << amount;
    EXPECT_EQ(r.swaps, 0) << amount;
  }
}

TEST(ContourTrackerTest, TracksARoundedBoxWithinTwoPixelsAtItsCorners) {
  // A sponge-like superellipse (exponent 8): a node chord across a corner cuts it most.
  EllipseScene s;
  s.a = 45;
  s.b = 28;
  s.exponent = 8;
  const RunResult r = TrackSequence(SqueezeSequence(s, 20, 0.15));
  EXPECT_LT(r.max_hausdorff, 2.0);
  EXPECT_EQ(r.swaps, 0);
}

TEST(ContourTrackerTest, EmittedNodesSitOnSharpCornersOfABox) {
  // A box with sharp corners (superellipse exponent 40): NG nodes ~5 px apart straddle each corner
  // and their chord cuts it by up to 5 / 2 sqrt 2 = 1.8 px; emitted on the boundary, with the nearer
  // node on the corner, they cut it by less.
  EllipseScene s;
  s.a = 45;
  s.b = 28;
  s.exponent = 40;
  s.shading = 0;
  const std::vector<EllipseScene> seq = SqueezeSequence(s, 12, 0.1);
  ContourTrackerParams off;
  off.project_nodes = false;
  const RunResult a = TrackSequence(seq, off);
  const RunResult b = TrackSequence(seq);
  EXPECT_LT(b.max_hausdorff, a.max_hausdorff - kCornerGainPx) << a.max_hausdorff << " without";
  EXPECT_EQ(b.swaps, 0);
  // Corner moves are along the contour by at most half a node spacing: markers stay as close.
  EXPECT_LT(b.mean_marker, a.mean_marker + kCornerMarkerCostPx) << b.mean_marker << " vs " << a.mean_marker;
}

TEST(ContourTrackerTest, NodesFollowMaterialMarkersUnderAModerateSqueeze) {
  // The synthetic markers sit at fixed parametric angles; NG nodes spread evenly by arc length, so
  // they part from the markers as the squeeze grows (by ~1 px at 15% on a 30 px disc) and must come
  // back at rest. Pairing on frame 0 already costs up to half the 2.6 px marker spacing.
  const RunResult r = TrackSequence(SqueezeSequence(EllipseScene{}, 30, 0.15));
  EXPECT_LT(r.mean_marker, 2.5);
  EXPECT_LT(std::fabs(r.last_marker - r.first_marker), 1.0);  // back at rest: no drift
}

TEST(ContourTrackerTest, NodesGoBackToTheirFirstFramePlacesWhenTheOutlineIsBack) {
  // A squeeze and back: the last frame is the first frame's disc again, so its nodes are the first
  // frame's exactly (drift correction); squeezed frames are fitted. Off, no frame is realigned.
  const std::vector<EllipseScene> seq = SqueezeSequence(EllipseScene{}, 30, 0.25);
  for (const double realign_px : {1.0, 0.0}) {
    ContourTrackerParams p;
    p.realign_px = realign_px;
    ContourTracker t(p);
    const dataset::TrackFrame first = t.Start(testing::RenderFrame(seq[0]));
    dataset::TrackFrame f, peak;
    for (size_t i = 1; i < seq.size(); ++i) {
      f = t.Next(testing::RenderFrame(seq[i]));
      if (i == seq.size() / 2) peak = f;
    }
    ASSERT_EQ(f.status, TrackStatus::kFitted);
    ASSERT_EQ(f.nodes.size(), first.nodes.size());
    EXPECT_NE(peak.nodes[0].y, first.nodes[0].y) << realign_px;
    if (realign_px > 0) {
      EXPECT_GE(t.times().realigned, 1);
      EXPECT_LT(t.times().realigned, static_cast<long>(seq.size()) / 4);  // only near rest
      for (size_t k = 0; k < f.nodes.size(); ++k) {
        EXPECT_EQ(f.nodes[k].x, first.nodes[k].x) << "node " << k;
        EXPECT_EQ(f.nodes[k].y, first.nodes[k].y) << "node " << k;
      }
    } else {
      EXPECT_EQ(t.times().realigned, 0);
    }
  }
}

TEST(ContourTrackerTest, ChanVeseBaselineTracksTheSameSequence) {
  ContourTrackerParams p;
  p.method = TrackMethod::kChanVese;
  ContourTracker t(p);
  const auto seq = SqueezeSequence(EllipseScene{});
  t.Start(testing::RenderFrame(seq[0]));
  for (size_t i = 1; i < seq.size(); ++i) {
    const auto f = t.Next(testing::RenderFrame(seq[i]));
    ASSERT_NE(f.status, TrackStatus::kLost);
    EXPECT_LT(Hausdorff(t.contour(), testing::ExactContour(seq[i])), 1.5) << "frame " << i;
  }
}

TEST(ContourTrackerTest, TracksARedObjectAcrossTheHueWrap) {
  EllipseScene s;
  s.colour = {35, 5, 200};  // hue just below 360 degrees
  const RunResult r = TrackSequence(SqueezeSequence(s, 12));
  EXPECT_LT(r.max_hausdorff, 1.5);
  EXPECT_EQ(r.swaps, 0);
}

TEST(ContourTrackerTest, HoldsTheNodesWhenNothingMoves) {
  ContourTracker t({});
  const cv::Mat frame = testing::RenderFrame(EllipseScene{});
  const auto first = t.Start(frame);
  const auto next = t.Next(frame.clone());
  EXPECT_EQ(next.status, TrackStatus::kHeld);
  ASSERT_EQ(next.nodes.size(), first.nodes.size());
  for (size_t i = 0; i < first.nodes.size(); ++i) {
    EXPECT_EQ(next.nodes[i].x, first.nodes[i].x);
    EXPECT_EQ(next.nodes[i].y, first.nodes[i].y);
  }
  EXPECT_EQ(t.times().held, 1);
}

TEST(ContourTrackerTest, AMovingBackgroundDoesNotMoveTheNodes) {
  EllipseScene s;
  s.texture_shift = 0;
  ContourTracker t({});
  const auto first = t.Start(testing::RenderFrame(s));
  const Polygon exact = testing::ExactContour(s);
  for (int k = 1; k <= 10; ++k) {
    s.texture_shift = 2 * k;
    const auto f = t.Next(testing::RenderFrame(s));
    EXPECT_EQ(f.status, TrackStatus::kFitted);  // motion is seen (the background moved)...
    // ...but the nodes stay on the object's contour, in order, where they were. Tolerance: batch NG
    // keeps evening out node spacing along the contour by a fraction of a pixel per frame.
    EXPECT_LT(Hausdorff(ContourOf(f, t.contour_node_count()), exact), 1.0);
    EXPECT_EQ(CountOrderSwaps(ContourOf(f, t.contour_node_count()), exact), 0);
    for (size_t i = 0; i < f.nodes.size(); ++i) {
      EXPECT_LT(std::hypot(f.nodes[i].x - first.nodes[i].x, f.nodes[i].y - first.nodes[i].y), 1.5) << "node " << i;
    }
  }
}

TEST(ContourTrackerTest, ReportsLostWithoutNodesWhenTheObjectVanishesThenResumes) {
  ContourTracker t({});
  EllipseScene s;
  const auto first = t.Start(testing::RenderFrame(s));
  const auto gone = t.Next(cv::Mat(s.size, CV_8UC3, cv::Scalar(30, 30, 30)));
  EXPECT_EQ(gone.status, TrackStatus::kLost);
  EXPECT_TRUE(gone.nodes.empty());
  // Partly hidden (a small sliver left): still lost, never made-up nodes.
  cv::Mat sliver = testing::RenderFrame(s);
  sliver(cv::Rect(0, 0, 105, 120)) = cv::Scalar(30, 30, 30);
  EXPECT_EQ(t.Next(sliver).status, TrackStatus::kLost);
  const auto back = t.Next(testing::RenderFrame(s));
  EXPECT_EQ(back.status, TrackStatus::kFitted);
  for (size_t i = 0; i < back.nodes.size(); ++i) EXPECT_NEAR(back.nodes[i].x, first.nodes[i].x, 0.5);
  EXPECT_EQ(t.times().lost, 2);
}

TEST(ContourTrackerTest, TracksGridPointsAsExtraNodes) {
  EllipseScene s;
  s.a = s.b = 40;
  s.grid = true;
  ContourTrackerParams p;
  p.segmentation.detect_grid = true;
  p.segmentation.close_ksize = 7;
  ContourTracker t(p);
  const auto f = t.Start(testing::RenderFrame(s));
  EXPECT_GT(t.node_count(), t.contour_node_count());
  const Polygon exact = testing::ExactContour(s);
  // Grid nodes lie inside; a node where a grid line meets the rim may share both (a few).
  int inside = 0;
  for (int i = t.contour_node_count(); i < t.node_count(); ++i) {
    inside += ProjectOntoPolygon({f.nodes[i].x, f.nodes[i].y}, exact).distance > 2.0;
  }
  EXPECT_GE(inside, 0.9 * (t.node_count() - t.contour_node_count()));
  // Contour nodes stay on the rim; where a grid line meets it the closing leaves a dent < 2 px.
  for (int i = 0; i < t.contour_node_count(); ++i) {
    EXPECT_LT(ProjectOntoPolygon({f.nodes[i].x, f.nodes[i].y}, exact).distance, 2.0) << "contour node " << i;
  }
}

TEST(ContourTrackerTest, RejectsInvalidParametersNamingEachField) {
  ContourTrackerParams p;
  p.motion_min_pixels = 0;
  p.ng.epochs = 0;
  p.segmentation.tolerance.v = 2;
  p.realign_px = -1;
  EXPECT_THAT([&] { ContourTracker{p}; },
              ThrowsMessage<InputError>(AllOf(HasSubstr("contour tracker parameters:"),
                                              HasSubstr("motion_min_pixels = 0, expected >= 1"),
                                              HasSubstr("epochs = 0, expected >= 1"),
                                              HasSubstr("v = 2, expected in (0, 1]"),
                                              HasSubstr("realign_px = -1, expected >= 0"))));
}

TEST(ContourTrackerTest, RejectsAFrameOfAnotherSize) {
  ContourTracker t({});
  t.Start(testing::RenderFrame(EllipseScene{}));
  EXPECT_THAT([&] { t.Next(cv::Mat(100, 160, CV_8UC3)); },
              ThrowsMessage<InputError>(HasSubstr("frame 1: 160x100 of type 16, expected 160x120")));
}

TEST(ContourTrackerTest, RejectsAFirstFrameWithoutTheObject) {
  ContourTracker t({});
  const cv::Mat blank(120, 160, CV_8UC3, cv::Scalar(30, 30, 30));
  EXPECT_THAT([&] { t.Start(blank); }, ThrowsMessage<InputError>(HasSubstr("no object colour found")));
  const HsvColor green{0.33, 0.9, 0.8};
  EXPECT_THAT([&] { t.Start(blank, &green); },
              ThrowsMessage<InputError>(HasSubstr("first frame: no object of colour H 0.330")));
}

}  // namespace
}  // namespace softbench::vision

namespace softbench::vision {
namespace {

// Resident set size of this process, bytes (Linux /proc/self/statm).
long ResidentBytes() {
  long pages = 0, resident = 0;
  if (FILE* f = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = 0;
    std::fclose(f);
  }
  return resident * 4096;
}

TEST(ContourTrackerTest, MemoryStaysFlatOver1500Frames) {
#if defined(__SANITIZE_ADDRESS__) || (defined(__has_feature) && __has_feature(address_sanitizer))
  // ASan keeps freed memory in its quarantine (up to 256 MB), so the resident size is no measure of
  // what the tracker holds; LeakSanitizer checks for leaks in that build instead.
  GTEST_SKIP() << "resident size is not meaningful under AddressSanitizer";
#endif
  // Frames are produced one at a time (as FrameSource streams them): only the tracker's own buffers
  // may stay resident, so the resident size after 1500 frames matches the one after 100.
  ContourTracker t({});
  EllipseScene base;
  t.Start(testing::RenderFrame(base));
  long after_100 = 0;
  for (int i = 1; i < 1500; ++i) {
    const auto f = t.Next(testing::RenderFrame(testing::Squeezed(base, 0.15 * std::fabs(std::sin(i * 0.05)))));
    ASSERT_NE(f.status, dataset::TrackStatus::kLost) << "frame " << i;
    if (i == 100) after_100 = ResidentBytes();
  }
  // Tolerance: allocator noise; a leak of one 160x120 frame per frame would be 86 MB.
  constexpr long kSlackBytes = 4 << 20;
  EXPECT_LT(ResidentBytes() - after_100, kSlackBytes);
}

}  // namespace
}  // namespace softbench::vision

namespace softbench::vision {
namespace {

// A grey "finger" bar across the ellipse, grown from the left by `length_px` (0 = none); its exact
// visible mask.
struct FingerFrame {
  cv::Mat bgr, mask;
};
FingerFrame WithFinger(const testing::EllipseScene& s, int length_px) {
  FingerFrame f{testing::RenderFrame(s), testing::RenderMask(s)};
  if (length_px > 0) {
    const cv::Rect bar(0, 55, length_px, 10);
    cv::rectangle(f.bgr, bar, cv::Scalar(60, 60, 60), cv::FILLED);
    f.mask(bar) = 0;
  }
  return f;
}

// Tolerance of a contour node's distance to the exact visible boundary, px: 5x5 median filtering
// rounds the corners where the finger's edges meet the rim, and the nodes around the fingertip lag
// it by up to ~3.3 px while it breaks through the last bridge of the object.
constexpr double kSplitNodeTolerancePx = 3.5;
// Node order is kept by construction (vision/node_order.h): no swaps, except on the frame where the
// exact mask still joins the two parts by a 2-px bridge that the 5x5 median has already removed
// (the tracker sees two parts, the truth one): nodes at the cut lie within 2 px of both sides of the
// bridge, so their projections onto the exact contour may come out of order there.
constexpr int kMaxSplitSwapsAtTopologyChange = 2;

TEST(ContourTrackerTest, FitsEveryPartWhileAFingerSplitsTheObject) {
  testing::EllipseScene s;
  ContourTracker t({});
  t.Start(WithFinger(s, 0).bgr);
  const int k = t.contour_node_count();
  // The finger slides in 4 px per frame until it splits the object in two, then stays.
  for (int len = 4; len <= 160; len += 4) {
    const FingerFrame f = WithFinger(s, len);
    const dataset::TrackFrame tf = t.Next(f.bgr);
    ASSERT_EQ(tf.status, dataset::TrackStatus::kFitted) << "finger " << len << " px";
    const std::vector<Polygon> exact = ExternalContours(f.mask);
    std::vector<cv::Point2d> nodes;
    for (int i = 0; i < k; ++i) nodes.emplace_back(tf.nodes[i].x, tf.nodes[i].y);
    for (const cv::Point2d& p : nodes)
      EXPECT_LT(ProjectOntoPolygon(p, exact[NearestPart(p, exact)]).distance, kSplitNodeTolerancePx)
          << "finger " << len << " px";
    const bool same_parts = static_cast<int>(exact.size()) == t.segmentation().regions;
    EXPECT_LE(CountOrderSwaps(nodes, exact), same_parts ? 0 : kMaxSplitSwapsAtTopologyChange)
        << "finger " << len << " px, " << exact.size() << " exact parts, " << t.segmentation().regions << " tracked";
    if (len >= 120) {
      EXPECT_EQ(t.segmentation().regions, 2);
      ASSERT_EQ(exact.size(), 2u);
      // Both parts hold nodes, and the tracked parts match the exact ones.
      const std::vector<Polygon> groups = GroupByNearestPart(nodes, exact);
      EXPECT_GE(groups[0].size(), 5u);
      EXPECT_GE(groups[1].size(), 5u);
      EXPECT_EQ(t.contours().size(), 2u);
      EXPECT_LT(Hausdorff(t.contours(), exact), 4.5) << "finger " << len << " px";
    }
  }
}

TEST(ContourTrackerTest, ChanVeseContoursCoverEveryPart) {
  testing::EllipseScene s;
  ContourTrackerParams p;
  p.method = TrackMethod::kChanVese;
  ContourTracker t(p);
  t.Start(WithFinger(s, 0).bgr);
  const FingerFrame f = WithFinger(s, 160);
  ASSERT_EQ(t.Next(f.bgr).status, dataset::TrackStatus::kFitted);
  ASSERT_EQ(t.contours().size(), 2u);
  EXPECT_LT(Hausdorff(t.contours(), ExternalContours(f.mask)), 2.0);
}

TEST(ContourTrackerTest, LoseSplitObjectReportsLostThenResumes) {
  testing::EllipseScene s;
  ContourTrackerParams p;
  p.lose_split_object = true;
  ContourTracker t(p);
  const auto first = t.Start(testing::RenderFrame(s));
  const auto f = t.Next(WithFinger(s, 160).bgr);
  EXPECT_EQ(f.status, dataset::TrackStatus::kLost);
  EXPECT_EQ(t.segmentation().regions, 2);
  const auto back = t.Next(testing::RenderFrame(s));
  EXPECT_EQ(back.status, dataset::TrackStatus::kFitted);
  ASSERT_EQ(back.nodes.size(), first.nodes.size());
}

}  // namespace
}  // namespace softbench::vision
