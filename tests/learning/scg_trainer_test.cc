#include "learning/scg_trainer.h"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/error.h"
#include "learning/mlp.h"

namespace softbench::learning {
namespace {
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// E(w) = ½ (w − w*)ᵀ A (w − w*) with a fixed symmetric positive definite A.
struct Quadratic {
  Eigen::MatrixXd a;
  Eigen::VectorXd minimum;
  ScgObjective Objective() const {
    ScgObjective o;
    o.size = static_cast<int>(minimum.size());
    o.value = [this](const Eigen::VectorXd& w) {
      const Eigen::VectorXd d = w - minimum;
      return 0.5 * d.dot(a * d);
    };
    o.value_and_gradient = [this](const Eigen::VectorXd& w, Eigen::VectorXd* g) {
      const Eigen::VectorXd d = w - minimum;
      *g = a * d;
      return 0.5 * d.dot(*g);
    };
    return o;
  }
};

Quadratic MakeQuadratic(int n) {
  Quadratic q;
  Eigen::MatrixXd m(n, n);
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) m(r, c) = std::sin(1.0 + r * 7 + c * 3);
  }
  q.a = m * m.transpose() + Eigen::MatrixXd::Identity(n, n);
  q.minimum = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
  return q;
}

TEST(ScgTrainerTest, ReachesTheMinimumOfAQuadratic) {
  const Quadratic q = MakeQuadratic(10);
  ScgOptions options;
  options.max_epochs = 200;
  options.min_gradient = 1e-10;
  const ScgResult r = MinimizeScg(q.Objective(), Eigen::VectorXd::Zero(10), options);
  EXPECT_EQ(r.status, ScgStatus::kConverged);
  // Conjugate directions on a quadratic: a handful of sweeps of n = 10 steps, far fewer than 200.
  EXPECT_LT(r.epochs, 100);
  EXPECT_LT((r.weights - q.minimum).norm(), 1e-8);
}

TEST(ScgTrainerTest, ErrorNeverIncreasesAlongTheHistory) {
  const Quadratic q = MakeQuadratic(8);
  ScgOptions options;
  options.max_epochs = 30;
  const ScgResult r = MinimizeScg(q.Objective(), Eigen::VectorXd::Constant(8, 5.0), options);
  ASSERT_EQ(static_cast<int>(r.train_history.size()), r.epochs + 1);
  for (size_t k = 1; k < r.train_history.size(); ++k) {
    EXPECT_LE(r.train_history[k], r.train_history[k - 1]);  // Δk ≥ 0 steps only
  }
}

TEST(ScgTrainerTest, FitsASineWithASmallNetwork) {
  // y = ½ + ½ sin(2πx) on 40 points of [0, 1]; 8 tanh units fit it to well below 1e-5.
  const int n = 40;
  Eigen::MatrixXd x(1, n), t(1, n);
  for (int i = 0; i < n; ++i) {
    x(0, i) = i / (n - 1.0);
    t(0, i) = 0.5 + 0.5 * std::sin(2 * M_PI * x(0, i));
  }
  const MlpShape shape{1, 8, 1};
  const MlpObjective mlp(shape, x, t);
  ScgObjective o;
  o.size = shape.ParameterCount();
  o.value = [&](const Eigen::VectorXd& w) { return mlp.Error(w); };
  o.value_and_gradient = [&](const Eigen::VectorXd& w, Eigen::VectorXd* g) {
    return mlp.ErrorAndGradient(w, g);
  };
  ScgOptions options;
  options.max_epochs = 5000;
  options.goal_error = 1e-6;
  const ScgResult r = MinimizeScg(o, InitialParameters(shape, 1), options);
  EXPECT_EQ(r.status, ScgStatus::kGoalReached) << ToString(r.status) << " after " << r.epochs;
  EXPECT_LE(r.train_error, 1e-6);
}

TEST(ScgTrainerTest, StopsAtMaxEpochsAndReportsIt) {
  const Quadratic q = MakeQuadratic(50);
  ScgOptions options;
  options.max_epochs = 3;
  const ScgResult r = MinimizeScg(q.Objective(), Eigen::VectorXd::Zero(50), options);
  EXPECT_EQ(r.status, ScgStatus::kMaxEpochs);
  EXPECT_EQ(r.epochs, 3);
  EXPECT_STREQ(ToString(r.status), "max_epochs");
}

TEST(ScgTrainerTest, EarlyStoppingReturnsTheBestTestWeights) {
  // The "test error" is the distance to a point away from the training minimum: it first falls, then
  // rises as training converges, so early stopping must fire and return the best-test weights.
  const Quadratic q = MakeQuadratic(6);
  ScgObjective o = q.Objective();
  const Eigen::VectorXd elsewhere = q.minimum * 0.5;
  o.test_value = [&](const Eigen::VectorXd& w) { return (w - elsewhere).squaredNorm(); };
  ScgOptions options;
  options.max_epochs = 500;
  options.max_test_failures = 3;
  const ScgResult r = MinimizeScg(o, Eigen::VectorXd::Zero(6), options);
  ASSERT_EQ(r.status, ScgStatus::kEarlyStopped);
  ASSERT_GE(r.best_test_epoch, 0);
  EXPECT_DOUBLE_EQ(r.test_error, r.test_history[r.best_test_epoch]);
  for (double e : r.test_history) EXPECT_GE(e, r.test_error);
}

TEST(ScgTrainerTest, CallbackSeesEveryEpochAndCanCancel) {
  const Quadratic q = MakeQuadratic(20);
  ScgOptions options;
  options.max_epochs = 100;
  int calls = 0;
  const ScgResult r = MinimizeScg(q.Objective(), Eigen::VectorXd::Zero(20), options,
                                  [&](const ScgProgress& p) {
                                    ++calls;
                                    EXPECT_EQ(p.epoch, calls);
                                    return p.epoch < 5;
                                  });
  EXPECT_EQ(r.status, ScgStatus::kCancelled);
  EXPECT_EQ(calls, 5);
}

TEST(ScgTrainerTest, RejectsOptionsOutsideMollersRanges) {
  ScgOptions options;
  options.sigma = 1e-2;
  options.lambda = 0;
  options.max_epochs = -1;
  EXPECT_THAT([&] { options.Validate(); },
              ThrowsMessage<InputError>(AllOf(HasSubstr("sigma = 0.01, expected in (0, 1e-4]"),
                                              HasSubstr("lambda = 0, expected in (0, 1e-6]"),
                                              HasSubstr("max_epochs = -1, expected >= 0"))));
}

}  // namespace
}  // namespace softbench::learning
