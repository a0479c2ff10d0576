#include "learning/scg_trainer.h"

#include <cmath>
#include <limits>
#include <optional>
#include <utility>

#include "common/csv.h"
#include "common/error.h"

namespace softbench::learning {

void ScgOptions::Validate() const {
  std::vector<std::string> problems;
  auto check = [&](bool ok, const std::string& what) {
    if (!ok) problems.push_back(what);
  };
  check(max_epochs >= 0, "max_epochs = " + std::to_string(max_epochs) + ", expected >= 0");
  check(std::isfinite(goal_error) && goal_error >= 0,
        "goal_error = " + FormatCsvNumber(goal_error) + ", expected >= 0");
  check(sigma > 0 && sigma <= 1e-4, "sigma = " + FormatCsvNumber(sigma) + ", expected in (0, 1e-4]");
  check(lambda > 0 && lambda <= 1e-6,
        "lambda = " + FormatCsvNumber(lambda) + ", expected in (0, 1e-6]");
  check(restart_interval >= 0,
        "restart_interval = " + std::to_string(restart_interval) + ", expected >= 0");
  check(min_gradient >= 0, "min_gradient = " + FormatCsvNumber(min_gradient) + ", expected >= 0");
  check(max_test_failures >= 0,
        "max_test_failures = " + std::to_string(max_test_failures) + ", expected >= 0");
  check(max_lambda > lambda, "max_lambda = " + FormatCsvNumber(max_lambda) + ", expected > lambda");
  if (problems.empty()) return;
  std::string message = "training options:";
  for (size_t i = 0; i < problems.size(); ++i) message += (i ? "; " : " ") + problems[i];
  throw InputError(message);
}

const char* ToString(ScgStatus status) {
  switch (status) {
    case ScgStatus::kGoalReached: return "goal_reached";
    case ScgStatus::kConverged: return "converged";
    case ScgStatus::kMaxEpochs: return "max_epochs";
    case ScgStatus::kStalled: return "stalled";
    case ScgStatus::kEarlyStopped: return "early_stopped";
    case ScgStatus::kCancelled: return "cancelled";
  }
  return "unknown";
}

namespace {

// Throws InputError on bad options or an objective that cannot be evaluated from w0.
void CheckScgInputs(const ScgObjective& objective, const Eigen::VectorXd& w0,
                    const ScgOptions& options) {
  options.Validate();
  if (!objective.value || !objective.value_and_gradient) {
    throw InputError("scaled conjugate gradient: the objective has no value functions");
  }
  if (objective.size != w0.size() || objective.size == 0) {
    throw InputError("scaled conjugate gradient: expected " + std::to_string(objective.size) +
                     " initial weights, got " + std::to_string(w0.size()));
  }
}

// The iterate and Møller's scalars, carried from one epoch to the next.
struct ScgState {
  Eigen::VectorXd w;         // weights wk, size N
  Eigen::VectorXd gradient;  // E'(wk), size N
  Eigen::VectorXd r;         // rk = −E'(wk), size N
  Eigen::VectorXd p;         // search direction pk, size N
  double error = 0;          // E(wk)
  double lambda = 0;         // scale λk
  double lambda_bar = 0;     // λ̄k
  bool success = true;       // the last step was taken, so sk must be measured again
  double delta = 0;          // δk; kept across a failed step, which only rescales it (step 3)
  // Trial points and their gradients, size N each, allocated once.
  Eigen::VectorXd gradient_sigma, gradient_new, w_trial;
};

// Early stopping keeps the weights of the lowest test error seen.
struct TestErrorTracker {
  bool enabled = false;    // the objective has a test_value
  double error = 0;        // test error at wk, NaN when disabled
  double best = 0;         // lowest test error seen
  Eigen::VectorXd best_w;  // weights of `best`, size N
  int failures = 0;        // epochs since `best` last improved
};

// What steps 5 and 6 found along pk.
struct TrialStep {
  double mu = 0;           // μk = pkᵀ rk
  double error = 0;        // E(wk + αk pk)
  double comparison = 0;   // Δk
};

// Step 1: w1, σ, λ1, λ̄1 = 0; p1 = r1 = −E'(w1); success = true.
ScgState StartScg(const ScgObjective& objective, const Eigen::VectorXd& w0,
                  const ScgOptions& options, ScgResult* result) {
  const Eigen::Index n = w0.size();
  ScgState s;
  s.w = w0;
  s.gradient.resize(n);
  s.gradient_sigma.resize(n);
  s.gradient_new.resize(n);
  s.w_trial.resize(n);
  s.error = objective.value_and_gradient(s.w, &s.gradient);
  ++result->gradient_evaluations;
  s.r = -s.gradient;
  s.p = s.r;
  s.lambda = options.lambda;
  return s;
}

TestErrorTracker StartTestTracker(const ScgObjective& objective, const Eigen::VectorXd& w) {
  TestErrorTracker t;
  t.enabled = static_cast<bool>(objective.test_value);
  t.error = t.enabled ? objective.test_value(w) : std::numeric_limits<double>::quiet_NaN();
  t.best = t.error;
  t.best_w = w;
  return t;
}

// Steps 2–4: δk, the curvature along pk, scaled by λk and made positive.
void ScaleCurvature(const ScgObjective& objective, const ScgOptions& options, double p_norm2,
                    ScgState* s, ScgResult* result) {
  // Step 2: second-order information along p by a one-sided difference of gradients,
  // sk = (E'(wk + σk pk) − E'(wk)) / σk with σk = σ/|pk|, and δk = pkᵀ sk.
  if (s->success) {
    const double sigma_k = options.sigma / std::sqrt(p_norm2);
    s->w_trial = s->w + sigma_k * s->p;
    objective.value_and_gradient(s->w_trial, &s->gradient_sigma);
    ++result->gradient_evaluations;
    s->delta = s->p.dot(s->gradient_sigma - s->gradient) / sigma_k;
  }

  // Step 3: scale δk: δk += (λk − λ̄k)|pk|².
  s->delta += (s->lambda - s->lambda_bar) * p_norm2;

  // Step 4: if δk ≤ 0 make the Hessian positive definite:
  // λ̄k = 2(λk − δk/|pk|²), δk = −δk + λk|pk|², λk = λ̄k.
  if (s->delta <= 0) {
    s->lambda_bar = 2 * (s->lambda - s->delta / p_norm2);
    s->delta = -s->delta + s->lambda * p_norm2;
    s->lambda = s->lambda_bar;
  }
}

// Steps 5–6: the step αk along pk and how well the quadratic model predicted its error.
TrialStep TryStep(const ScgObjective& objective, ScgState* s, ScgResult* result) {
  // Step 5: step size μk = pkᵀ rk, αk = μk/δk.
  TrialStep trial;
  trial.mu = s->p.dot(s->r);
  const double alpha = trial.mu / s->delta;

  // Step 6: comparison parameter Δk = 2δk[E(wk) − E(wk + αk pk)]/μk². The gradient at the trial
  // point is computed with its error: the step usually succeeds, and then step 7 needs it.
  s->w_trial = s->w + alpha * s->p;
  trial.error = objective.value_and_gradient(s->w_trial, &s->gradient_new);
  ++result->gradient_evaluations;
  trial.comparison = 2 * s->delta * (s->error - trial.error) / (trial.mu * trial.mu);
  return trial;
}

// Step 7, Δk ≥ 0: the step reduces the error; take it and choose the next direction.
void TakeStep(int k, long restart, const TrialStep& trial, ScgState* s, ScgResult* result) {
  s->w.swap(s->w_trial);
  const Eigen::VectorXd r_old = s->r;
  s->gradient.swap(s->gradient_new);
  s->r = -s->gradient;
  s->error = trial.error;
  s->lambda_bar = 0;
  s->success = true;
  ++result->successful_steps;
  if (k % restart == 0) {
    // Restart along the steepest descent direction every N iterations.
    s->p = s->r;
  } else {
    // New conjugate direction: βk = (|rk+1|² − rk+1ᵀ rk)/μk, pk+1 = rk+1 + βk pk.
    const double beta = (s->r.squaredNorm() - s->r.dot(r_old)) / trial.mu;
    s->p = s->r + beta * s->p;
  }
  // Not in Møller's listing: rounding can leave pk+1 a non-descent direction (μk+1 ≤ 0), for
  // which αk+1 would step uphill; restart then, as at every N-th iteration.
  if (s->p.dot(s->r) <= 0) s->p = s->r;
  // If Δk ≥ 0.75 reduce the scale parameter: λk = λk/4.
  if (trial.comparison >= 0.75) s->lambda *= 0.25;
}

// Step 8: if Δk < 0.25 increase the scale parameter: λk = λk + δk(1 − Δk)/|pk|².
void RaiseScaleIfPoor(double comparison, double p_norm2, ScgState* s) {
  if (comparison < 0.25 || !std::isfinite(comparison)) {
    const double increase = std::isfinite(comparison) ? s->delta * (1 - comparison) / p_norm2
                                                      : 4 * s->lambda;
    s->lambda += increase;
  }
}

// Appends epoch k to the histories and updates the best test error.
void RecordEpoch(const ScgObjective& objective, int k, const ScgState& s, TestErrorTracker* test,
                 ScgResult* result) {
  if (test->enabled && s.success) test->error = objective.test_value(s.w);
  result->train_history.push_back(s.error);
  if (test->enabled) result->test_history.push_back(test->error);
  if (test->enabled) {
    if (test->error < test->best) {
      test->best = test->error;
      test->best_w = s.w;
      result->best_test_epoch = k;
      test->failures = 0;
    } else {
      ++test->failures;
    }
  }
}

// The stopping tests after epoch k (step 9 among them), in the order they are checked.
std::optional<ScgStatus> StopAfterEpoch(int k, const ScgOptions& options,
                                        const ScgMonitor& monitor, const ScgState& s,
                                        const TestErrorTracker& test) {
  if (monitor && !monitor({k, s.error, test.error, s.lambda})) return ScgStatus::kCancelled;
  if (s.error <= options.goal_error) return ScgStatus::kGoalReached;
  // Step 9: stop at a stationary point (rk = 0, to the tolerance).
  if (s.r.norm() <= options.min_gradient) return ScgStatus::kConverged;
  if (!(s.lambda <= options.max_lambda)) return ScgStatus::kStalled;
  if (options.max_test_failures > 0 && test.failures >= options.max_test_failures) {
    return ScgStatus::kEarlyStopped;
  }
  return std::nullopt;
}

// Fills the outcome: the best-test weights when early-stopped, else the last iterate.
ScgResult FinishScg(ScgStatus status, int epochs, const ScgObjective& objective,
                    const ScgState& s, const TestErrorTracker& test, ScgResult result) {
  result.status = status;
  result.epochs = epochs;
  if (status == ScgStatus::kEarlyStopped) {
    result.weights = test.best_w;
    result.train_error = objective.value(test.best_w);
    result.test_error = test.best;
  } else {
    result.weights = s.w;
    result.train_error = s.error;
    result.test_error = test.error;
  }
  return result;
}

}  // namespace

ScgResult MinimizeScg(const ScgObjective& objective, const Eigen::VectorXd& w0,
                      const ScgOptions& options, const ScgMonitor& monitor) {
  CheckScgInputs(objective, w0, options);
  const long restart = options.restart_interval > 0 ? options.restart_interval
                                                    : static_cast<long>(w0.size());
  ScgResult result;
  result.weights = w0;
  ScgState s = StartScg(objective, w0, options, &result);
  TestErrorTracker test = StartTestTracker(objective, s.w);
  result.best_test_epoch = test.enabled ? 0 : -1;
  result.train_history.push_back(s.error);
  if (test.enabled) result.test_history.push_back(test.error);

  auto finish = [&](ScgStatus status, int epochs) {
    return FinishScg(status, epochs, objective, s, test, std::move(result));
  };
  if (!std::isfinite(s.error)) return finish(ScgStatus::kStalled, 0);
  if (s.error <= options.goal_error) return finish(ScgStatus::kGoalReached, 0);
  if (s.r.norm() <= options.min_gradient) return finish(ScgStatus::kConverged, 0);

  for (int k = 1; k <= options.max_epochs; ++k) {
    const double p_norm2 = s.p.squaredNorm();
    ScaleCurvature(objective, options, p_norm2, &s, &result);
    const TrialStep trial = TryStep(objective, &s, &result);
    if (trial.comparison >= 0 && std::isfinite(trial.error)) {
      TakeStep(k, restart, trial, &s, &result);
    } else {
      // Step 7, Δk < 0: a reduction in error is not possible: λ̄k = λk, success = false.
      s.lambda_bar = s.lambda;
      s.success = false;
    }
    RaiseScaleIfPoor(trial.comparison, p_norm2, &s);
    RecordEpoch(objective, k, s, &test, &result);
    if (const auto stop = StopAfterEpoch(k, options, monitor, s, test)) return finish(*stop, k);
  }
  return finish(ScgStatus::kMaxEpochs, options.max_epochs);
}

}  // namespace softbench::learning
