#include "learning/mlp.h"

#include <cmath>

#include "common/error.h"
#include "common/seeded_random.h"

namespace softbench::learning {

namespace {

// Offsets of the four blocks in the flat parameter vector.
struct Layout {
  Eigen::Index w1, b1, w2, b2, end;
  explicit Layout(const MlpShape& s)
      : w1(0),
        b1(w1 + Eigen::Index{s.hidden} * s.inputs),
        w2(b1 + s.hidden),
        b2(w2 + Eigen::Index{s.outputs} * s.hidden),
        end(b2 + s.outputs) {}
};

// tanh(a) = 1 − 2/(exp(2a) + 1), in place. Eigen vectorises exp for doubles but not tanh, and the
// hidden layer's N·H tanh were a third of a gradient evaluation; this form is 3× faster with an
// absolute error of a few ulp of 1. |a| is clamped at 20, where tanh is 1 to double precision.
template <typename Derived>
void TanhInPlace(Eigen::DenseBase<Derived>& a) {
  constexpr double kSaturation = 20.0;
  a.derived().array() =
      1.0 - 2.0 / ((2.0 * a.derived().array().min(kSaturation).max(-kSaturation)).exp() + 1.0);
}

}  // namespace

void MlpShape::Validate(const std::string& source) const {
  std::vector<std::string> problems;
  if (inputs < 1) problems.push_back("inputs = " + std::to_string(inputs) + ", expected >= 1");
  if (hidden < 1 || hidden > 10000) {
    problems.push_back("hidden = " + std::to_string(hidden) + ", expected 1..10000");
  }
  if (outputs < 1) problems.push_back("outputs = " + std::to_string(outputs) + ", expected >= 1");
  if (problems.empty()) return;
  std::string message = source + ":";
  for (size_t i = 0; i < problems.size(); ++i) message += (i ? "; " : " ") + problems[i];
  throw InputError(message);
}

Mlp::Mlp(const MlpShape& shape) : shape_(shape) {
  shape_.Validate("network shape");
  parameters_ = Eigen::VectorXd::Zero(shape_.ParameterCount());
}

void Mlp::set_parameters(const Eigen::VectorXd& parameters) {
  if (parameters.size() != shape_.ParameterCount()) {
    throw InputError("network parameters: expected " + std::to_string(shape_.ParameterCount()) +
                     " values, got " + std::to_string(parameters.size()));
  }
  parameters_ = parameters;
}

Eigen::Map<const Eigen::MatrixXd> Mlp::w1() const {
  return {parameters_.data() + Layout(shape_).w1, shape_.hidden, shape_.inputs};
}
Eigen::Map<const Eigen::VectorXd> Mlp::b1() const {
  return {parameters_.data() + Layout(shape_).b1, shape_.hidden};
}
Eigen::Map<const Eigen::MatrixXd> Mlp::w2() const {
  return {parameters_.data() + Layout(shape_).w2, shape_.outputs, shape_.hidden};
}
Eigen::Map<const Eigen::VectorXd> Mlp::b2() const {
  return {parameters_.data() + Layout(shape_).b2, shape_.outputs};
}

Eigen::MatrixXd Mlp::Forward(const Eigen::MatrixXd& x) const {
  if (x.rows() != shape_.inputs) {
    throw InputError("network input: expected " + std::to_string(shape_.inputs) + " rows, got " +
                     std::to_string(x.rows()));
  }
  Eigen::MatrixXd h = w1() * x;
  h.colwise() += b1();
  TanhInPlace(h);
  Eigen::MatrixXd y = w2() * h;
  y.colwise() += b2();
  return y;
}

void Mlp::ForwardOne(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::VectorXd* y,
                     Eigen::VectorXd* hidden) const {
  if (x.size() != shape_.inputs) {
    throw InputError("network input: expected " + std::to_string(shape_.inputs) + " values, got " +
                     std::to_string(x.size()));
  }
  hidden->resize(shape_.hidden);
  y->resize(shape_.outputs);
  hidden->noalias() = w1() * x;
  *hidden += b1();
  TanhInPlace(*hidden);
  y->noalias() = w2() * *hidden;
  *y += b2();
}

Eigen::VectorXd InitialParameters(const MlpShape& shape, uint64_t seed) {
  shape.Validate("network shape");
  const Layout at(shape);
  SeededRandom random(seed);
  Eigen::VectorXd w(at.end);
  Eigen::Map<Eigen::MatrixXd> w1(w.data() + at.w1, shape.hidden, shape.inputs);
  Eigen::Map<Eigen::VectorXd> b1(w.data() + at.b1, shape.hidden);
  Eigen::Map<Eigen::MatrixXd> w2(w.data() + at.w2, shape.outputs, shape.hidden);
  Eigen::Map<Eigen::VectorXd> b2(w.data() + at.b2, shape.outputs);

  // Nguyen & Widrow 1990: random directions, each row scaled to the magnitude beta.
  const double beta = 0.7 * std::pow(static_cast<double>(shape.hidden), 1.0 / shape.inputs);
  for (int r = 0; r < shape.hidden; ++r) {
    for (int c = 0; c < shape.inputs; ++c) w1(r, c) = random.Uniform(-1.0, 1.0);
    const double norm = w1.row(r).norm();
    if (norm > 0) w1.row(r) *= beta / norm;
  }
  // Inputs lie in [0,1]: centre each unit's active region on a random point of the input cube, so
  // b = beta·u − W1·c with u uniform in [−1,1] and c the cube centre.
  for (int r = 0; r < shape.hidden; ++r) {
    b1[r] = beta * random.Uniform(-1.0, 1.0) - 0.5 * w1.row(r).sum();
  }
  // Output layer: small weights, so the initial outputs stay near the bias (≈ mid-range 0.5).
  const double a = 0.5 / std::sqrt(static_cast<double>(shape.hidden));
  for (int c = 0; c < shape.hidden; ++c) {
    for (int r = 0; r < shape.outputs; ++r) w2(r, c) = random.Uniform(-a, a);
  }
  for (int r = 0; r < shape.outputs; ++r) b2[r] = 0.5 + random.Uniform(-a, a);
  return w;
}

MlpObjective::MlpObjective(const MlpShape& shape, const Eigen::MatrixXd& x, const Eigen::MatrixXd& t)
    : shape_(shape), x_(x), t_(t) {
  shape_.Validate("network shape");
  if (x.cols() == 0) throw InputError("training data: no samples");
  if (x.rows() != shape.inputs) {
    throw InputError("training inputs: expected " + std::to_string(shape.inputs) + " rows, got " +
                     std::to_string(x.rows()));
  }
  if (t.rows() != shape.outputs) {
    throw InputError("training targets: expected " + std::to_string(shape.outputs) + " rows, got " +
                     std::to_string(t.rows()));
  }
  if (t.cols() != x.cols()) {
    throw InputError("training targets: expected " + std::to_string(x.cols()) + " samples, got " +
                     std::to_string(t.cols()));
  }
  h_.resize(shape.hidden, x.cols());
  y_.resize(shape.outputs, x.cols());
  d_.resize(shape.hidden, x.cols());
}

void MlpObjective::ForwardInto(const Eigen::VectorXd& w) const {
  const Layout at(shape_);
  const Eigen::Map<const Eigen::MatrixXd> w1(w.data() + at.w1, shape_.hidden, shape_.inputs);
  const Eigen::Map<const Eigen::VectorXd> b1(w.data() + at.b1, shape_.hidden);
  const Eigen::Map<const Eigen::MatrixXd> w2(w.data() + at.w2, shape_.outputs, shape_.hidden);
  const Eigen::Map<const Eigen::VectorXd> b2(w.data() + at.b2, shape_.outputs);
  h_.noalias() = w1 * x_;
  h_.colwise() += b1;
  TanhInPlace(h_);
  y_.noalias() = w2 * h_;
  y_.colwise() += b2;
}

double MlpObjective::Error(const Eigen::VectorXd& w) const {
  if (w.size() != ParameterCount()) {
    throw InputError("network parameters: expected " + std::to_string(ParameterCount()) +
                     " values, got " + std::to_string(w.size()));
  }
  ForwardInto(w);
  return (y_ - t_).squaredNorm() / static_cast<double>(y_.size());
}

double MlpObjective::ErrorAndGradient(const Eigen::VectorXd& w, Eigen::VectorXd* gradient) const {
  const double error = Error(w);
  const Layout at(shape_);
  gradient->resize(at.end);
  const Eigen::Map<const Eigen::MatrixXd> w2(w.data() + at.w2, shape_.outputs, shape_.hidden);
  Eigen::Map<Eigen::MatrixXd> g_w1(gradient->data() + at.w1, shape_.hidden, shape_.inputs);
  Eigen::Map<Eigen::VectorXd> g_b1(gradient->data() + at.b1, shape_.hidden);
  Eigen::Map<Eigen::MatrixXd> g_w2(gradient->data() + at.w2, shape_.outputs, shape_.hidden);
  Eigen::Map<Eigen::VectorXd> g_b2(gradient->data() + at.b2, shape_.outputs);

  // Output error signal ∂E/∂y = 2(y − t)/(N·O), overwriting y_.
  y_ = (y_ - t_) * (2.0 / static_cast<double>(y_.size()));
  // Output layer: ∂E/∂W2 = δ_out · hᵀ, ∂E/∂b2 = Σ_samples δ_out.
  g_w2.noalias() = y_ * h_.transpose();
  g_b2 = y_.rowwise().sum();
  // Hidden layer: δ_hid = (W2ᵀ δ_out) ⊙ (1 − h²), the derivative of tanh.
  d_.noalias() = w2.transpose() * y_;
  d_.array() *= 1.0 - h_.array().square();
  g_w1.noalias() = d_ * x_.transpose();
  g_b1 = d_.rowwise().sum();
  return error;
}

}  // namespace softbench::learning
