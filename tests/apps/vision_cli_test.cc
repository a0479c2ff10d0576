// The track and eval subcommands, run in-process through CLI11 (apps/cmd_vision.cc is compiled into
// this test) on synthetic dataset folders, image folders and bad inputs.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/videoio.hpp>

#include "apps/commands.h"
#include "common/atomic_output.h"
#include "common/error.h"
#include "dataset/dataset.h"
#include "tests/apps/in_process_cli.h"
#include "tests/vision/synthetic_dataset.h"

namespace softbench::apps {
namespace {
namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;
using vision::testing::EllipseScene;

// `softbench ARGS` in-process: its stdout; InputError propagates.
std::string RunSoftbench(const std::vector<std::string>& args) { return RunInProcess(AddVisionCommands, args); }

// The InputError message of `softbench ARGS`, or "" when it succeeds.
std::string ErrorOf(const std::vector<std::string>& args) { return InputErrorOf(AddVisionCommands, args); }

TEST(VisionCliTest, TrackWritesATrackCsvWithEveryFrame) {
  const fs::path dir = vision::testing::MakeEllipseDataset("track", 40);
  const std::string out = RunSoftbench({"track", dir.string()});
  EXPECT_THAT(out, HasSubstr("40 frames"));
  const dataset::Track t = dataset::ReadTrack(dir / "track.csv", 40);
  EXPECT_GE(t.node_count, 12);
  for (const auto& f : t.frames) EXPECT_NE(f.status, dataset::TrackStatus::kLost);
}

TEST(VisionCliTest, TrackRunsEveryMethodOnAnImageFolder) {
  const fs::path dir = vision::testing::MakeEllipseDataset("folder", 10);
  for (const std::string method : {"ng", "chan-vese", "hsv"}) {
    const fs::path out = dir / ("track_" + method + ".csv");
    std::vector<std::string> args = {"track", (dir / "frames").string(), "--method", method, "--out", out.string()};
    if (method == "hsv") args.insert(args.end(), {"--hsv-rect", "75,55,10,10"});
    RunSoftbench(args);
    EXPECT_EQ(dataset::ReadTrack(out, 10).frames.size(), 10u) << method;
  }
}

TEST(VisionCliTest, SaysThatCloseIsIgnoredWithoutGridPoints) {
  const fs::path dir = vision::testing::MakeEllipseDataset("close_ignored", 6);
  ::testing::internal::CaptureStderr();
  RunSoftbench({"track", dir.string(), "--close", "5", "--out", (dir / "a.csv").string()});
  EXPECT_THAT(::testing::internal::GetCapturedStderr(),
              HasSubstr("warning: --close 5 is ignored: grid points are not tracked"));
  ::testing::internal::CaptureStderr();
  RunSoftbench({"track", dir.string(), "--grid", "on", "--close", "5", "--out", (dir / "b.csv").string()});
  EXPECT_THAT(::testing::internal::GetCapturedStderr(), Not(HasSubstr("--close")));
}

TEST(VisionCliTest, TrackReadsAVideoFile) {
  const fs::path dir = vision::testing::MakeEllipseDataset("video", 12);
  const fs::path video = dir / "clip.avi";
  {
    cv::VideoWriter writer(video.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 30, {160, 120});
    ASSERT_TRUE(writer.isOpened());
    for (int i = 0; i < 12; ++i) writer.write(cv::imread(dataset::DatasetPaths{dir}.Frame(i).string()));
  }
  const fs::path out = dir / "video_track.csv";
  RunSoftbench({"track", video.string(), "--out", out.string()});
  const dataset::Track t = dataset::ReadTrack(out, 12);
  for (const auto& f : t.frames) EXPECT_NE(f.status, dataset::TrackStatus::kLost);
}

TEST(VisionCliTest, EvalReportsTheTablesAndWritesJson) {
  const fs::path dir = vision::testing::MakeEllipseDataset("eval", 60);
  const fs::path json = dir / "eval.json";
  const std::string out = RunSoftbench(
      {"eval", dir.string(), "--json", json.string(), "--overlay", (dir / "overlay").string()});
  EXPECT_THAT(out, HasSubstr("segmentation error E (eq. 1)"));
  EXPECT_THAT(out, HasSubstr("Chan-Vese"));
  EXPECT_THAT(out, HasSubstr("per-marker error (px)"));
  std::ifstream in(json);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_LT(j["segmentation"]["E_proposed"].get<double>(), 0.01);
  EXPECT_LT(j["segmentation"]["E_classical_hsv"].get<double>(), 0.05);
  EXPECT_LT(j["tracking"]["ng"]["hausdorff_mean_px"].get<double>(), 2.0);
  EXPECT_LT(j["tracking"]["chan_vese"]["hausdorff_mean_px"].get<double>(), 2.0);
  EXPECT_EQ(j["tracking"]["ng"]["order_swap_frames"].get<int>(), 0);
  EXPECT_LT(j["markers"]["mean_px"].get<double>(), 3.0);
  EXPECT_TRUE(fs::exists(dir / "overlay" / "000059.png"));
  EXPECT_TRUE(fs::exists(dir / "overlay" / "trajectories.png"));
}

TEST(VisionCliTest, EvalScoresAGivenTrack) {
  const fs::path dir = vision::testing::MakeEllipseDataset("eval_track", 20);
  RunSoftbench({"track", dir.string()});
  const std::string out = RunSoftbench({"eval", dir.string(), "--track", "track.csv", "--no-chan-vese"});
  EXPECT_THAT(out, HasSubstr("mean Hausdorff (px)"));
  EXPECT_THAT(ErrorOf({"eval", dir.string(), "--track", "track.csv", "--contour-nodes", "999"}),
              HasSubstr("--contour-nodes = 999, expected at most the track's"));
}

TEST(VisionCliTest, TrackAddsGridNodesOnAGriddedDataset) {
  EllipseScene base;
  base.a = base.b = 40;
  base.grid = true;  // dataset.json has_grid: --grid auto turns grid tracking on
  const fs::path dir = vision::testing::MakeEllipseDataset("grid", 8, base);
  const std::string out = RunSoftbench({"track", dir.string()});
  const dataset::Track t = dataset::ReadTrack(dir / "track.csv", 8);
  EXPECT_THAT(out, ::testing::Not(HasSubstr(", 0 grid)")));
  const std::string off = RunSoftbench({"track", dir.string(), "--grid", "off", "--out", (dir / "off.csv").string()});
  EXPECT_THAT(off, HasSubstr(", 0 grid)"));
  EXPECT_GT(t.node_count, dataset::ReadTrack(dir / "off.csv", 8).node_count);
}

TEST(VisionCliTest, EvalKeepsGridNodesOutOfTheContour) {
  EllipseScene base{/*size=*/{200, 150}, /*centre=*/{100, 75}, /*a=*/55, /*b=*/40};
  base.exponent = 6;
  base.grid = true;
  const fs::path dir = vision::testing::MakeEllipseDataset("grid_eval", 20, base);
  const fs::path json = dir / "eval.json";
  RunSoftbench({"eval", dir.string(), "--json", json.string(), "--no-chan-vese"});
  std::ifstream in(json);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_LT(j["tracking"]["ng"]["contour_nodes"].get<int>(), j["tracking"]["ng"]["nodes"].get<int>());
  EXPECT_LT(j["tracking"]["ng"]["hausdorff_mean_px"].get<double>(), 2.0);
  EXPECT_EQ(j["tracking"]["ng"]["order_swap_frames"].get<int>(), 0);
  // The same from track.csv, with the roles found from the exact contour.
  RunSoftbench({"track", dir.string()});
  RunSoftbench({"eval", dir.string(), "--track", "track.csv", "--json", json.string(), "--no-chan-vese"});
  std::ifstream in2(json);
  const nlohmann::json k = nlohmann::json::parse(in2);
  EXPECT_EQ(k["tracking"]["ng"]["order_swap_frames"].get<int>(), 0);
  EXPECT_LT(k["tracking"]["ng"]["hausdorff_mean_px"].get<double>(), 2.0);
}

TEST(VisionCliTest, ReportsAVanishedObjectAsLostFrames) {
  const fs::path dir = vision::testing::MakeEllipseDataset("vanish", 12, {}, [](int i, EllipseScene* s) {
    if (i == 5 || i == 6) s->colour = s->background;  // the object is gone for two frames
  });
  RunSoftbench({"track", dir.string()});
  const dataset::Track t = dataset::ReadTrack(dir / "track.csv", 12);
  EXPECT_EQ(t.frames[5].status, dataset::TrackStatus::kLost);
  EXPECT_EQ(t.frames[6].status, dataset::TrackStatus::kLost);
  EXPECT_NE(t.frames[7].status, dataset::TrackStatus::kLost);
}

TEST(VisionCliTest, RejectsBadInputsWithClearMessages) {
  EXPECT_THAT(ErrorOf({"track", "/nonexistent/softbench_input"}), HasSubstr("no such file or folder"));
  const fs::path empty = fs::temp_directory_path() / ("softbench_vision_empty_" + std::to_string(::getpid()));
  fs::remove_all(empty);
  vision::testing::RemoveAtExit(empty);
  fs::create_directories(empty);
  EXPECT_THAT(ErrorOf({"track", empty.string()}), HasSubstr("folder holds no PNG or JPEG images"));
  std::ofstream(empty / "clip.avi") << "not a video";
  EXPECT_THAT(ErrorOf({"track", (empty / "clip.avi").string()}), HasSubstr("clip.avi"));

  // Frames of changing size.
  const fs::path sizes = vision::testing::MakeEllipseDataset("sizes", 4);
  cv::imwrite((sizes / "frames" / "000002.png").string(), cv::Mat(100, 160, CV_8UC3, cv::Scalar(0, 0, 0)));
  EXPECT_THAT(ErrorOf({"track", sizes.string()}), HasSubstr("000002.png): 160x100, expected 160x120 like frame 0"));

  // An unreadable frame.
  std::ofstream(sizes / "frames" / "000002.png") << "garbage";
  EXPECT_THAT(ErrorOf({"track", sizes.string()}), HasSubstr("000002.png): cannot read the image"));

  // No object colour in the first frame.
  const fs::path dark = vision::testing::MakeEllipseDataset("dark", 3, {}, [](int, EllipseScene* s) {
    s->colour = s->background;
  });
  EXPECT_THAT(ErrorOf({"track", dark.string()}), HasSubstr("no object colour found"));

  // Flags.
  EXPECT_THAT(ErrorOf({"track", sizes.string(), "--tolerance", "0.1,0.2"}),
              HasSubstr("--tolerance = '0.1,0.2': expected 3 comma-separated values"));
  EXPECT_THAT(ErrorOf({"track", (sizes / "frames").string(), "--method", "hsv"}),
              HasSubstr("needs --hsv-rect x,y,w,h"));
  EXPECT_THAT(ErrorOf({"eval", (sizes / "frames").string()}), HasSubstr("not a dataset folder"));
}

}  // namespace
}  // namespace softbench::apps
