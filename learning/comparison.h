#pragma once
// Scoring a model's predicted contours, and the two baselines', against reference contours for a set of
// query grasps: the library side of `softbench compare` (issue 4), which only has to produce the
// queries (interaction parameters), the tracked nodes and the exact contours.
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "dataset/dataset.h"
#include "learning/baselines.h"
#include "learning/contour_metrics.h"
#include "learning/contour_model.h"
#include "learning/samples.h"

namespace softbench::learning {

// One predictor's errors, px: averaged over the queries that have that reference, and per query
// (NaN where a query has no reference).
struct PredictorScore {
  ContourError tracked;                        // against tracked nodes (MeanPointError, Hausdorff)
  ContourError exact;                          // against exact polygons (MeanDistanceToPolygon, Hausdorff)
  std::vector<ContourError> tracked_per_query;
  std::vector<ContourError> exact_per_query;
};

struct ComparisonResult {
  int queries = 0;
  int tracked_references = 0;  // queries with tracked nodes
  int exact_references = 0;    // queries with an exact polygon
  PredictorScore network;
  PredictorScore nearest_neighbour;
  PredictorScore interpolation;
  PredictorScore ridge;            // the linear (ridge) regression
  ContourPredictions predictions;  // the predictors' contours, 2K × Q px
};

// Predicts the Q query columns of `raw_queries` (6 × Q) with the model and both baselines (built on
// `training`, the model's training samples) and scores each against `tracked[q]` (K nodes, or empty:
// none) and `exact[q]` (a closed polygon, or empty: none). `tracked` and `exact` have Q entries or are
// empty. `exact_nodes`: the model nodes scored against the exact polygon (those on the contour; a
// gridded object's grid nodes lie inside it), empty = all. Throws InputError on mismatched sizes
// (naming the query and the counts) and on a node index outside the model.
ComparisonResult CompareWithBaselines(const ContourModel& model, const SampleSet& training,
                                      const Eigen::MatrixXd& raw_queries,
                                      const std::vector<std::vector<dataset::Point2>>& tracked,
                                      const std::vector<std::vector<dataset::Point2>>& exact,
                                      const std::vector<int>& exact_nodes = {});

// {"queries": Q, "tracked_references": …, "exact_references": …,
//  "network": {"tracked": {"mean_px", "hausdorff_px"}, "exact": {"mean_px", "hausdorff_px"}},
//  "nearest_neighbour": {…}, "interpolation": {…}, "ridge": {…},
//  "network_gain_over_nearest_neighbour": {"tracked": g, "exact": g}}, where g = 1 − network/NN of
// mean_px (0.3 = 30 % lower error). Values without a reference are null.
nlohmann::json ComparisonToJson(const ComparisonResult& result);

// Fig. 11 of the paper ("between two forces"): two measured grasps a and b with (nearly) the same
// finger positions and different forces, and the network's estimate for the inputs a + w·(b − a). The
// estimate must lie between the two measured contours, nearer the contour of the closer force.
struct BetweenForcesCheck {
  int sample_a = -1, sample_b = -1;  // indices into the sample set (a: the smaller total force)
  int frame_a = -1, frame_b = -1;    // their dataset frames
  double finger_distance = 0;        // |P_b − P_a| on normalised inputs (p1..p3)
  double force_distance = 0;         // |F_b − F_a| on normalised inputs (f1..f3)
  double weight = 0;                 // w: 0 = a, 1 = b
  int moving_nodes = 0;              // nodes that move at least min_motion_px from a to b
  double mean_t = 0;                 // mean position of the estimate along a → b over the moving nodes
                                     // (projection, 0 at a, 1 at b); ≈ w when the response is linear
  double between_fraction = 0;       // share of the moving nodes with 0 ≤ t ≤ 1
  double distance_to_a_px = 0;       // mean point distance of the estimate to contour a (all nodes)
  double distance_to_b_px = 0;       // … to contour b
  bool nearer_closer = false;        // w < 0.5: nearer a; w > 0.5: nearer b (false: no moving node)
};
// The measured pair of the Fig. 11 test: among the samples whose normalised finger positions lie within
// `max_finger_distance` of each other, the pair whose normalised forces differ most; a is the one of the
// smaller total force. {-1, -1} when no two samples qualify (every pair's fingers differ more).
std::pair<int, int> FindForcePair(const ContourModel& model, const SampleSet& samples,
                                  double max_finger_distance = 0.05);
// The check for samples a and b of `samples` and weight w in [0, 1]. Throws InputError on an index out of
// range or a node count other than the model's.
BetweenForcesCheck CheckBetweenTwoForces(const ContourModel& model, const SampleSet& samples, int a, int b,
                                         double weight, double min_motion_px = 1.0);
nlohmann::json BetweenForcesToJson(const BetweenForcesCheck& check);  // one JSON object, the fields above

// Column `c` of a 2K × Q contour matrix as K points.
std::vector<dataset::Point2> ContourColumn(const Eigen::MatrixXd& contours, Eigen::Index c);

// The nodes with the given ids, in that order (e.g. a gridded object's contour nodes); empty `ids` =
// every node.
std::vector<dataset::Point2> NodesWithIds(const std::vector<dataset::Point2>& nodes, const std::vector<int>& ids);

}  // namespace softbench::learning
