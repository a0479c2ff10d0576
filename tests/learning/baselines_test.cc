#include "learning/baselines.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/error.h"
#include "tests/learning/synthetic_contours.h"

namespace softbench::learning {
namespace {
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// A model trained briefly: the baselines do not depend on its quality, only on its ranges.
struct Fixture {
  SampleSet training = testing::MakeUniformSamples(60, 5);
  ContourModel model;
  Fixture() {
    TrainOptions options;
    options.hidden = 6;
    options.scg.max_epochs = 5;
    model = TrainContourModel(training, SampleSet{}, options).model;
  }
};

TEST(BaselinesTest, NearestNeighbourReturnsTheTrainingContourOfATrainingInput) {
  const Fixture f;
  const ContourPredictions p = PredictWithBaselines(f.model, f.training, f.training.inputs.col(17));
  EXPECT_EQ(p.nearest[0], 17);
  EXPECT_DOUBLE_EQ(p.nearest_distance[0], 0.0);
  EXPECT_EQ(p.nearest_neighbour.col(0), f.training.outputs.col(17));
  EXPECT_DOUBLE_EQ(p.interpolation_t[0], 0.0);
  EXPECT_EQ(p.interpolation.col(0), f.training.outputs.col(17));
  EXPECT_EQ(p.network.rows(), 10);
}

TEST(BaselinesTest, InterpolationBlendsTheTwoNearestAlongTheirSegment) {
  Fixture f;
  // Two training samples differing only in f1, and a query a quarter of the way from the first.
  SampleSet two = f.training.Subset({0, 1});
  two.inputs.col(1) = two.inputs.col(0);
  two.inputs(3, 1) = two.inputs(3, 0) + 40;
  Eigen::VectorXd query = two.inputs.col(0);
  query[3] += 10;
  const ContourPredictions p = PredictWithBaselines(f.model, two, query);
  EXPECT_EQ(p.nearest[0], 0);
  EXPECT_EQ(p.second_nearest[0], 1);
  EXPECT_NEAR(p.interpolation_t[0], 0.25, 1e-12);
  // 10 counts off in f1, on the model's normalised scale.
  EXPECT_NEAR(p.nearest_distance[0], 10 / f.model.input_normalization.span[3], 1e-12);
  const Eigen::VectorXd expected = 0.75 * two.outputs.col(0) + 0.25 * two.outputs.col(1);
  EXPECT_LT((p.interpolation.col(0) - expected).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(BaselinesTest, RejectsATrainingSetOfAnotherNodeCount) {
  const Fixture f;
  EXPECT_THAT([&] { PredictWithBaselines(f.model, testing::MakeUniformSamples(4, 3), f.training.inputs.col(0)); },
              ThrowsMessage<InputError>(HasSubstr("training samples have 3 nodes, the model 5")));
}

}  // namespace
}  // namespace softbench::learning
