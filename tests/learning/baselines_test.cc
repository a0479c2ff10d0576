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

// Contours that are a linear function of the inputs: the ridge regression finds it, so it extrapolates
// beyond the training range where nearest neighbour and interpolation stay at its edge.
TEST(BaselinesTest, RidgeRegressionRecoversALinearMapAndExtrapolatesIt) {
  Eigen::MatrixXd x = Eigen::MatrixXd::Random(6, 80).array() * 0.5 + 0.5;  // normalised inputs in [0, 1]
  Eigen::MatrixXd w = Eigen::MatrixXd::Random(10, 6) * 20;
  const Eigen::VectorXd bias = Eigen::VectorXd::LinSpaced(10, 50, 140);
  const Eigen::MatrixXd y = (w * x).colwise() + bias;
  Eigen::MatrixXd q(6, 2);
  q.col(0) = x.col(3);
  q.col(1) = Eigen::VectorXd::Constant(6, 1.2);  // 20 % beyond the training range in every input
  const Eigen::MatrixXd expected = (w * q).colwise() + bias;
  const Eigen::MatrixXd got = RidgeRegression(x, y, q);
  // The small penalty shrinks the weights a little: within 1 % of the contour's span here.
  EXPECT_LT((got - expected).cwiseAbs().maxCoeff(), 0.01 * (y.maxCoeff() - y.minCoeff()));
  // PredictWithBaselines gives the ridge contour of every query.
  Fixture f;
  const ContourPredictions p = PredictWithBaselines(f.model, f.training, f.training.inputs.leftCols(3));
  ASSERT_EQ(p.ridge.rows(), f.training.outputs.rows());
  ASSERT_EQ(p.ridge.cols(), 3);
  EXPECT_TRUE(p.ridge.allFinite());
}

TEST(BaselinesTest, RejectsATrainingSetOfAnotherNodeCount) {
  const Fixture f;
  EXPECT_THAT([&] { PredictWithBaselines(f.model, testing::MakeUniformSamples(4, 3), f.training.inputs.col(0)); },
              ThrowsMessage<InputError>(HasSubstr("training samples have 3 nodes, the model 5")));
}

}  // namespace
}  // namespace softbench::learning
