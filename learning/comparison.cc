#include "learning/comparison.h"

#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

#include "common/error.h"
#include "common/json_number.h"

namespace softbench::learning {

using dataset::Point2;
using json = nlohmann::json;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Scores one predictor's contours against every available reference and averages them.
PredictorScore Score(const Eigen::MatrixXd& contours, const std::vector<std::vector<Point2>>& tracked,
                     const std::vector<std::vector<Point2>>& exact, const std::vector<int>& exact_nodes) {
  PredictorScore score;
  double t_mean = 0, t_h = 0, e_mean = 0, e_h = 0;
  int t_n = 0, e_n = 0;
  for (Eigen::Index q = 0; q < contours.cols(); ++q) {
    const std::vector<Point2> predicted = ContourColumn(contours, q);
    ContourError t{kNaN, kNaN}, e{kNaN, kNaN};
    if (!tracked.empty() && !tracked[q].empty()) {
      t = CompareToNodes(predicted, tracked[q]);
      t_mean += t.mean_px;
      t_h += t.hausdorff_px;
      ++t_n;
    }
    if (!exact.empty() && !exact[q].empty()) {
      e = CompareToPolygon(NodesWithIds(predicted, exact_nodes), exact[q]);
      e_mean += e.mean_px;
      e_h += e.hausdorff_px;
      ++e_n;
    }
    score.tracked_per_query.push_back(t);
    score.exact_per_query.push_back(e);
  }
  score.tracked = t_n ? ContourError{t_mean / t_n, t_h / t_n} : ContourError{kNaN, kNaN};
  score.exact = e_n ? ContourError{e_mean / e_n, e_h / e_n} : ContourError{kNaN, kNaN};
  return score;
}

json ErrorJson(const ContourError& e) {
  const auto number = NumberOrNull;
  return {{"mean_px", number(e.mean_px)}, {"hausdorff_px", number(e.hausdorff_px)}};
}

json ScoreJson(const PredictorScore& s) {
  return {{"tracked", ErrorJson(s.tracked)}, {"exact", ErrorJson(s.exact)}};
}

json Gain(double network, double baseline) {
  if (!std::isfinite(network) || !std::isfinite(baseline) || baseline <= 0) return nullptr;
  return 1.0 - network / baseline;
}

}  // namespace

std::vector<Point2> ContourColumn(const Eigen::MatrixXd& contours, Eigen::Index c) {
  std::vector<Point2> points(contours.rows() / 2);
  for (size_t k = 0; k < points.size(); ++k) points[k] = {contours(2 * k, c), contours(2 * k + 1, c)};
  return points;
}

std::vector<Point2> NodesWithIds(const std::vector<Point2>& nodes, const std::vector<int>& ids) {
  if (ids.empty()) return nodes;
  std::vector<Point2> picked;
  picked.reserve(ids.size());
  for (int k : ids) picked.push_back(nodes[k]);
  return picked;
}

ComparisonResult CompareWithBaselines(const ContourModel& model, const SampleSet& training,
                                      const Eigen::MatrixXd& raw_queries,
                                      const std::vector<std::vector<Point2>>& tracked,
                                      const std::vector<std::vector<Point2>>& exact,
                                      const std::vector<int>& exact_nodes) {
  const auto q_count = static_cast<size_t>(raw_queries.cols());
  for (int k : exact_nodes) {
    if (k < 0 || k >= model.node_count) {
      throw InputError("comparison: exact node " + std::to_string(k) + " is not one of the model's " +
                       std::to_string(model.node_count) + " nodes");
    }
  }
  if (!tracked.empty() && tracked.size() != q_count) {
    throw InputError("comparison: expected " + std::to_string(q_count) + " tracked contours, got " +
                     std::to_string(tracked.size()));
  }
  if (!exact.empty() && exact.size() != q_count) {
    throw InputError("comparison: expected " + std::to_string(q_count) + " exact contours, got " +
                     std::to_string(exact.size()));
  }
  for (size_t q = 0; q < tracked.size(); ++q) {
    if (!tracked[q].empty() && static_cast<int>(tracked[q].size()) != model.node_count) {
      throw InputError("comparison: query " + std::to_string(q) + " has " +
                       std::to_string(tracked[q].size()) + " tracked nodes, expected " +
                       std::to_string(model.node_count));
    }
  }
  ComparisonResult result;
  result.queries = static_cast<int>(q_count);
  for (const auto& t : tracked) result.tracked_references += t.empty() ? 0 : 1;
  for (const auto& e : exact) result.exact_references += e.empty() ? 0 : 1;
  result.predictions = PredictWithBaselines(model, training, raw_queries);
  result.network = Score(result.predictions.network, tracked, exact, exact_nodes);
  result.nearest_neighbour = Score(result.predictions.nearest_neighbour, tracked, exact, exact_nodes);
  result.interpolation = Score(result.predictions.interpolation, tracked, exact, exact_nodes);
  result.ridge = Score(result.predictions.ridge, tracked, exact, exact_nodes);
  return result;
}

