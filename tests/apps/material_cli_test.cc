// softbench material through the real program: the curve, its gnuplot script and picture, the JSON;
// without gnuplot the measurement is still written and the missing picture said.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "common/atomic_output.h"
#include "tests/apps/cli_runner.h"
#include "tests/common/matchers.h"
#include "tests/common/process_temp_dir.h"

namespace softbench {
namespace {
namespace fs = std::filesystem;
// Per-process folder: other build trees run the same test at the same time.
fs::path Root() { return ProcessFolder("softbench_material_cli_"); }

class MaterialCliTest : public ::testing::Test {
 protected:
  void SetUp() override { fs::create_directories(Root()); }
  void TearDown() override { fs::remove_all(Root()); }
};

TEST_F(MaterialCliTest, WritesTheCurveItsPlotAndTheFigures) {
  const fs::path out = Root() / "round", json = Root() / "round.json";
  const CliRun r = RunSoftbench("material round_ball --out " + out.string() + " --json " + json.string(), Root() / "log.txt");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("wrote " + (out / "compression.csv").string() + ", " + (out / "compression.gp").string() +
                                  ", " + (out / "compression.png").string()));
  const cv::Mat png = cv::imread((out / "compression.png").string());
  ASSERT_FALSE(png.empty());
  EXPECT_EQ(png.size(), cv::Size(800, 560));
  // The script carries its data: re-running it needs nothing else.
  const std::string script = ReadFile(out / "compression.gp");
  EXPECT_THAT(script, HasSubstr("$D0_0 << EOD"));
  EXPECT_THAT(script, HasSubstr("set output '" + (out / "compression.png").string() + "'"));
  const nlohmann::json figures = nlohmann::json::parse(ReadFile(json));
  EXPECT_EQ(figures["scene"], "round_ball");
  EXPECT_GT(figures["youngs_modulus_kPa"].get<double>(), 0);
}

TEST_F(MaterialCliTest, WithoutGnuplotTheMeasurementIsKeptAndThePictureSaidMissing) {
  const fs::path out = Root() / "no_gnuplot";
  // No gnuplot on PATH (the shell and the program are run by their full paths).
  const std::string path = std::getenv("PATH");
  setenv("PATH", "/nonexistent", 1);
  const CliRun r = RunSoftbench("material round_ball --out " + out.string(), Root() / "log.txt");
  setenv("PATH", path.c_str(), 1);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("warning: no compression.png: gnuplot: cannot run 'gnuplot': No such file or directory"));
  EXPECT_TRUE(fs::is_regular_file(out / "compression.csv"));
  EXPECT_TRUE(fs::is_regular_file(out / "compression.gp"));
  EXPECT_FALSE(fs::exists(out / "compression.png"));
}

}  // namespace
}  // namespace softbench
