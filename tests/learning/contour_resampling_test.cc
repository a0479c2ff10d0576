#include "learning/contour_resampling.h"

#include <algorithm>
#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/error.h"
#include "learning/model_store.h"
#include "tests/learning/synthetic_contours.h"

namespace softbench::learning {
namespace {
using dataset::Point2;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr double kPi = 3.14159265358979323846;

// An ellipse centred at (cx, cy) with semi-axes a, b, sampled at n nodes starting at parameter `phase`
// (rad): the same shape with its nodes slid along it by `phase`, as neural-gas nodes slide.
std::vector<Point2> Ellipse(double cx, double cy, double a, double b, int n, double phase) {
  std::vector<Point2> p;
  for (int i = 0; i < n; ++i) {
    const double t = phase + 2 * kPi * i / n;
    p.push_back({cx + a * std::cos(t), cy + b * std::sin(t)});
  }
  return p;
}

ContourResampling Angle(int points, int nodes, double cx, double cy) {
  ContourResampling r;
  r.mode = ResampleMode::kAngle;
  r.points = points;
  r.input_nodes = r.contour_nodes = nodes;
  r.centre_x = cx, r.centre_y = cy;
  return r;
}

TEST(ContourResamplingTest, AngleModePutsNodeMOnTheRayAtAngleM) {
  const std::vector<Point2> circle = Ellipse(160, 120, 40, 40, 200, 0.013);
  const ContourResampling r = Angle(16, 200, 160, 120);
  const std::vector<Point2> out = ResampleContour(circle, r);
  ASSERT_EQ(out.size(), 16u);
  for (int m = 0; m < 16; ++m) {
    const double theta = 2 * kPi * (m + 0.5) / 16;  // image axes: y down; half a step off the axes
    EXPECT_DOUBLE_EQ(RayAngle(m, 16), theta);
    EXPECT_NEAR(std::atan2(out[m].y - 120, out[m].x - 160), std::remainder(theta, 2 * kPi), 1e-9) << m;
    // On a chord between two nodes 1.8° apart: at most the sagitta (0.005 px) inside the circle.
    EXPECT_NEAR(std::hypot(out[m].x - 160, out[m].y - 120), 40, 0.01) << m;
  }
}

TEST(ContourResamplingTest, IsInvariantToNodeSlipWhereTheIdsStartAndTheDirection) {
  // The same ellipse, its nodes slid along it, renumbered from another start and run the other way: the
  // tracked node k is another boundary point in every frame, the resampled node m is (almost) the same.
  const ContourResampling r = Angle(32, 100, 158, 121);
  const std::vector<Point2> reference = ResampleContour(Ellipse(160, 120, 50, 30, 100, 0.0), r);
  int shift = 0;
  for (const double phase : {0.01, 0.03, 0.05}) {
    std::vector<Point2> slid = Ellipse(160, 120, 50, 30, 100, phase);
    double raw = 0;
    const std::vector<Point2> unslid = Ellipse(160, 120, 50, 30, 100, 0.0);
    for (int k = 0; k < 100; ++k) raw = std::max(raw, std::hypot(slid[k].x - unslid[k].x, slid[k].y - unslid[k].y));
    std::rotate(slid.begin(), slid.begin() + (shift += 37) % 100, slid.end());
    if (shift % 2) std::reverse(slid.begin(), slid.end());
    const std::vector<Point2> out = ResampleContour(slid, r);
    double worst = 0;
    for (int m = 0; m < 32; ++m) worst = std::max(worst, std::hypot(out[m].x - reference[m].x, out[m].y - reference[m].y));
    EXPECT_GT(raw, 0.4) << phase;     // the nodes moved by up to 2.5 px along the contour
    EXPECT_LT(worst, 0.05) << phase;  // the resampled nodes by a chord's sagitta
  }
}

TEST(ContourResamplingTest, TakesTheOuterSilhouetteWhereTheContourRunsInsideTheObject) {
  // A 60 × 20 px bar about (100, 100) cut in two by a finger across x = 95..105: the tracker's contour
  // runs round the left piece, across the finger (a join at y = 100), round the right piece and back.
  // Rays towards the finger cross the finger's edges and the join; the farthest crossing is on the
  // outer silhouette (y = 90 or 110) — or, in the finger's gap, on the join.
  std::vector<Point2> c;
  for (int x = 95; x >= 70; --x) c.push_back({double(x), 90});   // left piece, top edge, leftwards
  for (int y = 90; y <= 110; ++y) c.push_back({70, double(y)});  // left end
  for (int x = 70; x <= 95; ++x) c.push_back({double(x), 110});  // bottom edge
  for (int y = 110; y >= 100; --y) c.push_back({95, double(y)}); // finger edge up to the join
  for (int x = 105; x <= 130; ++x) c.push_back({double(x), 110});  // right piece, bottom edge
  for (int y = 110; y >= 90; --y) c.push_back({130, double(y)});
  for (int x = 130; x >= 105; --x) c.push_back({double(x), 90});
  for (int y = 90; y <= 100; ++y) c.push_back({105, double(y)});  // finger edge down to the join
  const int n = static_cast<int>(c.size());
  const std::vector<Point2> out = ResampleContour(c, Angle(24, n, 100, 100));
  int checked = 0;
  for (int m = 0; m < 24; ++m) {
    const double theta = RayAngle(m, 24), dx = std::cos(theta), dy = std::sin(theta);
    // Where the ray leaves the bar's outline [70, 130] × [90, 110].
    const double t = std::min(std::abs(dx) > 0 ? 30 / std::abs(dx) : 1e300, std::abs(dy) > 0 ? 10 / std::abs(dy) : 1e300);
    const Point2 outline{100 + t * dx, 100 + t * dy};
    if (std::abs(outline.x - 100) <= 5) continue;  // through the finger's gap: no outline there
    EXPECT_NEAR(out[m].x, outline.x, 1e-9) << m;
    EXPECT_NEAR(out[m].y, outline.y, 1e-9) << m;
    ++checked;
  }
  EXPECT_GE(checked, 12);  // 16 of the 24 rays leave through the outline
}

TEST(ContourResamplingTest, ArcModeSpacesNodesEvenlyFromRayZero) {
  // A 40 × 20 px axis-aligned rectangle about (100, 100), nodes every 1 px, in reverse order.
  std::vector<Point2> rect;
  for (int x = 80; x < 120; ++x) rect.push_back({double(x), 90});
  for (int y = 90; y < 110; ++y) rect.push_back({120, double(y)});
  for (int x = 120; x > 80; --x) rect.push_back({double(x), 110});
  for (int y = 110; y > 90; --y) rect.push_back({80, double(y)});
  std::reverse(rect.begin(), rect.end());
  ContourResampling r = Angle(12, static_cast<int>(rect.size()), 100, 100);
  r.mode = ResampleMode::kArc;
  const std::vector<Point2> out = ResampleContour(rect, r);
  ASSERT_EQ(out.size(), 12u);
  // Starts where ray 0 (15 deg below +x) crosses the right side, then runs towards +y (clockwise on
  // screen), 10 px apart along the boundary (perimeter 120 px).
  const double y0 = 100 + 20 * std::tan(kPi / 12);
  EXPECT_NEAR(out[0].x, 120, 1e-9);
  EXPECT_NEAR(out[0].y, y0, 1e-9);
  EXPECT_NEAR(out[1].x, 120 - (10 - (110 - y0)), 1e-9);  // round the corner at (120, 110)
  EXPECT_NEAR(out[1].y, 110, 1e-9);
  EXPECT_NEAR(out[2].x, out[1].x - 10, 1e-9);
  EXPECT_NEAR(out[2].y, 110, 1e-9);
  for (int m = 0; m < 12; ++m) {
    const Point2& a = out[m];
    const Point2& b = out[(m + 1) % 12];
    // Along the boundary 10 px; straight-line at most that (corners cut).
    EXPECT_LE(std::hypot(b.x - a.x, b.y - a.y), 10 + 1e-9) << m;
  }
}

TEST(ContourResamplingTest, PassesGridNodesThroughAfterTheResampledOnes) {
  std::vector<Point2> nodes = Ellipse(50, 50, 10, 10, 40, 0);
  nodes.push_back({51, 52});
  nodes.push_back({47, 49});
  ContourResampling r = Angle(8, 42, 50, 50);
  r.contour_nodes = 40;
  EXPECT_EQ(r.OutputNodeCount(), 10);
  const std::vector<Point2> out = ResampleContour(nodes, r);
  ASSERT_EQ(out.size(), 10u);
  EXPECT_EQ(out[8].x, 51);
  EXPECT_EQ(out[8].y, 52);
  EXPECT_EQ(out[9].x, 47);
  EXPECT_EQ(out[9].y, 49);
}

TEST(ContourResamplingTest, RejectsBadSettingsAndFramesOfAnotherNodeCount) {
  ContourResampling r = Angle(2, 10, 0, 0);
  r.contour_nodes = 11;
  EXPECT_THAT([&] { r.Validate("m.json"); },
              ThrowsMessage<InputError>(AllOf(HasSubstr("m.json: resampling: points = 2, expected >= 3"),
                                              HasSubstr("contour_nodes = 11, expected 3..10 (input_nodes)"))));
  EXPECT_THAT([&] { ResampleContour(Ellipse(0, 0, 5, 5, 9, 0), Angle(8, 10, 0, 0)); },
              ThrowsMessage<InputError>(HasSubstr("a frame has 9 nodes, expected 10")));
  EXPECT_EQ(ParseResampleMode("arc"), ResampleMode::kArc);
  EXPECT_THROW(ParseResampleMode("radial"), InputError);
}

TEST(ContourResamplingTest, ResamplesSamplesAndTheModelFileKeepsItBitExact) {
  const SampleSet all = testing::MakeUniformSamples(60, 12);
  const Point2 c = MeanContourCentroid(all, 12);
  ContourResampling r = Angle(10, 12, c.x, c.y);
  const SampleSet resampled = ResampleSamples(all, r);
  EXPECT_EQ(resampled.node_count, 10);
  EXPECT_EQ(resampled.outputs.rows(), 20);
  EXPECT_EQ(resampled.inputs, all.inputs);
  EXPECT_EQ(resampled.frames, all.frames);

  TrainOptions options;
  options.hidden = 4;
  options.scg.max_epochs = 3;
  options.constant_policy = ConstantVariablePolicy::kMapToHalf;  // the synthetic contour's still nodes
  ContourModel model = TrainContourModel(resampled, {}, options).model;
  model.object = "round_ball";
  model.resampling = r;
  const ContourModel back = ModelFromJson(ModelToJson(model), "m.json");
  EXPECT_EQ(back.resampling.mode, ResampleMode::kAngle);
  EXPECT_EQ(back.resampling.points, 10);
  EXPECT_EQ(back.resampling.input_nodes, 12);
  EXPECT_EQ(back.resampling.contour_nodes, 12);
  EXPECT_EQ(back.resampling.centre_x, c.x);  // hex floats: exact
  EXPECT_EQ(back.resampling.centre_y, c.y);
  // A model without the field reads as kNone (added within format version 1).
  model.resampling = {};
  EXPECT_FALSE(ModelFromJson(ModelToJson(model), "m.json").resampling.enabled());
  // A resampling that does not give node_count nodes is an error naming both.
  model.resampling = r;
  model.resampling.points = 9;
  EXPECT_THAT([&] { model.Validate("m.json"); },
              ThrowsMessage<InputError>(
                  HasSubstr("resampling gives 9 nodes (9 resampled + 0 passed through), expected node_count 10")));
}

}  // namespace
}  // namespace softbench::learning
