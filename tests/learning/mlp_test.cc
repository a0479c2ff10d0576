#include "learning/mlp.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/error.h"
#include "common/seeded_random.h"

namespace softbench::learning {
namespace {
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// Central differences with h = 1e-6 have truncation error O(h²·E''') ≈ 1e-12 and rounding error
// O(eps·E/h) ≈ 1e-10 relative to |gradient| ~ 1e-2..1: 1e-6 relative leaves a wide margin while still
// catching any wrong term (a missing factor is O(1)).
constexpr double kGradientRelativeTolerance = 1e-6;

Eigen::MatrixXd RandomMatrix(int rows, int cols, uint64_t seed) {
  SeededRandom random(seed);
  Eigen::MatrixXd m(rows, cols);
  for (int c = 0; c < cols; ++c) {
    for (int r = 0; r < rows; ++r) m(r, c) = random.Uniform(0.0, 1.0);
  }
  return m;
}

TEST(MlpTest, GradientMatchesFiniteDifferences) {
  const MlpShape shape{6, 7, 5};
  const Eigen::MatrixXd x = RandomMatrix(6, 23, 1);
  const Eigen::MatrixXd t = RandomMatrix(5, 23, 2);
  const MlpObjective objective(shape, x, t);
  const Eigen::VectorXd w = InitialParameters(shape, 3) + 0.3 * RandomMatrix(shape.ParameterCount(), 1, 4);
  Eigen::VectorXd gradient;
  objective.ErrorAndGradient(w, &gradient);
  ASSERT_EQ(gradient.size(), shape.ParameterCount());
  const double h = 1e-6;
  for (int i = 0; i < shape.ParameterCount(); ++i) {
    Eigen::VectorXd plus = w, minus = w;
    plus[i] += h;
    minus[i] -= h;
    const double numeric = (objective.Error(plus) - objective.Error(minus)) / (2 * h);
    EXPECT_NEAR(gradient[i], numeric, kGradientRelativeTolerance * std::max(1e-3, std::abs(numeric)))
        << "weight " << i;
  }
}

TEST(MlpTest, ErrorIsMeanSquaredErrorOverSamplesAndOutputs) {
  const MlpShape shape{6, 3, 2};
  Mlp mlp(shape);  // all-zero weights output 0
  const Eigen::MatrixXd x = RandomMatrix(6, 4, 5);
  Eigen::MatrixXd t(2, 4);
  t << 1, 1, 1, 1, 0, 0, 0, 2;
  const MlpObjective objective(shape, x, t);
  EXPECT_DOUBLE_EQ(objective.Error(mlp.parameters()), (4.0 + 4.0) / 8.0);
}

TEST(MlpTest, ForwardOneEqualsBatchForward) {
  const MlpShape shape{6, 40, 110};
  Mlp mlp(shape);
  mlp.set_parameters(InitialParameters(shape, 9));
  const Eigen::MatrixXd x = RandomMatrix(6, 3, 6);
  const Eigen::MatrixXd batch = mlp.Forward(x);
  Eigen::VectorXd y, hidden;
  for (int c = 0; c < 3; ++c) {
    mlp.ForwardOne(x.col(c), &y, &hidden);
    // GEMV and GEMM may sum in different orders: agree to rounding.
    EXPECT_LT((y - batch.col(c)).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(MlpTest, InitialParametersAreSeededAndNguyenWidrowScaled) {
  const MlpShape shape{6, 40, 10};
  const Eigen::VectorXd a = InitialParameters(shape, 42);
  EXPECT_EQ(a, InitialParameters(shape, 42));
  EXPECT_NE(a, InitialParameters(shape, 43));
  Mlp mlp(shape);
  mlp.set_parameters(a);
  const double beta = 0.7 * std::pow(40.0, 1.0 / 6.0);
  for (int r = 0; r < 40; ++r) EXPECT_NEAR(mlp.w1().row(r).norm(), beta, 1e-12);
}

TEST(MlpTest, RejectsBadShapeAndWrongParameterCount) {
  EXPECT_THAT([&] { Mlp(MlpShape{6, 0, -1}); },
              ThrowsMessage<InputError>(AllOf(HasSubstr("hidden = 0, expected 1..10000"),
                                              HasSubstr("outputs = -1, expected >= 1"))));
  Mlp mlp(MlpShape{6, 2, 2});
  EXPECT_THAT([&] { mlp.set_parameters(Eigen::VectorXd::Zero(3)); },
              ThrowsMessage<InputError>(HasSubstr("expected 20 values, got 3")));
}

}  // namespace
}  // namespace softbench::learning
