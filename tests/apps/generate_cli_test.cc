// The generate and scenes subcommands through the real program: exit codes, one clear error line
// naming the file and field, and nothing half-written.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "common/atomic_output.h"
#include "tests/apps/cli_runner.h"

namespace softbench {
namespace {
namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;

CliRun Softbench(const std::string& args) {
  // One log per test process: ctest runs the cases of this file in parallel.
  const fs::path log = fs::temp_directory_path() /
                       ("softbench_generate_cli_test_" + std::to_string(getpid()) + "_" +
                        ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".log");
  return RunSoftbench(args, log);
}

fs::path Fresh(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("softbench_gen_cli_" + name);
  fs::remove_all(p);
  return p;
}

fs::path WriteScene(const std::string& name, const std::string& json) {
  const fs::path p = fs::temp_directory_path() / name;
  WriteFileAtomically(p, json);
  return p;
}

TEST(GenerateCliTest, ScenesListsTheSixObjectsAndTheFixturedVariantWithTheDefaultMarked) {
  const CliRun r = Softbench("scenes");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_THAT(r.output, HasSubstr("round_ball"));
  EXPECT_THAT(r.output, HasSubstr("round_ball_fixtured"));
  EXPECT_THAT(r.output, HasSubstr("(default)"));
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 7);
}

TEST(GenerateCliTest, WritesACompleteDataset) {
  const fs::path out = Fresh("ok");
  const CliRun r = Softbench("generate --scene yellow_sponge --frames 4 --size 160x120 --seed 3 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"dataset.json", "sensors.csv", "frames/000003.png", "truth/mask/000000.png",
                        "truth/silhouette/000003.png", "truth/contours.csv", "truth/markers.csv", "truth/grid.csv",
                        "truth/state.csv"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  EXPECT_THAT(ReadFile(out / "dataset.json"), HasSubstr("\"seed\": 3"));
}

TEST(GenerateCliTest, UnknownSceneIsOneClearLine) {
  const CliRun r = Softbench("generate --scene square_ball --frames 2 --out " + Fresh("unknown").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, StartsWith("error: scene 'square_ball': unknown scene (known: green_sponge"));
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1);
}

TEST(GenerateCliTest, MalformedSceneNamesTheFile) {
  const fs::path scene = WriteScene("softbench_malformed.json", "{\"object\": [1, 2");
  const fs::path out = Fresh("malformed");
  const CliRun r = Softbench("generate --scene " + scene.string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("softbench_malformed.json: not valid JSON"));
  EXPECT_FALSE(fs::exists(out));
}

TEST(GenerateCliTest, ImpossibleValuesNameTheField) {
  const std::string ok_tail = R"(, "script": {"cycles": [{"peak_deg": 20}]}})";
  struct Case {
    std::string json, expected;
  } cases[] = {
      {R"({"object": {"name": "x", "size_m": [-0.04, 0.04, 0.04]})" + ok_tail, "object.size_m[0] = -0.04"},
      {R"({"object": {"name": "x", "size_m": [0.04, 0.04, 0.04]}, "render": {"fps": 0})" + ok_tail, "render.fps = 0"},
      {R"({"object": {"name": "x", "shape": "cone", "size_m": [0.04, 0.04, 0.04]})" + ok_tail, "object.shape = 'cone'"},
  };
  for (const Case& c : cases) {
    const fs::path scene = WriteScene("softbench_impossible.json", c.json);
    const fs::path out = Fresh("impossible");
    const CliRun r = Softbench("generate --scene " + scene.string() + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << c.expected;
    EXPECT_THAT(r.output, HasSubstr("softbench_impossible.json: " + c.expected));
    EXPECT_FALSE(fs::exists(out));
  }
}

TEST(GenerateCliTest, BadFlagsAreRejected) {
  EXPECT_EQ(Softbench("generate --size 320by240 --out " + Fresh("flag").string()).exit_code, 2);
  const CliRun r = Softbench("generate --fps 0 --frames 2 --out " + Fresh("fps").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("render.fps = 0"));
  EXPECT_EQ(Softbench("generate --size 1280x960 --out " + Fresh("big").string()).exit_code, 2);
}

TEST(GenerateCliTest, RefusesANonEmptyFolderWithoutForceAndKeepsIt) {
  const fs::path out = Fresh("existing");
  fs::create_directories(out);
  WriteFileAtomically(out / "precious.txt", "keep me");
  const CliRun r = Softbench("generate --frames 2 --size 160x120 --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("exists and is not empty (use --force"));
  EXPECT_EQ(ReadFile(out / "precious.txt"), "keep me");
  // --force replaces only a folder softbench wrote (tests/apps/output_safety_cli_test.cc tries more).
  const CliRun forced = Softbench("generate --frames 2 --size 160x120 --force --out " + out.string());
  EXPECT_EQ(forced.exit_code, 2);
  EXPECT_THAT(forced.output, HasSubstr("not written by softbench"));
  EXPECT_EQ(ReadFile(out / "precious.txt"), "keep me");
  const fs::path ours = Fresh("ours");
  ASSERT_EQ(Softbench("generate --frames 2 --size 160x120 --out " + ours.string()).exit_code, 0);
  EXPECT_EQ(Softbench("generate --frames 3 --size 160x120 --force --out " + ours.string()).exit_code, 0);
  EXPECT_TRUE(fs::exists(ours / "frames" / "000002.png"));
}

TEST(GenerateCliTest, UnwritableFolderIsOneClearLine) {
  if (geteuid() == 0) {
    // root ignores permission bits: use a path under a file instead, which no one can create.
    const fs::path file = WriteScene("softbench_not_a_folder", "x");
    const CliRun r = Softbench("generate --frames 2 --out " + (file / "ds").string());
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_THAT(r.output, HasSubstr("does not exist"));
    return;
  }
  const fs::path parent = Fresh("readonly");
  fs::create_directories(parent);
  chmod(parent.c_str(), 0555);
  const CliRun r = Softbench("generate --frames 2 --out " + (parent / "ds").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("is not writable"));
  chmod(parent.c_str(), 0755);
}

}  // namespace
}  // namespace softbench
