// The regression runner's cache key (experiments/regress_run.h): it changes with everything that
// determines a dataset and with nothing else. The whole suite runs in tests/apps/regress_cli_test.cc
// and as the ctest `regress_ci`.
#include "experiments/regress_run.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "common/atomic_output.h"
#include "tests/common/process_temp_dir.h"

namespace softbench::experiments::regress {
namespace {
namespace fs = std::filesystem;

TEST(RegressRunTest, CacheKeyFollowsTheSceneFileAndTheCaseOnly) {
  const FreshProcessTempDir temp("softbench_regress_run_");
  const fs::path& dir = temp.path();
  const fs::path scene = dir / "s.json";
  WriteFileAtomically(scene, "{\"name\": \"s\"}");
  Case c{"s", 1, 30, 160, 120};
  const nlohmann::json key = CacheKey(scene, c);
  EXPECT_EQ(CacheKey(scene, c), key) << "the same inputs, the same key";
  Case other = c;
  other.seed = 2;
  EXPECT_NE(CacheKey(scene, other), key);
  other = c;
  other.width = 320;
  EXPECT_NE(CacheKey(scene, other), key);
  WriteFileAtomically(scene, "{\"name\": \"s\", \"x\": 1}");
  EXPECT_NE(CacheKey(scene, c), key) << "an edited scene file";
  EXPECT_TRUE(key.contains("software_version"));
}

TEST(RegressRunTest, NoTestSamplesNoPredictionError) {
  learning::ContourModel model;
  learning::SampleSet empty;
  EXPECT_TRUE(std::isnan(TestContourErrorPx(model, empty)));
}

}  // namespace
}  // namespace softbench::experiments::regress
