#include "learning/baselines.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>

#include "common/error.h"

namespace softbench::learning {

Eigen::MatrixXd RidgeRegression(const Eigen::MatrixXd& x, const Eigen::MatrixXd& y, const Eigen::MatrixXd& q) {
  const Eigen::Index n = x.cols(), d = x.rows();
  Eigen::MatrixXd xb(d + 1, n);  // inputs with a bias row
  xb << x, Eigen::RowVectorXd::Ones(n);
  Eigen::MatrixXd gram = xb * xb.transpose();
  gram.diagonal().head(d).array() += kRidgePenalty * static_cast<double>(n);
  const Eigen::MatrixXd weights_t = gram.ldlt().solve(xb * y.transpose());  // (d + 1) × outputs
  Eigen::MatrixXd qb(d + 1, q.cols());
  qb << q, Eigen::RowVectorXd::Ones(q.cols());
  return weights_t.transpose() * qb;
}

ContourPredictions PredictWithBaselines(const ContourModel& model, const SampleSet& training,
                                        const Eigen::MatrixXd& raw_queries) {
  if (training.size() == 0) throw InputError("baselines: the training set is empty");
  if (training.node_count != model.node_count) {
    throw InputError("baselines: training samples have " + std::to_string(training.node_count) +
                     " nodes, the model " + std::to_string(model.node_count));
  }
  if (raw_queries.rows() != kInputCount) {
    throw InputError("baselines: expected " + std::to_string(kInputCount) + " input rows, got " +
                     std::to_string(raw_queries.rows()));
  }
  const Eigen::Index q_count = raw_queries.cols();
  ContourPredictions out;
  out.network = model.Predict(raw_queries);
  out.nearest_neighbour.resize(training.outputs.rows(), q_count);
  out.interpolation.resize(training.outputs.rows(), q_count);

  // Compare inputs on the model's normalised scale.
  const Eigen::MatrixXd x = model.input_normalization.Normalize(training.inputs);
  const Eigen::MatrixXd q = model.input_normalization.Normalize(raw_queries);
  for (Eigen::Index c = 0; c < q_count; ++c) {
    // The two nearest training samples by input distance.
    const Eigen::VectorXd d2 = (x.colwise() - q.col(c)).colwise().squaredNorm().transpose();
    int first = 0, second = -1;
    for (int s = 1; s < training.size(); ++s) {
      if (d2[s] < d2[first]) {
        second = first;
        first = s;
      } else if (second < 0 || d2[s] < d2[second]) {
        second = s;
      }
    }
    if (second < 0) second = first;
    out.nearest.push_back(first);
    out.nearest_distance.push_back(std::sqrt(d2[first]));
    out.second_nearest.push_back(second);
    out.nearest_neighbour.col(c) = training.outputs.col(first);

    // Linear interpolation: project the query onto the segment between the two samples' inputs.
    const Eigen::VectorXd ab = x.col(second) - x.col(first);
    const double length2 = ab.squaredNorm();
    const double t = length2 > 0 ? std::clamp((q.col(c) - x.col(first)).dot(ab) / length2, 0.0, 1.0)
                                 : 0.0;
    out.interpolation_t.push_back(t);
    out.interpolation.col(c) = (1 - t) * training.outputs.col(first) + t * training.outputs.col(second);
  }
  out.ridge = RidgeRegression(x, training.outputs, q);
  return out;
}

}  // namespace softbench::learning
