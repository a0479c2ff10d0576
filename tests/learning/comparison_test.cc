#include "learning/comparison.h"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/error.h"
#include "tests/learning/synthetic_contours.h"

namespace softbench::learning {
namespace {
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr int kNodes = 16;

// Trained on a coarse grid of forces, queried between them: where the comparison happens.
struct Fixture {
  SampleSet training = testing::MakeUniformSamples(300, kNodes, 5);
  ContourModel model;
  Fixture() {
    TrainOptions options;
    options.hidden = 30;
    options.scg.max_epochs = 1500;
    options.scg.goal_error = 1e-6;
    model = TrainContourModel(training, SampleSet{}, options).model;
  }
};

TEST(ComparisonTest, NetworkBeatsNearestNeighbourOnUnseenGrasps) {
  const Fixture f;
  const SampleSet queries = testing::MakeUniformSamples(40, kNodes, 77);  // not in the training set
  std::vector<std::vector<dataset::Point2>> tracked, exact;
  for (int q = 0; q < queries.size(); ++q) {
    tracked.push_back(testing::TrueContour(queries.inputs.col(q), kNodes));
    exact.push_back(testing::TrueContour(queries.inputs.col(q), 200));  // a finer polygon
  }
  const ComparisonResult r = CompareWithBaselines(f.model, f.training, queries.inputs, tracked, exact);
  EXPECT_EQ(r.queries, 40);
  EXPECT_EQ(r.exact_references, 40);
  // The target: at least 30 % lower error than the nearest neighbour.
  EXPECT_LT(r.network.tracked.mean_px, 0.7 * r.nearest_neighbour.tracked.mean_px);
  EXPECT_LT(r.network.exact.mean_px, 0.7 * r.nearest_neighbour.exact.mean_px);
  EXPECT_LE(r.interpolation.tracked.mean_px, r.nearest_neighbour.tracked.mean_px);
  EXPECT_LE(r.network.exact.mean_px, r.network.tracked.mean_px + 1e-9);  // polygon ⊇ nodes
  const nlohmann::json j = ComparisonToJson(r);
  EXPECT_TRUE(j["network"]["tracked"]["mean_px"].is_number());
  EXPECT_TRUE(j["nearest_neighbour"]["exact"]["hausdorff_px"].is_number());
  EXPECT_GT(j["network_gain_over_nearest_neighbour"]["exact"].get<double>(), 0.3);
}

TEST(ComparisonTest, ScoresOnlyTheGivenNodesAgainstTheExactPolygon) {
  // As a gridded object's model: some nodes are not on the contour, so only the others are scored
  // against the exact boundary; the tracked score keeps every node.
  const Fixture f;
  const SampleSet queries = testing::MakeUniformSamples(3, kNodes, 80);
  std::vector<std::vector<dataset::Point2>> tracked, exact;
  for (int q = 0; q < queries.size(); ++q) {
    tracked.push_back(testing::TrueContour(queries.inputs.col(q), kNodes));
    exact.push_back(testing::TrueContour(queries.inputs.col(q), 200));
  }
  const std::vector<int> on_contour = {0, 2, 4, 6, 8, 10, 12, 14};
  const ComparisonResult all = CompareWithBaselines(f.model, f.training, queries.inputs, tracked, exact);
  const ComparisonResult some = CompareWithBaselines(f.model, f.training, queries.inputs, tracked, exact, on_contour);
  EXPECT_EQ(some.network.tracked.mean_px, all.network.tracked.mean_px);
  for (int q = 0; q < queries.size(); ++q) {
    const std::vector<dataset::Point2> predicted = ContourColumn(some.predictions.network, q);
    std::vector<dataset::Point2> scored;
    for (int k : on_contour) scored.push_back(predicted[k]);
    EXPECT_EQ(some.network.exact_per_query[q].mean_px, CompareToPolygon(scored, exact[q]).mean_px) << q;
  }
  EXPECT_THAT([&] { CompareWithBaselines(f.model, f.training, queries.inputs, tracked, exact, {0, kNodes}); },
              ThrowsMessage<InputError>(HasSubstr("exact node 16 is not one of the model's 16 nodes")));
}

TEST(ComparisonTest, QueriesWithoutAReferenceAreLeftOutAsNull) {
  const Fixture f;
  const SampleSet queries = testing::MakeUniformSamples(2, kNodes, 78);
  const std::vector<std::vector<dataset::Point2>> tracked = {
      testing::TrueContour(queries.inputs.col(0), kNodes), {}};
  const ComparisonResult r = CompareWithBaselines(f.model, f.training, queries.inputs, tracked, {});
  EXPECT_EQ(r.tracked_references, 1);
  EXPECT_TRUE(std::isnan(r.network.tracked_per_query[1].mean_px));
  EXPECT_TRUE(std::isnan(r.network.exact.mean_px));
  const nlohmann::json j = ComparisonToJson(r);
  EXPECT_TRUE(j["network"]["exact"]["mean_px"].is_null());
}

TEST(ComparisonTest, RejectsReferencesOfTheWrongCount) {
  const Fixture f;
  const SampleSet queries = testing::MakeUniformSamples(2, kNodes, 79);
  EXPECT_THAT([&] { CompareWithBaselines(f.model, f.training, queries.inputs, {{}}, {}); },
              ThrowsMessage<InputError>(HasSubstr("expected 2 tracked contours, got 1")));
  EXPECT_THAT(
      [&] {
        CompareWithBaselines(f.model, f.training, queries.inputs.col(0),
                             {testing::TrueContour(queries.inputs.col(0), 5)}, {});
      },
      ThrowsMessage<InputError>(HasSubstr("query 0 has 5 tracked nodes, expected 16")));
}

// A sample set of `inputs` (6 × S) with their true contours.
SampleSet SamplesAt(const Eigen::MatrixXd& inputs) {
  SampleSet set;
  set.node_count = kNodes;
  set.inputs = inputs;
  set.outputs.resize(2 * kNodes, inputs.cols());
  for (Eigen::Index s = 0; s < inputs.cols(); ++s) {
    const auto c = testing::TrueContour(inputs.col(s), kNodes);
    for (int k = 0; k < kNodes; ++k) set.outputs(2 * k, s) = c[k].x, set.outputs(2 * k + 1, s) = c[k].y;
    set.frames.push_back(100 + static_cast<int>(s));
  }
  return set;
}

TEST(ComparisonTest, BetweenTwoForcesFindsTheSameFingersPairAndPlacesTheEstimateBetweenNearerTheCloser) {
  // Fig. 11: fingers still, F1 = 204 and F1 = 228 measured (samples 1 and 3); the other samples have
  // other finger positions (and larger force differences, which must not be chosen).
  const Fixture f;
  Eigen::MatrixXd in(6, 4);
  in.col(0) << 1210, 1390, 1250, 160, 230, 160;
  in.col(1) << 1300, 1310, 1290, 228, 190, 180;
  in.col(2) << 1390, 1210, 1350, 235, 155, 235;
  in.col(3) << 1300, 1310, 1290, 204, 190, 180;
  const SampleSet samples = SamplesAt(in);
  const auto [a, b] = FindForcePair(f.model, samples);
  EXPECT_EQ(a, 3);  // the smaller force first
  EXPECT_EQ(b, 1);
  for (const double w : {1.0 / 3.0, 2.0 / 3.0}) {
    const BetweenForcesCheck c = CheckBetweenTwoForces(f.model, samples, a, b, w);
    EXPECT_EQ(c.frame_a, 103);
    EXPECT_EQ(c.frame_b, 101);
    EXPECT_NEAR(c.finger_distance, 0, 1e-12);
    EXPECT_GT(c.force_distance, 0.2);
    EXPECT_GT(c.moving_nodes, kNodes / 2);
    EXPECT_EQ(c.between_fraction, 1.0) << "w = " << w;
    EXPECT_NEAR(c.mean_t, w, 0.1);  // the true contour is linear in F1
    EXPECT_TRUE(c.nearer_closer) << "w = " << w << ": " << c.distance_to_a_px << " px to a, "
                                 << c.distance_to_b_px << " px to b";
    const auto j = BetweenForcesToJson(c);
    EXPECT_EQ(j["moving_nodes"], c.moving_nodes);
    EXPECT_EQ(j["nearer_closer"], true);
  }
  // No two samples with (nearly) the same fingers: no pair.
  const SampleSet spread = SamplesAt(in.leftCols(3));
  EXPECT_EQ(FindForcePair(f.model, spread).first, -1);
  EXPECT_THROW(CheckBetweenTwoForces(f.model, samples, 0, 4, 0.5), InputError);
  // Two grasps with the same contour: no node moves, so no contour is "the closer one".
  const SampleSet same = SamplesAt(in.col(1).replicate(1, 2));
  const BetweenForcesCheck none = CheckBetweenTwoForces(f.model, same, 0, 1, 0.25);
  EXPECT_EQ(none.moving_nodes, 0);
  EXPECT_FALSE(none.nearer_closer);
  EXPECT_TRUE(BetweenForcesToJson(none)["mean_t"].is_null());
}

}  // namespace
}  // namespace softbench::learning
