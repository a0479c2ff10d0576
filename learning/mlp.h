#pragma once
// The feedforward network of Cretu et al. 2012, Sec. II-C: inputs → one hidden layer of tanh units →
// linear outputs. It works on normalised values only (learning/normalization.h maps raw counts and
// pixels); matrices hold one variable per row and one sample per column.
#include <cstdint>
#include <string>

#include <Eigen/Core>

namespace softbench::learning {

// Layer sizes.
struct MlpShape {
  int inputs = 6;    // P1..P3 finger encoder counts, F1..F3 strain counts
  int hidden = 40;   // tanh units; the paper uses 30–50
  int outputs = 0;   // 2 × tracked nodes (x, y of each)

  // Number of weights and biases: hidden·(inputs+1) + outputs·(hidden+1).
  int ParameterCount() const { return hidden * (inputs + 1) + outputs * (hidden + 1); }

  // Throws InputError naming `source` and listing every problem (each size must be ≥ 1, hidden ≤ 10000).
  void Validate(const std::string& source) const;
};

// Weights of a network with a given shape, kept in one flat vector so that an optimiser sees a plain
// vector (Møller's w). Layout: W1 (hidden × inputs, column-major), b1 (hidden), W2 (outputs × hidden,
// column-major), b2 (outputs).
class Mlp {
 public:
  Mlp() = default;
  explicit Mlp(const MlpShape& shape);  // all weights zero; throws InputError on a bad shape

  const MlpShape& shape() const { return shape_; }
  const Eigen::VectorXd& parameters() const { return parameters_; }
  // Replaces the weights; throws InputError when the size is not shape().ParameterCount().
  void set_parameters(const Eigen::VectorXd& parameters);

  // Views into parameters().
  Eigen::Map<const Eigen::MatrixXd> w1() const;
  Eigen::Map<const Eigen::VectorXd> b1() const;
  Eigen::Map<const Eigen::MatrixXd> w2() const;
  Eigen::Map<const Eigen::VectorXd> b2() const;

  // Outputs (outputs × N) for inputs (inputs × N), both normalised.
  Eigen::MatrixXd Forward(const Eigen::MatrixXd& x) const;

  // One sample without heap allocation once `y` has the right size (the control-loop path).
  // x: inputs values; y: resized to outputs; `hidden` is scratch of size hidden (resized if needed).
  void ForwardOne(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::VectorXd* y,
                  Eigen::VectorXd* hidden) const;

 private:
  MlpShape shape_;
  Eigen::VectorXd parameters_;
};

// Seeded initial weights: Nguyen & Widrow (1990) for the hidden layer (each row of W1 scaled to norm
// 0.7·hidden^(1/inputs), biases spread over the same range, so the tanh units' active regions tile the
// unit input cube), small uniform ±0.5/√hidden for the output layer. Same seed → same weights
// everywhere (the generator is in common/seeded_random.h).
Eigen::VectorXd InitialParameters(const MlpShape& shape, uint64_t seed);

// The full-batch mean squared error E(w) = 1/(N·O) Σ (y − t)² over N samples and O outputs, and its
// gradient by backpropagation written as matrix products. Keeps references to x and t (which must
// outlive it) and scratch matrices, so one objective must not be used from two threads at once.
class MlpObjective {
 public:
  // x: inputs × N, t: outputs × N (normalised); throws InputError on size mismatches or N = 0.
  MlpObjective(const MlpShape& shape, const Eigen::MatrixXd& x, const Eigen::MatrixXd& t);

  int ParameterCount() const { return shape_.ParameterCount(); }
  int SampleCount() const { return static_cast<int>(x_.cols()); }

  // E(w).
  double Error(const Eigen::VectorXd& w) const;
  // E(w), and ∂E/∂w into *gradient (resized to ParameterCount()).
  double ErrorAndGradient(const Eigen::VectorXd& w, Eigen::VectorXd* gradient) const;

 private:
  // Hidden activations h_ = tanh(W1·x + b1) and outputs y_ = W2·h_ + b2 into the scratch matrices.
  void ForwardInto(const Eigen::VectorXd& w) const;

  MlpShape shape_;
  const Eigen::MatrixXd& x_;
  const Eigen::MatrixXd& t_;
  mutable Eigen::MatrixXd h_;  // hidden × N
  mutable Eigen::MatrixXd y_;  // outputs × N, then the output error signal
  mutable Eigen::MatrixXd d_;  // hidden × N back-propagated error signal
};

}  // namespace softbench::learning
