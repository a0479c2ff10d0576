#include "learning/contour_model.h"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/error.h"
#include "learning/contour_metrics.h"
#include "tests/learning/synthetic_contours.h"

namespace softbench::learning {
namespace {
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr int kNodes = 24;

// One trained model shared by the tests of this file (training takes about a second).
const TrainOutcome& TrainedOnUniformSamples() {
  static const TrainOutcome outcome = [] {
    const SampleSet all = testing::MakeUniformSamples(400, kNodes);
    const Split split = SplitRandom(all.size(), 0.25, 1);
    TrainOptions options;
    options.hidden = 30;
    options.scg.max_epochs = 3000;
    options.scg.goal_error = 2e-6;
    return TrainContourModel(all.Subset(split.train), all.Subset(split.test), options);
  }();
  return outcome;
}

TEST(ContourModelTest, LearnsASmoothContourMapToThePapersTrainingError) {
  const TrainOutcome& t = TrainedOnUniformSamples();
  // The paper reached a training MSE of ~5e-5 and a test MSE of ~3e-3 on normalised outputs; a smooth
  // noise-free map must do at least as well on both.
  EXPECT_LE(t.model.training.train_mse, 5e-5);
  EXPECT_LE(t.model.training.test_mse, 1e-3);
  EXPECT_EQ(t.model.training.train_samples, 300);
  EXPECT_EQ(t.model.training.test_samples, 100);
  EXPECT_EQ(t.model.network.shape().outputs, 2 * kNodes);
}

TEST(ContourModelTest, PredictsAForceBetweenTwoMeasuredForcesBetweenTheirContoursNearerTheCloser) {
  // Fig. 11 of the paper: fingers (almost) still, F1 = 204 (magenta) and F1 = 228 (cyan) measured;
  // the estimate for F1 = 220 must lie between the two contours and nearer the cyan one.
  const ContourModel& model = TrainedOnUniformSamples().model;
  Eigen::VectorXd magenta(6), cyan(6), query(6);
  magenta << 1300, 1310, 1290, 204, 190, 180;
  cyan = magenta;
  cyan[3] = 228;
  query = magenta;
  query[3] = 220;
  const auto c_magenta = testing::TrueContour(magenta, kNodes);
  const auto c_cyan = testing::TrueContour(cyan, kNodes);
  const auto estimate = model.PredictContour(query);

  // Per node: the position of the estimate along magenta → cyan, t = 0 at magenta, 1 at cyan.
  // Nodes the force barely moves (< 1 px between the contours) carry no direction: skip them.
  double t_sum = 0;
  int moving = 0;
  for (int k = 0; k < kNodes; ++k) {
    const double dx = c_cyan[k].x - c_magenta[k].x, dy = c_cyan[k].y - c_magenta[k].y;
    const double length2 = dx * dx + dy * dy;
    if (length2 < 1.0) continue;
    const double t = ((estimate[k].x - c_magenta[k].x) * dx + (estimate[k].y - c_magenta[k].y) * dy) / length2;
    EXPECT_GT(t, 0.5) << "node " << k << " is nearer magenta (F1 = 204)";
    EXPECT_LT(t, 1.0) << "node " << k << " is beyond cyan (F1 = 228)";
    t_sum += t;
    ++moving;
  }
  ASSERT_GT(moving, kNodes / 2);
  // The true position is (220 − 204)/(228 − 204) = 2/3 of the way.
  EXPECT_NEAR(t_sum / moving, 2.0 / 3.0, 0.1);
  EXPECT_LT(MeanPointError(estimate, c_cyan), MeanPointError(estimate, c_magenta));
}

TEST(ContourModelTest, InterpolatesBetweenTwoTrainedForceLevels) {
  // As recorded data: F1 only ever took the levels 180, 204, 228 and 252 in training (the other
  // inputs vary freely); F1 = 220 was never seen, yet its contour must fall between the 204 and 228
  // ones, nearer 228.
  SampleSet train = testing::MakeUniformSamples(400, kNodes, 21);
  constexpr double kLevels[] = {180, 204, 228, 252};
  for (int s = 0; s < train.size(); ++s) {
    train.inputs(3, s) = kLevels[s % 4];
    const auto c = testing::TrueContour(train.inputs.col(s), kNodes);
    for (int k = 0; k < kNodes; ++k) {
      train.outputs(2 * k, s) = c[k].x;
      train.outputs(2 * k + 1, s) = c[k].y;
    }
  }
  TrainOptions options;
  options.hidden = 30;
  options.scg.max_epochs = 3000;
  options.scg.goal_error = 2e-6;
  const ContourModel model = TrainContourModel(train, SampleSet{}, options).model;
  Eigen::VectorXd magenta(6);
  magenta << 1300, 1310, 1290, 204, 190, 180;
  Eigen::VectorXd cyan = magenta, query = magenta;
  cyan[3] = 228;
  query[3] = 220;
  const auto estimate = model.PredictContour(query);
  const auto c_magenta = testing::TrueContour(magenta, kNodes);
  const auto c_cyan = testing::TrueContour(cyan, kNodes);
  EXPECT_LT(MeanPointError(estimate, c_cyan), MeanPointError(estimate, c_magenta));
  // The estimate is nearer the true F1 = 220 contour than either measured one.
  const auto truth = testing::TrueContour(query, kNodes);
  EXPECT_LT(MeanPointError(estimate, truth), MeanPointError(estimate, c_cyan));
}

TEST(ContourModelTest, PredictorMatchesBatchPrediction) {
  const ContourModel& model = TrainedOnUniformSamples().model;
  ContourPredictor predictor(model);
  Eigen::VectorXd in(6);
  in << 1250, 1350, 1300, 170, 200, 230;
  const Eigen::VectorXd& fast = predictor.Predict(in);
  const Eigen::MatrixXd batch = model.Predict(in);
  EXPECT_LT((fast - batch.col(0)).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(ContourModelTest, TrainingRejectsAConstantInputNamingIt) {
  SampleSet s = testing::MakeUniformSamples(20, 4);
  s.inputs.row(4).setConstant(160);
  TrainOptions options;
  options.scg.max_epochs = 1;
  EXPECT_THAT([&] { TrainContourModel(s, SampleSet{}, options); },
              ThrowsMessage<InputError>(
                  HasSubstr("training inputs: variable f2 is constant (= 160 in all 20 samples)")));
  options.constant_policy = ConstantVariablePolicy::kMapToHalf;
  const TrainOutcome t = TrainContourModel(s, SampleSet{}, options);
  ASSERT_EQ(t.warnings.size(), 1u);
  EXPECT_THAT(t.warnings[0], HasSubstr("f2 is constant"));
}

TEST(ContourModelTest, TrainingRejectsTestSamplesWithAnotherNodeCount) {
  TrainOptions options;
  options.scg.max_epochs = 1;
  EXPECT_THAT(
      [&] { TrainContourModel(testing::MakeUniformSamples(20, 4), testing::MakeUniformSamples(5, 3), options); },
      ThrowsMessage<InputError>(HasSubstr("test samples: node_count = 3, expected 4")));
}

TEST(ContourModelTest, RepeatabilityFloorIsHalfTheSquaredDisagreementOfRepeatedInputs) {
  const ContourModel& model = TrainedOnUniformSamples().model;
  // A function of the inputs: no pair within the radius disagrees (samples far apart are not paired).
  SampleSet smooth = testing::MakeUniformSamples(50, kNodes, 5);
  smooth.inputs.col(1) = smooth.inputs.col(0);
  smooth.outputs.col(1) = smooth.outputs.col(0);
  const RepeatabilityFloor exact = EstimateRepeatabilityFloor(model, smooth);
  EXPECT_GE(exact.pairs, 1);
  EXPECT_LT(exact.normalized_mse, 1e-6);
  // The same inputs, the contour shifted by 2 px in x (the object rolled away): floor = 2²/2 per x
  // coordinate over the pair, i.e. RMS = sqrt(0.5 · 4 · K / 2K) = 1 px.
  SampleSet rolled = smooth.Subset({0, 0});
  for (int k = 0; k < kNodes; ++k) rolled.outputs(2 * k, 1) += 2.0;
  const RepeatabilityFloor r = EstimateRepeatabilityFloor(model, rolled);
  EXPECT_EQ(r.pairs, 1);
  EXPECT_NEAR(r.rms_px, 1.0, 1e-12);
  double expected = 0;
  for (int k = 0; k < kNodes; ++k) {
    expected += 0.5 * std::pow(2.0 / model.output_normalization.span[2 * k], 2) / (2 * kNodes);
  }
  EXPECT_NEAR(r.normalized_mse, expected, 1e-12);
  // No pair within the radius: NaN, never a division by zero.
  const RepeatabilityFloor none = EstimateRepeatabilityFloor(model, testing::MakeUniformSamples(3, kNodes, 9), 1e-9);
  EXPECT_EQ(none.pairs, 0);
  EXPECT_TRUE(std::isnan(none.normalized_mse));
  // RMS px error of the trained model on its own training data is small.
  EXPECT_LT(RmsErrorPx(model, smooth), 0.5);
}

TEST(ContourModelTest, NormalisesANearlyStillCoordinateAsIfItSpannedTheMinimumSpan) {
  SampleSet all = testing::MakeUniformSamples(60, 4, 3);
  for (int s = 0; s < all.size(); ++s) all.outputs(0, s) = 100.0 + 0.1 * (s % 5) / 4.0;  // 100 .. 100.1 px
  TrainOptions options;
  options.hidden = 4;
  options.scg.max_epochs = 2;
  const ContourModel widened = TrainContourModel(all, SampleSet{}, options).model;
  EXPECT_DOUBLE_EQ(widened.output_normalization.span[0], 1.0);  // the default minimum, px
  EXPECT_DOUBLE_EQ(widened.output_normalization.lower[0], 100.05 - 0.5);  // centred on the range
  EXPECT_GT(widened.output_normalization.span[1], 1.0);  // a moving coordinate keeps its range
  options.min_output_span_px = 0;  // plain min–max
  const ContourModel plain = TrainContourModel(all, SampleSet{}, options).model;
  EXPECT_NEAR(plain.output_normalization.span[0], 0.1, 1e-12);
  EXPECT_EQ(plain.output_normalization.span[1], widened.output_normalization.span[1]);
  options.min_output_span_px = -1;
  EXPECT_THROW(options.Validate(), InputError);
  options.min_output_span_px = 0;
  options.min_input_span = -1;
  EXPECT_THROW(options.Validate(), InputError);
}

TEST(ContourModelTest, NormalisesAStrainThatOnlyReadsNoiseAsIfItSpannedTheMinimumInputSpan) {
  SampleSet all = testing::MakeUniformSamples(60, 4, 3);
  for (int s = 0; s < all.size(); ++s) all.inputs(3, s) = 95.0 + (s % 11);  // f1: offset 100 ± noise
  TrainOptions options;
  options.hidden = 4;
  options.scg.max_epochs = 2;
  EXPECT_EQ(options.min_input_span, 0);  // the library default is plain min–max
  EXPECT_DOUBLE_EQ(TrainContourModel(all, SampleSet{}, options).model.input_normalization.span[3], 10.0);
  options.min_input_span = 50;
  const ContourModel m = TrainContourModel(all, SampleSet{}, options).model;
  EXPECT_DOUBLE_EQ(m.input_normalization.span[3], 50.0);
  EXPECT_DOUBLE_EQ(m.input_normalization.lower[3], 100.0 - 25.0);
  EXPECT_GT(m.input_normalization.span[0], 50.0);  // p1 spans 200 counts: unchanged
  // The noise now covers a fifth of the unit range, not all of it.
  const Eigen::MatrixXd x = m.input_normalization.Normalize(all.inputs);
  EXPECT_NEAR(x.row(3).maxCoeff() - x.row(3).minCoeff(), 0.2, 1e-12);
}

}  // namespace
}  // namespace softbench::learning
