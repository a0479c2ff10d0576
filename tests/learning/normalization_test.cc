#include "learning/normalization.h"

#include <cmath>
#include <limits>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/error.h"
#include "tests/common/matchers.h"

namespace softbench::learning {
namespace {

TEST(NormalizationTest, MapsTheTrainingRangeToZeroOneAndBack) {
  Eigen::MatrixXd data(2, 3);
  data << 1200, 1300, 1400, -5, 5, 0;
  const Normalization z = FitNormalization(data, {"p1", "f1"}, "inputs").normalization;
  const Eigen::MatrixXd n = z.Normalize(data);
  EXPECT_DOUBLE_EQ(n(0, 0), 0.0);
  EXPECT_DOUBLE_EQ(n(0, 1), 0.5);
  EXPECT_DOUBLE_EQ(n(0, 2), 1.0);
  EXPECT_DOUBLE_EQ(n(1, 2), 0.5);
  EXPECT_LT((z.Denormalize(n) - data).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(NormalizationTest, RejectsAConstantVariableNamingIt) {
  Eigen::MatrixXd data(2, 3);
  data << 1, 2, 3, 171, 171, 171;
  EXPECT_THAT([&] { FitNormalization(data, {"p1", "f2"}, "training inputs"); },
              ThrowsMessage<InputError>(
                  AllOf(HasSubstr("training inputs: variable f2 is constant (= 171 in all 3 samples)"),
                        HasSubstr("would divide by zero"))));
}

TEST(NormalizationTest, ManyConstantVariablesGiveOneWarningNamingTheFirstEight) {
  // 12 outputs that never move and one that does.
  Eigen::MatrixXd data = Eigen::MatrixXd::Constant(13, 4, 7.0);
  data.row(12) << 1, 2, 3, 4;
  std::vector<std::string> names;
  for (int i = 0; i < 13; ++i) names.push_back("x" + std::to_string(i));
  const NormalizationFit fit = FitNormalization(data, names, "training outputs", ConstantVariablePolicy::kMapToHalf);
  ASSERT_EQ(fit.warnings.size(), 1u);
  EXPECT_THAT(fit.warnings[0],
              HasSubstr("training outputs: 12 of 13 variables are constant in all 4 samples; mapped to 0.5: "
                        "x0 (= 7), x1 (= 7)"));
  EXPECT_THAT(fit.warnings[0], HasSubstr("x7 (= 7), and 4 more"));
  EXPECT_THAT(fit.warnings[0], Not(HasSubstr("x8")));
  for (int i = 0; i < 12; ++i) EXPECT_DOUBLE_EQ(fit.normalization.Normalize(data)(i, 0), 0.5);
}

TEST(NormalizationTest, MapsAConstantVariableToHalfWhenAllowedWithAWarning) {
  Eigen::MatrixXd data(1, 3);
  data << 171, 171, 171;
  const NormalizationFit fit =
      FitNormalization(data, {"f2"}, "training inputs", ConstantVariablePolicy::kMapToHalf);
  ASSERT_EQ(fit.warnings.size(), 1u);
  EXPECT_THAT(fit.warnings[0], HasSubstr("f2 is constant"));
  EXPECT_THAT(fit.warnings[0], HasSubstr("mapped to 0.5"));
  Eigen::MatrixXd other(1, 1);
  other << 172;
  EXPECT_DOUBLE_EQ(fit.normalization.Normalize(data)(0, 0), 0.5);
  EXPECT_TRUE(std::isfinite(fit.normalization.Normalize(other)(0, 0)));
  EXPECT_DOUBLE_EQ(fit.normalization.Denormalize(fit.normalization.Normalize(data))(0, 1), 171);
}

TEST(NormalizationTest, RejectsANaNNamingVariableAndSample) {
  Eigen::MatrixXd data(2, 3);
  data << 1, 2, 3, 4, std::numeric_limits<double>::quiet_NaN(), 6;
  EXPECT_THAT([&] { FitNormalization(data, {"p1", "f3"}, "training inputs"); },
              ThrowsMessage<InputError>(HasSubstr("variable f3 has a non-finite value (nan) in sample 1")));
}

TEST(NormalizationTest, ValidateListsEveryBadSpan) {
  Normalization z;
  z.names = {"a", "b"};
  z.lower = Eigen::Vector2d(0, 0);
  z.span = Eigen::Vector2d(0, -1);
  EXPECT_THAT([&] { z.Validate("m.json normalization"); },
              ThrowsMessage<InputError>(AllOf(HasSubstr("m.json normalization: span of a = 0"),
                                              HasSubstr("span of b = -1"))));
}

}  // namespace
}  // namespace softbench::learning
