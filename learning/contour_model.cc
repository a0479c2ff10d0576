#include "learning/contour_model.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <memory>

#include "common/error.h"
#include "common/version.h"

namespace softbench::learning {

void ContourModel::Validate(const std::string& source) const {
  std::vector<std::string> problems;
  const MlpShape& s = network.shape();
  if (node_count < 1) problems.push_back("node_count = " + std::to_string(node_count) + ", expected >= 1");
  if (s.inputs != kInputCount) {
    problems.push_back("network inputs = " + std::to_string(s.inputs) + ", expected " +
                       std::to_string(kInputCount));
  }
  if (s.outputs != 2 * node_count) {
    problems.push_back("network outputs = " + std::to_string(s.outputs) + ", expected " +
                       std::to_string(2 * node_count) + " (2 × node_count " +
                       std::to_string(node_count) + ")");
  }
  if (network.parameters().size() != s.ParameterCount()) {
    problems.push_back("network has " + std::to_string(network.parameters().size()) +
                       " weights, expected " + std::to_string(s.ParameterCount()));
  }
  if (input_normalization.size() != s.inputs) {
    problems.push_back("input normalization has " + std::to_string(input_normalization.size()) +
                       " variables, expected " + std::to_string(s.inputs));
  }
  if (output_normalization.size() != s.outputs) {
    problems.push_back("output normalization has " + std::to_string(output_normalization.size()) +
                       " variables, expected " + std::to_string(s.outputs));
  }
  if (resampling.enabled() && resampling.OutputNodeCount() != node_count) {
    problems.push_back("resampling gives " + std::to_string(resampling.OutputNodeCount()) +
                       " nodes (" + std::to_string(resampling.points) + " resampled + " +
                       std::to_string(resampling.input_nodes - resampling.contour_nodes) +
                       " passed through), expected node_count " + std::to_string(node_count));
  }
  if (!problems.empty()) {
    std::string message = source + ":";
    for (size_t i = 0; i < problems.size(); ++i) message += (i ? "; " : " ") + problems[i];
    throw InputError(message);
  }
  resampling.Validate(source);
  input_normalization.Validate(source + " input normalization");
  output_normalization.Validate(source + " output normalization");
}

Eigen::MatrixXd ContourModel::Predict(const Eigen::MatrixXd& raw_inputs) const {
  if (raw_inputs.rows() != kInputCount) {
    throw InputError("prediction inputs: expected " + std::to_string(kInputCount) + " values (p1, p2, "
                     "p3, f1, f2, f3), got " + std::to_string(raw_inputs.rows()));
  }
  return output_normalization.Denormalize(network.Forward(input_normalization.Normalize(raw_inputs)));
}

std::vector<dataset::Point2> ContourModel::PredictContour(const Eigen::VectorXd& raw_inputs) const {
  const Eigen::MatrixXd y = Predict(raw_inputs);
  std::vector<dataset::Point2> contour(node_count);
  for (int k = 0; k < node_count; ++k) contour[k] = {y(2 * k, 0), y(2 * k + 1, 0)};
  return contour;
}

ContourPredictor::ContourPredictor(const ContourModel& model)
    : model_(model),
      x_(kInputCount),
      hidden_(model.network.shape().hidden),
      y_(model.network.shape().outputs) {}

const Eigen::VectorXd& ContourPredictor::Predict(const Eigen::Ref<const Eigen::VectorXd>& raw_inputs) {
  if (raw_inputs.size() != kInputCount) {
    throw InputError("prediction inputs: expected " + std::to_string(kInputCount) + " values, got " +
                     std::to_string(raw_inputs.size()));
  }
  const Normalization& in = model_.input_normalization;
  const Normalization& out = model_.output_normalization;
  x_.array() = (raw_inputs - in.lower).array() / in.span.array();
  model_.network.ForwardOne(x_, &y_, &hidden_);
  y_.array() = y_.array() * out.span.array() + out.lower.array();
  return y_;
}

void TrainOptions::Validate() const {
  if (hidden < 1 || hidden > 10000) {
    throw InputError("training options: hidden = " + std::to_string(hidden) + ", expected 1..10000");
  }
  if (!(min_input_span >= 0 && min_input_span < 1e9)) {
    throw InputError("training options: min_input_span = " + std::to_string(min_input_span) +
                     ", expected 0 <= value < 1e9");
  }
  if (!(min_output_span_px >= 0 && min_output_span_px < 1e6)) {
    throw InputError("training options: min_output_span_px = " + std::to_string(min_output_span_px) +
                     ", expected 0 <= value < 1e6");
  }
  scg.Validate();
}

TrainOutcome TrainContourModel(const SampleSet& train, const SampleSet& test,
                               const TrainOptions& options, const ScgMonitor& monitor) {
  options.Validate();
  train.Validate("training samples");
  if (train.size() == 0) throw InputError("training samples: none");
  if (test.size() > 0) {
    test.Validate("test samples");
    if (test.node_count != train.node_count) {
      throw InputError("test samples: node_count = " + std::to_string(test.node_count) +
                       ", expected " + std::to_string(train.node_count) + " (as the training samples)");
    }
  }
  const auto start = std::chrono::steady_clock::now();
  TrainOutcome outcome;
  ContourModel& model = outcome.model;
  model.node_count = train.node_count;
  model.software_version = kSoftwareVersion;

  // Normalise with the training set's ranges only: the test set must not leak into the model.
  std::vector<std::string> input_names(kInputNames.begin(), kInputNames.end());
  NormalizationFit in = FitNormalization(train.inputs, input_names, "training inputs",
                                         options.constant_policy);
  NormalizationFit out = FitNormalization(train.outputs, OutputNames(train.node_count),
                                          "training contours", options.constant_policy);
  outcome.warnings = in.warnings;
  outcome.warnings.insert(outcome.warnings.end(), out.warnings.begin(), out.warnings.end());
  model.input_normalization = std::move(in.normalization);
  model.output_normalization = std::move(out.normalization);
  // Ranges narrower than the minimum spans are widened, centred on themselves.
  const auto widen = [](Normalization& n, double min_span) {
    for (Eigen::Index i = 0; i < n.span.size(); ++i) {
      if (n.span[i] < min_span) {
        n.lower[i] += 0.5 * (n.span[i] - min_span);
        n.span[i] = min_span;
      }
    }
  };
  widen(model.input_normalization, options.min_input_span);
  widen(model.output_normalization, options.min_output_span_px);

  const Eigen::MatrixXd x_train = model.input_normalization.Normalize(train.inputs);
  const Eigen::MatrixXd t_train = model.output_normalization.Normalize(train.outputs);
  const Eigen::MatrixXd x_test = model.input_normalization.Normalize(test.inputs);
  const Eigen::MatrixXd t_test = model.output_normalization.Normalize(test.outputs);

  const MlpShape shape{kInputCount, options.hidden, 2 * train.node_count};
  model.network = Mlp(shape);
  const MlpObjective train_objective(shape, x_train, t_train);
  ScgObjective objective;
  objective.size = shape.ParameterCount();
  objective.value = [&](const Eigen::VectorXd& w) { return train_objective.Error(w); };
  objective.value_and_gradient = [&](const Eigen::VectorXd& w, Eigen::VectorXd* g) {
    return train_objective.ErrorAndGradient(w, g);
  };
  std::unique_ptr<MlpObjective> test_objective;
  if (test.size() > 0) {
    test_objective = std::make_unique<MlpObjective>(shape, x_test, t_test);
    objective.test_value = [&](const Eigen::VectorXd& w) { return test_objective->Error(w); };
  }

  outcome.scg = MinimizeScg(objective, InitialParameters(shape, options.seed), options.scg, monitor);
  model.network.set_parameters(outcome.scg.weights);

  TrainingProvenance& p = model.training;
  p.seed = options.seed;
  p.epochs = outcome.scg.epochs;
  p.status = ToString(outcome.scg.status);
  p.train_mse = outcome.scg.train_error;
  p.test_mse = test.size() > 0 ? outcome.scg.test_error : std::numeric_limits<double>::quiet_NaN();
  p.train_samples = train.size();
  p.test_samples = test.size();
  p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return outcome;
}

double NormalizedMse(const ContourModel& model, const SampleSet& samples) {
  if (samples.size() == 0) return std::numeric_limits<double>::quiet_NaN();
  if (samples.node_count != model.node_count) {
    throw InputError("samples have " + std::to_string(samples.node_count) + " nodes, the model " +
                     std::to_string(model.node_count));
  }
  const Eigen::MatrixXd y = model.network.Forward(model.input_normalization.Normalize(samples.inputs));
  const Eigen::MatrixXd t = model.output_normalization.Normalize(samples.outputs);
  return (y - t).squaredNorm() / static_cast<double>(y.size());
}

RepeatabilityFloor EstimateRepeatabilityFloor(const ContourModel& model, const SampleSet& samples, double radius) {
  const Eigen::MatrixXd x = model.input_normalization.Normalize(samples.inputs);
  const Eigen::MatrixXd y = model.output_normalization.Normalize(samples.outputs);
  RepeatabilityFloor floor;
  double normalized = 0, px = 0;
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    for (Eigen::Index j = i + 1; j < x.cols(); ++j) {
      if ((x.col(i) - x.col(j)).squaredNorm() > radius * radius) continue;
      normalized += (y.col(i) - y.col(j)).squaredNorm();
      px += (samples.outputs.col(i) - samples.outputs.col(j)).squaredNorm();
      ++floor.pairs;
    }
  }
  const double values = static_cast<double>(floor.pairs) * static_cast<double>(y.rows());
  floor.normalized_mse = floor.pairs ? 0.5 * normalized / values : std::numeric_limits<double>::quiet_NaN();
  floor.rms_px = floor.pairs ? std::sqrt(0.5 * px / values) : std::numeric_limits<double>::quiet_NaN();
  return floor;
}

double RmsErrorPx(const ContourModel& model, const SampleSet& samples) {
  if (samples.size() == 0) return std::numeric_limits<double>::quiet_NaN();
  const Eigen::MatrixXd d = model.Predict(samples.inputs) - samples.outputs;
  return std::sqrt(d.squaredNorm() / static_cast<double>(d.size()));
}

}  // namespace softbench::learning
