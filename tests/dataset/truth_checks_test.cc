// The per-closing strain figure of `softbench check` on hand-made closings with known answers.
#include "dataset/truth_checks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace softbench::dataset {
namespace {

// Strain follows the force up to its peak, then the contact slides while the force holds and the
// strain falls: the closing's loading is perfectly monotonic although the frames as a whole are not.
TEST(TruthChecksTest, LoadingCorrelationStopsAtThePeakForce) {
  const std::vector<double> force = {0.5, 1.0, 2.0, 3.0, 4.0, 5.0, 4.9, 4.95, 4.9};
  const std::vector<double> strain = {110, 120, 140, 160, 180, 200, 170, 160, 150};
  EXPECT_DOUBLE_EQ(LoadingCorrelation(force, strain), 1.0);
  // A strain that falls while the force rises is anti-correlated.
  const std::vector<double> falling = {200, 180, 160, 140, 120, 100};
  EXPECT_DOUBLE_EQ(LoadingCorrelation({1, 2, 3, 4, 5, 6}, falling), -1.0);
}

TEST(TruthChecksTest, LoadingCorrelationNeedsFiveFramesToThePeak) {
  EXPECT_TRUE(std::isnan(LoadingCorrelation({}, {})));
  EXPECT_TRUE(std::isnan(LoadingCorrelation({1, 2, 3, 4, 1, 1}, {1, 2, 3, 4, 5, 6})));  // peak at frame 4
  EXPECT_FALSE(std::isnan(LoadingCorrelation({1, 2, 3, 4, 5, 1}, {1, 2, 3, 4, 5, 6})));
}

}  // namespace
}  // namespace softbench::dataset
