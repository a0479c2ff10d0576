// Interrupted and resumed dataset writing, in-process: a run stopped after its first frame and resumed
// gives the bytes of an uninterrupted run; a finished one is left alone; a staging folder whose saved
// rows the replay does not reproduce is refused rather than continued.
#include "sim/dataset_writer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/atomic_output.h"
#include "common/content_hash.h"
#include "common/error.h"
#include "sim/mujoco_errors.h"

namespace softbench::sim {
namespace {
namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

Scene ShortScene() {
  Scene s = LoadScene(ResolveScene("oval_ball", DefaultScenesDir()));
  s.render.width = 96;
  s.render.height = 72;
  s.render.frames = 8;
  return s;
}

GenerateOptions Options(const std::string& name) {
  GenerateOptions o;
  o.out_dir = fs::temp_directory_path() / ("softbench_writer_test_" + name);
  fs::remove_all(o.out_dir);
  fs::remove_all(AtomicOutputDir::ResumableStaging(o.out_dir));
  o.seed = 9;
  o.progress = false;
  o.run_id = "test";
  return o;
}

TEST(DatasetWriterTest, StoppedRunResumesToTheBytesOfAnUninterruptedOne) {
  const Scene scene = ShortScene();
  const GenerateOptions ref = Options("ref");
  ASSERT_EQ(GenerateDataset(scene, ref).status, GenerateStatus::kComplete);

  // Asked to stop from the start: the first frame is saved, nothing else.
  GenerateOptions o = Options("stopped");
  const std::atomic<bool> stop{true};
  o.stop = &stop;
  const GenerateSummary s = GenerateDataset(scene, o);
  EXPECT_EQ(s.status, GenerateStatus::kInterrupted);
  EXPECT_EQ(s.frames, 1);
  EXPECT_FALSE(fs::exists(o.out_dir));
  EXPECT_TRUE(fs::exists(s.staging / "resume.json"));

  // Resumed: frame 0 is replayed without rendering, frames 1.. rendered; same bytes as the reference.
  o.stop = nullptr;
  o.resume = true;
  const GenerateSummary r = GenerateDataset(scene, o);
  EXPECT_EQ(r.status, GenerateStatus::kComplete);
  EXPECT_EQ(r.resumed_from, 1);
  EXPECT_EQ(HashFolder(o.out_dir), HashFolder(ref.out_dir));
  EXPECT_FALSE(fs::exists(o.out_dir / "resume.json"));
  EXPECT_EQ(GenerateDataset(scene, o).status, GenerateStatus::kAlreadyComplete);

  // A resume of another seed onto the complete dataset is refused and changes nothing.
  o.seed = 10;
  EXPECT_THROW(GenerateDataset(scene, o), InputError);
  EXPECT_EQ(HashFolder(o.out_dir), HashFolder(ref.out_dir));
}

TEST(DatasetWriterTest, ReplayThatDoesNotReproduceTheSavedRowsIsRefused) {
  const Scene scene = ShortScene();
  GenerateOptions o = Options("diverged");
  const std::atomic<bool> stop{true};
  o.stop = &stop;
  const fs::path staging = GenerateDataset(scene, o).staging;
  // Tamper with the saved sensor row, keeping its length (the checkpoint's byte count).
  std::string sensors = ReadFile(staging / "sensors.csv");
  sensors[sensors.size() - 2] = sensors[sensors.size() - 2] == '1' ? '2' : '1';
  WriteFileAtomically(staging / "sensors.csv", sensors);
  o.stop = nullptr;
  o.resume = true;
  EXPECT_THAT([&] { GenerateDataset(scene, o); }, ThrowsMessage<SimulationError>(HasSubstr("did not reproduce")));
  EXPECT_FALSE(fs::exists(o.out_dir));
  EXPECT_FALSE(fs::exists(staging)) << "an interrupted run this build cannot continue is removed";
}

TEST(DatasetWriterTest, WithoutResumeALeftoverRunIsDiscarded) {
  const Scene scene = ShortScene();
  GenerateOptions o = Options("discarded");
  const std::atomic<bool> stop{true};
  o.stop = &stop;
  ASSERT_EQ(GenerateDataset(scene, o).status, GenerateStatus::kInterrupted);
  o.stop = nullptr;
  const GenerateSummary fresh = GenerateDataset(scene, o);
  EXPECT_EQ(fresh.status, GenerateStatus::kComplete);
  EXPECT_EQ(fresh.discarded_frames, 1);
  EXPECT_EQ(fresh.resumed_from, 0);
}

}  // namespace
}  // namespace softbench::sim
