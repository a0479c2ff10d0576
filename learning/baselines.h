#pragma once
// The baselines the network is measured against: the training contour whose inputs are nearest, linear
// interpolation between the two nearest training contours (issue 4), and a linear (ridge) regression
// from the inputs to the contour (issue 21: what a network must beat beyond the measured range). `softbench compare` is a
// thin layer over PredictWithBaselines and learning/contour_metrics.h.
#include <vector>

#include <Eigen/Core>

#include "learning/contour_model.h"
#include "learning/samples.h"

namespace softbench::learning {

// Predictions for Q queries; contours are 2K × Q, px (x0, y0, x1, y1, …).
struct ContourPredictions {
  Eigen::MatrixXd network;            // the model's prediction
  Eigen::MatrixXd nearest_neighbour;  // contour of the training sample with the nearest inputs
  Eigen::MatrixXd interpolation;      // linear interpolation between the two nearest training samples
  Eigen::MatrixXd ridge;              // the ridge regression's contour (RidgeRegression below)
  std::vector<int> nearest;           // index into the training set of the nearest sample, per query
  std::vector<int> second_nearest;    // index of the second nearest (= nearest with one sample)
  std::vector<double> interpolation_t;  // position along nearest → second nearest, in [0, 1]
  std::vector<double> nearest_distance;  // Euclidean distance of the query's normalised inputs to the
                                         // nearest sample's (how far from the training set it lies)
};

// Distances between inputs are measured after the model's input normalisation, so every input counts
// on the scale of its training range. Interpolation projects the query onto the segment between the
// two nearest samples' inputs (t clamped to [0, 1]) and blends their contours with the same t.
// Throws InputError when the training set is empty or its node count differs from the model's, or when
// the queries do not have 6 rows.
// Ridge regression: contour = W · [normalised inputs; 1], W fitted to the training set by least squares
// with a penalty kRidgePenalty · N on the squared input weights (not the bias): a small one, which only
// keeps inputs that barely vary (an untouched strain gauge) from taking huge weights.
inline constexpr double kRidgePenalty = 1e-3;
Eigen::MatrixXd RidgeRegression(const Eigen::MatrixXd& normalized_inputs, const Eigen::MatrixXd& outputs,
                                const Eigen::MatrixXd& normalized_queries);

ContourPredictions PredictWithBaselines(const ContourModel& model, const SampleSet& training,
                                        const Eigen::MatrixXd& raw_queries);

}  // namespace softbench::learning
