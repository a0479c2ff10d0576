#include "vision/neural_gas.h"

#include <cmath>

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

PointMatrix EllipsePoints(int n, double cx, double cy, double a, double b, double phase = 0) {
  PointMatrix p(n, 2);
  for (int i = 0; i < n; ++i) {
    const double t = phase + 2 * M_PI * i / n;
    p(i, 0) = static_cast<float>(cx + a * std::cos(t));
    p(i, 1) = static_cast<float>(cy + b * std::sin(t));
  }
  return p;
}

std::vector<cv::Point2d> Rows(const PointMatrix& m) {
  std::vector<cv::Point2d> v;
  for (int i = 0; i < m.rows(); ++i) v.emplace_back(m(i, 0), m(i, 1));
  return v;
}

NeuralGasParams Online() {
  NeuralGasParams p;
  p.mode = NeuralGasMode::kOnline;
  p.epsilon_initial = 0.5;
  p.epsilon_final = 0.02;
  return p;
}

class NeuralGasModeTest : public ::testing::TestWithParam<NeuralGasMode> {
 protected:
  NeuralGasParams Params() const { return GetParam() == NeuralGasMode::kOnline ? Online() : NeuralGasParams{}; }
};

TEST_P(NeuralGasModeTest, FollowsAShiftedContourFromItsPreviousNodes) {
  NeuralGas ng(EllipsePoints(40, 50, 50, 30, 30, 0.05), Params());
  ng.Fit(EllipsePoints(2000, 52, 50, 30, 30));  // the circle moved 2 px right
  const PointMatrix& w = ng.nodes();
  // Tolerance: the nodes end on the new circle to within the final step noise.
  constexpr double kOnContourPx = 0.5;
  for (int i = 0; i < w.rows(); ++i) {
    EXPECT_NEAR(std::hypot(w(i, 0) - 52, w(i, 1) - 50), 30, kOnContourPx) << "node " << i;
  }
}

TEST_P(NeuralGasModeTest, KeepsNodeIdentityUnderSqueezing) {
  // An ellipse squeezed 1% more per frame, 30 frames: node k stays near parametric angle k.
  const int n = 40;
  NeuralGas ng(EllipsePoints(n, 80, 60, 40, 40), Params());
  double a = 40, b = 40;
  for (int f = 1; f <= 30; ++f) {
    a *= 0.99;
    b = 1600 / a;
    ng.Fit(EllipsePoints(3000, 80, 60, a, b), f);
    Polygon contour;
    for (int i = 0; i < 720; ++i)
      contour.emplace_back(80 + a * std::cos(2 * M_PI * i / 720), 60 + b * std::sin(2 * M_PI * i / 720));
    EXPECT_EQ(CountOrderSwaps(Rows(ng.nodes()), contour), 0) << "frame " << f;
  }
  // Node 0 started at angle 0 (the squeezed side): it must still be on that side.
  EXPECT_GT(ng.nodes()(0, 0), 80 + 0.8 * a);
}

INSTANTIATE_TEST_SUITE_P(Modes, NeuralGasModeTest,
                         ::testing::Values(NeuralGasMode::kOnline, NeuralGasMode::kBatch));

TEST(NeuralGasTest, BatchModeDoesNotDriftWhenTheDataDoNotMove) {
  // Once settled (as the tracker settles the first frame), refits on the same data keep the nodes put:
  // no sampling noise, so no random walk along the contour. Online NG, for contrast, wanders.
  const PointMatrix data = EllipsePoints(3000, 50, 50, 25, 25);
  NeuralGas batch(EllipsePoints(30, 50, 50, 25, 25, 0.03), NeuralGasParams{});
  for (int run = 0; run < 400; ++run) batch.Fit(data, run);
  NeuralGas online(batch.nodes(), Online());
  const PointMatrix before = batch.nodes();
  for (int f = 1; f <= 50; ++f) {
    batch.Fit(data, f);
    online.Fit(data, f);
  }
  // Tolerances: the batch keeps converging by far less than a tenth of a pixel; online steps of
  // epsilon_final = 0.02 on points 5 px apart leave ~0.3 px of noise per run, accumulating.
  EXPECT_LT((batch.nodes() - before).rowwise().norm().maxCoeff(), 0.1);
  EXPECT_GT((online.nodes() - before).rowwise().norm().maxCoeff(), 0.5);
}

TEST(NeuralGasTest, OnlineModeIsDeterministicForSeedAndRun) {
  const PointMatrix start = EllipsePoints(20, 0, 0, 10, 10);
  const PointMatrix data = EllipsePoints(500, 1, 0, 10, 12);
  NeuralGas a(start, Online()), b(start, Online());
  a.Fit(data, 3);
  b.Fit(data, 3);
  EXPECT_EQ(a.nodes(), b.nodes());
  NeuralGas c(start, Online());
  c.Fit(data, 4);
  EXPECT_NE(a.nodes(), c.nodes());
}

TEST(NeuralGasTest, LargeInitialRangeStillConvergesToTheData) {
  // lambda from 10 ranks down to 0.01: the early wide neighbourhood must not leave nodes off the data.
  NeuralGasParams p = Online();
  p.lambda_initial = 10;
  p.steps_per_node = 50;
  NeuralGas ng(EllipsePoints(20, 0, 0, 5, 5), p);
  ng.Fit(EllipsePoints(1000, 0, 0, 20, 20));
  for (int i = 0; i < 20; ++i) EXPECT_NEAR(ng.nodes().row(i).norm(), 20, 1.0) << "node " << i;
}

TEST(NeuralGasTest, RejectsInvalidParametersAndDimensionMismatch) {
  NeuralGasParams p;
  p.lambda_final = 5;  // above lambda_initial
  p.epsilon_initial = 0;
  EXPECT_THAT([&] { p.Validate(); },
              ThrowsMessage<InputError>(AllOf(HasSubstr("lambda_final = 5, expected in (0, lambda_initial]"),
                                              HasSubstr("epsilon_initial = 0, expected in (0, 1]"))));
  NeuralGas ng(EllipsePoints(5, 0, 0, 1, 1), {});
  EXPECT_THAT([&] { ng.Fit(PointMatrix::Zero(10, 3)); },
              ThrowsMessage<InputError>(HasSubstr("samples of dimension 3, expected 2")));
  EXPECT_THAT([&] { ng.Fit(PointMatrix(0, 2)); }, ThrowsMessage<InputError>(HasSubstr("no input samples")));
  EXPECT_THAT([&] { NeuralGas(PointMatrix(0, 2), {}); },
              ThrowsMessage<InputError>(HasSubstr("expected at least 1 node")));
}

}  // namespace
}  // namespace softbench::vision
