// softbench stress through the real program: a two-level blur sweep writes a dataset per level, the
// JSON, the CSV and both plots at once; bad levels are refused before anything is written; --out
// may not be the scene file it reads.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "common/atomic_output.h"
#include "tests/apps/cli_runner.h"
#include "tests/common/matchers.h"
#include "tests/common/process_temp_dir.h"

namespace softbench {
namespace {
namespace fs = std::filesystem;

TEST(StressCliTest, TwoLevelBlurSweepWritesEveryOutput) {
  const FreshProcessTempDir temp("softbench_stress_cli_");
  const fs::path out = temp.path() / "sweep";
  const CliRun r = RunSoftbench("stress round_ball --axis blur --levels 0,2 --frames 12 --size 160x120 --no-chan-vese "
                                "--quiet --out " + out.string(),
                                temp.path() / "log.txt");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"stress.json", "stress.csv", "stress_tracking.png", "stress_segmentation.png",
                        "blur_0/dataset.json", "blur_2/dataset.json"}) {
    EXPECT_TRUE(fs::is_regular_file(out / f)) << f;
  }
  const nlohmann::json j = nlohmann::json::parse(ReadFile(out / "stress.json"));
  ASSERT_EQ(j["levels"].size(), 2u);
  EXPECT_EQ(j["levels"][1]["dataset"], "blur_2");
  EXPECT_TRUE(j["levels"][0]["chan_vese_hausdorff_px"].is_null()) << "--no-chan-vese";
  EXPECT_GT(j["levels"][1]["ng_hausdorff_px"].get<double>(), 0);
  // The blurred level's frames say so; the ideal one's do not.
  EXPECT_THAT(ReadFile(out / "blur_2/dataset.json"), HasSubstr("\"camera_model\""));
  EXPECT_THAT(ReadFile(out / "blur_0/dataset.json"), ::testing::Not(HasSubstr("camera_model")));

  const CliRun bad = RunSoftbench("stress round_ball --axis blur --levels 0,x --out " + (temp.path() / "bad").string(),
                                  temp.path() / "log2.txt");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.output, HasSubstr("--levels = '0,x': 'x' is not a finite number"));
  EXPECT_FALSE(fs::exists(temp.path() / "bad"));
}

}  // namespace
}  // namespace softbench
