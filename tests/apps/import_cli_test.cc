// Real recordings as first-class inputs, through the real program. A synthetic "recording" is made
// from a simulated dataset (its frames renamed without zero padding, truth/ left behind, a sensor CSV
// with the columns a real hand logs), then imported, tracked, trained on and predicted from. Videos:
// one whole, one cut short (a damaged file that lost frames), which must not pass silently.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <regex>
#include <sstream>

#include "common/atomic_output.h"
#include "common/csv.h"
#include "dataset/dataset.h"
#include "tests/apps/cli_runner.h"
#include "tests/apps/scratch_paths.h"

namespace softbench {
namespace {
namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

constexpr int kFrames = 60;  // two squeezes of round_ball begin: the tracked contour moves

fs::path Scratch(const std::string& name) { return ScratchPath("softbench_import_cli_", name); }

CliRun Softbench(const std::string& args) { return RunSoftbench(args, Scratch("log.txt")); }

// The simulated dataset the recordings are made from: made once for all tests of this file.
const fs::path& Simulated() {
  static const fs::path ds = [] {
    const fs::path p = fs::temp_directory_path() / ("softbench_import_cli_sim_" + std::to_string(getpid()));
    fs::remove_all(p);
    const CliRun r = RunSoftbench("generate --quiet --scene round_ball --size 160x120 --seed 2 --frames " +
                                      std::to_string(kFrames) + " --out " + p.string(),
                                  p.string() + ".log");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return p;
  }();
  return ds;
}

class ImportCliTest : public ScratchTest {
 protected:
  static void TearDownTestSuite() {
    fs::remove_all(Simulated());
    fs::remove(Simulated().string() + ".log");
  }
};

// The simulated frames as a camera would name them: frame0.png … frame23.png (no zero padding, so
// a plain name sort would put frame10 right after frame1).
fs::path UnpaddedFrames(const std::string& name) {
  const fs::path dir = Scratch(name);
  fs::create_directories(dir);
  for (int f = 0; f < kFrames; ++f) {
    fs::copy_file(dataset::DatasetPaths{Simulated()}.Frame(f), dir / ("frame" + std::to_string(f) + ".png"));
  }
  return dir;
}

// A sensor CSV as a hand logs it: the required columns only, in another order, `rows` rows.
fs::path SensorCsv(const std::string& name, int rows = kFrames) {
  const auto samples = dataset::ReadSensors(dataset::DatasetPaths{Simulated()}.Sensors(), kFrames);
  std::string csv = "f1,f2,f3,p1,p2,p3\n";
  for (int r = 0; r < rows; ++r) {
    const dataset::SensorSample& s = samples[r % kFrames];
    for (double v : {s.strain_counts[0], s.strain_counts[1], s.strain_counts[2], s.finger_counts[0],
                     s.finger_counts[1], s.finger_counts[2]}) {
      csv += FormatCsvNumber(v) + ",";
    }
    csv.back() = '\n';
  }
  const fs::path p = Scratch(name);
  WriteFileAtomically(p, csv);
  return p;
}

// The simulated frames as an MJPEG AVI.
fs::path Video(const std::string& name) {
  const fs::path p = Scratch(name);
  cv::VideoWriter writer(p.string(), cv::CAP_FFMPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 30, {160, 120});
  EXPECT_TRUE(writer.isOpened());
  for (int f = 0; f < kFrames; ++f) writer.write(cv::imread(dataset::DatasetPaths{Simulated()}.Frame(f).string()));
  writer.release();
  return p;
}

TEST_F(ImportCliTest, AFolderImportsInNaturalOrderThenTracksTrainsAndPredicts) {
  const fs::path frames = UnpaddedFrames("frames"), rec = Scratch("rec"), db = Scratch("models_db");
  CliRun r = Softbench("import " + frames.string() + " --sensors " + SensorCsv("s.csv").string() +
                       " --fps 30 --object ball --out " + rec.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr(rec.string() + ": 60 frames 160x120 at 30 fps, recording without truth/"));

  // The dataset layout without truth/; frame 10 is the camera's frame10 (not frame2's neighbour in a
  // name sort): re-encoded with generate's settings from the same pixels, it has the same bytes.
  const dataset::DatasetInfo info = dataset::ReadInfo(rec / "dataset.json");
  EXPECT_FALSE(info.has_truth);
  EXPECT_EQ(info.frame_count, kFrames);
  EXPECT_EQ(info.object, "ball");
  EXPECT_FALSE(fs::exists(rec / "truth"));
  for (int f : {2, 10, 23}) {
    EXPECT_EQ(ReadFile(dataset::DatasetPaths{rec}.Frame(f)), ReadFile(dataset::DatasetPaths{Simulated()}.Frame(f))) << f;
  }
  const auto sensors = dataset::ReadSensors(rec / "sensors.csv", kFrames);
  constexpr double kCsvDigits = 1e-9;  // CSV numbers keep 9 significant digits (docs/dataset.md)
  EXPECT_NEAR(sensors[10].time_s, 10 / 30.0, kCsvDigits);
  EXPECT_EQ(sensors[10].spread_counts, 0);
  EXPECT_EQ(Softbench("verify " + rec.string()).exit_code, 0);

  // track → train (into a model database folder that does not exist yet) → predict.
  r = Softbench("track " + rec.string() + " --out " + (rec / "track.csv").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = Softbench("train " + rec.string() + " --track " + (rec / "track.csv").string() +
                " --hidden 4 --epochs 30 --out " + (db / "ball.json").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_TRUE(fs::is_regular_file(db / "ball.json"));
  r = Softbench("predict " + (db / "ball.json").string() + " --p " + FormatCsvNumber(sensors[12].finger_counts[0]) +
                "," + FormatCsvNumber(sensors[12].finger_counts[1]) + "," +
                FormatCsvNumber(sensors[12].finger_counts[2]) + " --f " +
                FormatCsvNumber(sensors[12].strain_counts[0]) + "," + FormatCsvNumber(sensors[12].strain_counts[1]) +
                "," + FormatCsvNumber(sensors[12].strain_counts[2]));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("node,x,y"));

  // Every command that needs the simulator's truth says so in one line.
  for (const std::string cmd : {"eval", "check", "sheet"}) {
    r = Softbench(cmd + " " + rec.string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_EQ(r.output, "error: " + rec.string() + " is a recording without truth/: " + cmd +
                            " needs the simulator's ground truth (docs/dataset.md)\n");
  }
}

TEST_F(ImportCliTest, AnUnpaddedFolderTracksInNaturalOrder) {
  const fs::path frames = UnpaddedFrames("frames"), a = Scratch("a.csv"), b = Scratch("b.csv");
  ASSERT_EQ(Softbench("track " + Simulated().string() + " --out " + a.string()).exit_code, 0);
  ASSERT_EQ(Softbench("track " + frames.string() + " --out " + b.string()).exit_code, 0);
  EXPECT_EQ(ReadFile(a), ReadFile(b));
}

TEST_F(ImportCliTest, ASensorCsvOfAnotherLengthIsAnErrorNamingBothInputs) {
  const fs::path frames = UnpaddedFrames("frames"), csv = SensorCsv("s.csv", kFrames - 1), rec = Scratch("rec");
  const CliRun r = Softbench("import " + frames.string() + " --sensors " + csv.string() + " --fps 30 --out " + rec.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.output, "error: " + csv.string() + " has " + std::to_string(kFrames - 1) + " rows, " + frames.string() +
                          " has " + std::to_string(kFrames) + " frames (one sensor row per frame, docs/dataset.md)\n");
  EXPECT_FALSE(fs::exists(rec));
}

TEST_F(ImportCliTest, AVideoImportsWithOneSensorRowPerFrame) {
  const fs::path rec = Scratch("rec"), clip = Video("clip.avi");
  const CliRun r = Softbench("import " + clip.string() + " --sensors " + SensorCsv("s.csv").string() +
                             " --fps 30 --out " + rec.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(dataset::ReadInfo(rec / "dataset.json").frame_count, kFrames);
  EXPECT_EQ(dataset::ReadInfo(rec / "dataset.json").object, clip.stem().string());  // no --object: the file's name
  EXPECT_EQ(Softbench("track " + rec.string()).exit_code, 0);
}

// A video cut to 2/3 of its length keeps its header's frame count: the lost frames are named.
TEST_F(ImportCliTest, ADamagedVideoIsAnErrorUnlessGapsAreAllowed) {
  const fs::path clip = Video("cut.avi");
  const uintmax_t size = fs::file_size(clip);
  fs::resize_file(clip, size * 2 / 3);
  const fs::path csv = SensorCsv("s.csv"), rec = Scratch("rec");

  CliRun r = Softbench("track " + clip.string() + " --out " + Scratch("t.csv").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("error: " + clip.string() + ": damaged video, frames "));
  EXPECT_THAT(r.output, HasSubstr(".." + std::to_string(kFrames - 1) + " missing (the video ends after frame "));
  EXPECT_FALSE(fs::exists(Scratch("t.csv")));
  r = Softbench("import " + clip.string() + " --sensors " + csv.string() + " --fps 30 --out " + rec.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("--allow-gaps goes on with the frames that remain"));
  EXPECT_FALSE(fs::exists(rec));

  // Allowed: the frames that remain, each with its own sensor row, and a warning naming the lost ones.
  r = Softbench("import " + clip.string() + " --sensors " + csv.string() + " --fps 30 --allow-gaps --out " + rec.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("warning: " + clip.string() + ": damaged video, frames "));
  const int kept = dataset::ReadInfo(rec / "dataset.json").frame_count;
  EXPECT_GT(kept, 0);
  EXPECT_LT(kept, kFrames);
  const auto sensors = dataset::ReadSensors(rec / "sensors.csv", kept);
  const auto original = dataset::ReadSensors(dataset::DatasetPaths{Simulated()}.Sensors(), kFrames);
  EXPECT_EQ(sensors.back().finger_counts, original[kept - 1].finger_counts);
  r = Softbench("track " + clip.string() + " --allow-gaps --out " + Scratch("t.csv").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("numbers the frames that remain"));
}

// Bytes zeroed inside the stream: the demuxer resyncs past them and numbers the packets after it as
// if nothing were lost; the container's index names the frame that was.
TEST_F(ImportCliTest, AFrameLostInsideAVideoIsNamedAndItsSensorRowLeftOut) {
  const fs::path clip = Video("mid.avi"), csv = SensorCsv("s.csv"), rec = Scratch("rec");
  std::string bytes = ReadFile(clip);
  std::fill(bytes.begin() + bytes.size() * 2 / 5, bytes.begin() + bytes.size() * 2 / 5 + 3000, '\0');
  WriteFileAtomically(clip, bytes);
  CliRun r = Softbench("import " + clip.string() + " --sensors " + csv.string() + " --fps 30 --out " + rec.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.output, m, std::regex("damaged video, frame ([0-9]+) missing \\(decoding jumped from "
                                                        "frame ([0-9]+) to frame ([0-9]+)\\)")))
      << r.output;
  const int lost = std::stoi(m[1]);
  EXPECT_GT(lost, 0);
  EXPECT_LT(lost, kFrames - 1);
  r = Softbench("import " + clip.string() + " --sensors " + csv.string() + " --fps 30 --allow-gaps --out " + rec.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto sensors = dataset::ReadSensors(rec / "sensors.csv", kFrames - 1);
  const auto original = dataset::ReadSensors(dataset::DatasetPaths{Simulated()}.Sensors(), kFrames);
  for (int f = 0; f < kFrames - 1; ++f) {
    const int source = f < lost ? f : f + 1;  // the rows after the lost frame move up by one
    EXPECT_EQ(sensors[f].finger_counts, original[source].finger_counts) << f;
    EXPECT_EQ(sensors[f].strain_counts, original[source].strain_counts) << f;
  }
}

}  // namespace
}  // namespace softbench
