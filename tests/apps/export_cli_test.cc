// softbench export through the real program: a dataset's frames as a JPEG folder and as a lossless
// video; what track reads back from the video is what it reads from the dataset; bad requests and
// outputs inside the dataset are refused.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "common/atomic_output.h"
#include "tests/apps/cli_runner.h"
#include "tests/common/matchers.h"
#include "tests/common/process_temp_dir.h"

namespace softbench {
namespace {
namespace fs = std::filesystem;

TEST(ExportCliTest, JpegFolderAndLosslessVideoOfADataset) {
  const FreshProcessTempDir temp("softbench_export_cli_");
  const fs::path ds = temp.path() / "ds", log = temp.path() / "log.txt";
  ASSERT_EQ(RunSoftbench("generate --frames 12 --size 160x120 --quiet --out " + ds.string(), log).exit_code, 0);

  const fs::path jpeg = temp.path() / "jpeg";
  CliRun r = RunSoftbench("export " + ds.string() + " --jpeg " + jpeg.string() + " --quality 80 --quiet", log);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("wrote " + jpeg.string() + ": 12 frames (jpeg)"));
  EXPECT_TRUE(fs::is_regular_file(jpeg / "000000.jpg"));
  EXPECT_TRUE(fs::is_regular_file(jpeg / "000011.jpg"));

  // FFV1 is lossless: the video tracks exactly as the dataset does.
  const fs::path video = temp.path() / "clip.avi";
  r = RunSoftbench("export " + ds.string() + " --video " + video.string() + " --codec ffv1 --quiet", log);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_EQ(RunSoftbench("track " + ds.string() + " --out " + (temp.path() / "a.csv").string(), log).exit_code, 0);
  ASSERT_EQ(RunSoftbench("track " + video.string() + " --out " + (temp.path() / "b.csv").string(), log).exit_code, 0);
  EXPECT_EQ(ReadFile(temp.path() / "a.csv"), ReadFile(temp.path() / "b.csv"));

  r = RunSoftbench("export " + ds.string() + " --video " + video.string() + " --codec theora", log);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("--codec = 'theora', expected h264, mpeg4, mjpg or ffv1"));
  r = RunSoftbench("export " + ds.string(), log);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("export: give --jpeg DIR or --video FILE"));
  r = RunSoftbench("export " + ds.string() + " --video " + (ds / "frames" / "x.mp4").string(), log);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("a command never overwrites what it reads"));
}

}  // namespace
}  // namespace softbench