json ComparisonToJson(const ComparisonResult& r) {
  json j;
  j["queries"] = r.queries;
  j["tracked_references"] = r.tracked_references;
  j["exact_references"] = r.exact_references;
  j["network"] = ScoreJson(r.network);
  j["nearest_neighbour"] = ScoreJson(r.nearest_neighbour);
  j["interpolation"] = ScoreJson(r.interpolation);
  j["ridge"] = ScoreJson(r.ridge);
  j["network_gain_over_nearest_neighbour"] = {
      {"tracked", Gain(r.network.tracked.mean_px, r.nearest_neighbour.tracked.mean_px)},
      {"exact", Gain(r.network.exact.mean_px, r.nearest_neighbour.exact.mean_px)}};
  return j;
}

std::pair<int, int> FindForcePair(const ContourModel& model, const SampleSet& samples,
                                  double max_finger_distance) {
  const Eigen::MatrixXd x = model.input_normalization.Normalize(samples.inputs);
  std::pair<int, int> best{-1, -1};
  double best_force = -1;
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    for (Eigen::Index j = i + 1; j < x.cols(); ++j) {
      if ((x.col(i).head(3) - x.col(j).head(3)).norm() > max_finger_distance) continue;
      const double force = (x.col(i).tail(3) - x.col(j).tail(3)).norm();
      if (force > best_force) best_force = force, best = {static_cast<int>(i), static_cast<int>(j)};
    }
  }
  if (best.first >= 0 && samples.inputs.col(best.first).tail(3).sum() > samples.inputs.col(best.second).tail(3).sum()) {
    std::swap(best.first, best.second);
  }
  return best;
}

BetweenForcesCheck CheckBetweenTwoForces(const ContourModel& model, const SampleSet& samples, int a, int b,
                                         double weight, double min_motion_px) {
  if (a < 0 || b < 0 || a >= samples.size() || b >= samples.size()) {
    throw InputError("between-forces check: samples " + std::to_string(a) + " and " + std::to_string(b) +
                     " are not both in [0, " + std::to_string(samples.size()) + ")");
  }
  if (samples.node_count != model.node_count) {
    throw InputError("between-forces check: the samples have " + std::to_string(samples.node_count) +
                     " nodes, the model " + std::to_string(model.node_count));
  }
  BetweenForcesCheck c;
  c.sample_a = a, c.sample_b = b, c.frame_a = samples.frames[a], c.frame_b = samples.frames[b];
  c.weight = weight;
  const Eigen::VectorXd xa = model.input_normalization.Normalize(samples.inputs.col(a));
  const Eigen::VectorXd xb = model.input_normalization.Normalize(samples.inputs.col(b));
  c.finger_distance = (xb.head(3) - xa.head(3)).norm();
  c.force_distance = (xb.tail(3) - xa.tail(3)).norm();
  const Eigen::VectorXd query = samples.inputs.col(a) + weight * (samples.inputs.col(b) - samples.inputs.col(a));
  const Eigen::VectorXd estimate = model.Predict(query);
  const Eigen::VectorXd ca = samples.outputs.col(a), cb = samples.outputs.col(b);
  double t_sum = 0, da = 0, db = 0;
  int between = 0;
  for (int k = 0; k < model.node_count; ++k) {
    const Eigen::Vector2d pa = ca.segment<2>(2 * k), pb = cb.segment<2>(2 * k), pe = estimate.segment<2>(2 * k);
    da += (pe - pa).norm() / model.node_count;
    db += (pe - pb).norm() / model.node_count;
    const double length2 = (pb - pa).squaredNorm();
    if (length2 < min_motion_px * min_motion_px) continue;
    const double t = (pe - pa).dot(pb - pa) / length2;
    t_sum += t;
    between += t >= 0 && t <= 1;
    ++c.moving_nodes;
  }
  c.mean_t = c.moving_nodes ? t_sum / c.moving_nodes : kNaN;
  c.between_fraction = c.moving_nodes ? static_cast<double>(between) / c.moving_nodes : kNaN;
  c.distance_to_a_px = da, c.distance_to_b_px = db;
  // Two contours that do not differ have no "closer" one.
  c.nearer_closer = c.moving_nodes > 0 && (weight < 0.5 ? da < db : weight > 0.5 ? db < da : false);
  return c;
}

json BetweenForcesToJson(const BetweenForcesCheck& c) {
  const auto number = NumberOrNull;
  const json j = {{"sample_a", c.sample_a},
                  {"sample_b", c.sample_b},
                  {"frame_a", c.frame_a},
                  {"frame_b", c.frame_b},
                  {"finger_distance", number(c.finger_distance)},
                  {"force_distance", number(c.force_distance)},
                  {"weight", c.weight},
                  {"moving_nodes", c.moving_nodes},
                  {"mean_t", number(c.mean_t)},
                  {"between_fraction", number(c.between_fraction)},
                  {"distance_to_a_px", number(c.distance_to_a_px)},
                  {"distance_to_b_px", number(c.distance_to_b_px)},
                  {"nearer_closer", c.nearer_closer}};
  return j;
}

}  // namespace softbench::learning
