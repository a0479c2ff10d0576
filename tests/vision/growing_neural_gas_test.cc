#include "vision/growing_neural_gas.h"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/error.h"
#include "common/seeded_random.h"

namespace softbench::vision {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// Points on a circle of radius r around (cx, cy), evenly spaced.
PointMatrix Circle(int n, double cx, double cy, double r) {
  PointMatrix p(n, 2);
  for (int i = 0; i < n; ++i) {
    p(i, 0) = static_cast<float>(cx + r * std::cos(2 * M_PI * i / n));
    p(i, 1) = static_cast<float>(cy + r * std::sin(2 * M_PI * i / n));
  }
  return p;
}

TEST(GrowingNeuralGasTest, StopsAtNodeBudget) {
  GrowingNeuralGasParams p;
  p.max_nodes = 20;
  const auto r = TrainGrowingNeuralGas(Circle(500, 0, 0, 40), p);
  EXPECT_EQ(r.nodes.rows(), 20);
  EXPECT_EQ(r.stop, GngStop::kNodeBudget);
}

TEST(GrowingNeuralGasTest, StopsWhenQuantizationErrorReachesTarget) {
  GrowingNeuralGasParams p;
  p.max_nodes = 500;
  p.target_error = 4.0;  // px^2: nodes ~ 7 px apart on the circle
  const auto r = TrainGrowingNeuralGas(Circle(2000, 0, 0, 40), p);
  EXPECT_EQ(r.stop, GngStop::kTargetError);
  EXPECT_LT(r.mean_error, 4.0);
  EXPECT_LT(r.nodes.rows(), 100);
}

TEST(GrowingNeuralGasTest, NodesLieOnTheSampledCircle) {
  GrowingNeuralGasParams p;
  p.max_nodes = 30;
  p.settle_steps = 2000;
  const auto r = TrainGrowingNeuralGas(Circle(1000, 50, 50, 40), p);
  // Tolerance: a node sits on the chord between the samples it wins, 40 (1 - cos(pi/30)) = 0.2 px in,
  // plus the residual step noise of epsilon_b.
  constexpr double kOnCircleTolerancePx = 1.0;
  for (int i = 0; i < r.nodes.rows(); ++i) {
    EXPECT_NEAR(std::hypot(r.nodes(i, 0) - 50, r.nodes(i, 1) - 50), 40, kOnCircleTolerancePx) << "node " << i;
  }
}

TEST(GrowingNeuralGasTest, LearnsTheTopologyOfTwoClusters) {
  // Two separated blobs: every edge must stay inside one blob.
  SeededRandom rng(7);
  PointMatrix x(2000, 2);
  for (int i = 0; i < 2000; ++i) {
    const double ox = i % 2 ? 100 : 0;
    x(i, 0) = static_cast<float>(ox + (rng.Index(1000) / 100.0));
    x(i, 1) = static_cast<float>(rng.Index(1000) / 100.0);
  }
  GrowingNeuralGasParams p;
  p.max_nodes = 16;
  const auto r = TrainGrowingNeuralGas(x, p);
  int left = 0;
  for (int i = 0; i < r.nodes.rows(); ++i) left += r.nodes(i, 0) < 50;
  EXPECT_GE(left, 4);
  EXPECT_GE(r.nodes.rows() - left, 4);
  for (const auto& [i, j] : r.edges) EXPECT_EQ(r.nodes(i, 0) < 50, r.nodes(j, 0) < 50) << i << "-" << j;
}

TEST(GrowingNeuralGasTest, WorksInFiveDimensions) {
  PointMatrix x(1000, 5);
  for (int i = 0; i < 1000; ++i)
    for (int k = 0; k < 5; ++k) x(i, k) = static_cast<float>((i % 2) * 1.0 + 0.01 * ((i * (k + 3)) % 7));
  GrowingNeuralGasParams p;
  p.max_nodes = 6;
  const auto r = TrainGrowingNeuralGas(x, p);
  EXPECT_EQ(r.nodes.cols(), 5);
  int high = 0;
  for (int i = 0; i < r.nodes.rows(); ++i) high += r.nodes(i, 0) > 0.5f;
  EXPECT_GT(high, 0);
  EXPECT_LT(high, r.nodes.rows());
}

TEST(GrowingNeuralGasTest, IsDeterministicForASeed) {
  GrowingNeuralGasParams p;
  p.max_nodes = 15;
  const PointMatrix x = Circle(300, 0, 0, 10);
  const auto a = TrainGrowingNeuralGas(x, p);
  const auto b = TrainGrowingNeuralGas(x, p);
  EXPECT_EQ(a.nodes, b.nodes);
  EXPECT_EQ(a.edges, b.edges);
  p.seed = 2;
  const auto c = TrainGrowingNeuralGas(x, p);
  EXPECT_NE(a.nodes, c.nodes);
}

TEST(GrowingNeuralGasTest, RejectsInvalidParametersListingEach) {
  GrowingNeuralGasParams p;
  p.max_nodes = 1;
  p.epsilon_b = 2;
  EXPECT_THAT([&] { p.Validate(); },
              ThrowsMessage<InputError>(AllOf(HasSubstr("max_nodes = 1, expected >= 2"),
                                              HasSubstr("epsilon_b = 2, expected in (0, 1]"))));
}

TEST(GrowingNeuralGasTest, RejectsTooFewOrNonFiniteSamples) {
  GrowingNeuralGasParams p;
  PointMatrix one(1, 2);
  one << 1, 2;
  EXPECT_THAT([&] { TrainGrowingNeuralGas(one, p); },
              ThrowsMessage<InputError>(HasSubstr("1 samples of dimension 2, expected at least 2")));
  PointMatrix bad(2, 2);
  bad << 1, 2, NAN, 0;
  EXPECT_THAT([&] { TrainGrowingNeuralGas(bad, p); },
              ThrowsMessage<InputError>(HasSubstr("NaN or infinity")));
}

}  // namespace
}  // namespace softbench::vision
