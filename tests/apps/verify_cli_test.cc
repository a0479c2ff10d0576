// Integrity through the real program: every dataset carries manifest.sha256; `verify` lists missing
// and damaged files (exit 1) and refuses what it cannot read (exit 2); `generate --resume` refuses a
// staging folder whose saved frames were deleted or damaged; `sweep-merge` fails a damaged job.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "common/atomic_output.h"
#include "common/content_hash.h"
#include "tests/apps/child_process.h"
#include "tests/apps/cli_runner.h"
#include "tests/apps/dataset_fixtures.h"
#include "tests/apps/scratch_paths.h"

namespace softbench {
namespace {
namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

fs::path Scratch(const std::string& name) { return ScratchPath("softbench_verify_cli_", name); }

class VerifyCliTest : public ScratchTest {};

CliRun Softbench(const std::string& args) { return RunSoftbench(args, Scratch("log.txt")); }

// What `verify DIR` printed, expecting exit code `exit_code`.
std::string VerifyOutput(const fs::path& dir, int exit_code) {
  const CliRun r = Softbench("verify " + dir.string());
  EXPECT_EQ(r.exit_code, exit_code) << r.output;
  return r.output;
}

std::string Generate(int frames) {
  return "generate --quiet --scene round_ball --size 160x120 --seed 5 --frames " + std::to_string(frames);
}

// Flips one byte in the middle of a file (same size: only its hash can tell).
void Damage(const fs::path& p) {
  std::string bytes = ReadFile(p);
  bytes[bytes.size() / 2] ^= 0x5a;
  WriteFileAtomically(p, bytes);
}

TEST_F(VerifyCliTest, AGeneratedDatasetVerifiesAndItsManifestIsSha256sumFormat) {
  const fs::path ds = Scratch("ds");
  ASSERT_EQ(Softbench(Generate(4) + " --out " + ds.string()).exit_code, 0);
  const std::string manifest = ReadFile(ds / "manifest.sha256");
  for (const char* f : {"frames/000003.png", "truth/mask/000000.png", "truth/silhouette/000003.png", "sensors.csv",
                        "truth/contours.csv", "truth/markers.csv", "truth/grid.csv", "truth/state.csv", "dataset.json"}) {
    EXPECT_THAT(manifest, HasSubstr("  " + std::string(f) + "\n")) << f;
  }
  EXPECT_THAT(VerifyOutput(ds, 0), HasSubstr("18 files checked, all as written"));
  // The same file checks without softbench (coreutils).
  const std::string cmd = "cd " + ds.string() + " && sha256sum --quiet -c manifest.sha256 >/dev/null 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
  // A file added later (a track.csv) is a note, not damage.
  WriteFileAtomically(ds / "track.csv", "frame,node,x,y,status\n");
  EXPECT_THAT(VerifyOutput(ds, 0), HasSubstr("note: 1 file(s) not in the manifest (added later?), e.g. track.csv"));
}

TEST_F(VerifyCliTest, ListsMissingAndDamagedFilesByNameWithExitCode1) {
  const fs::path ds = Scratch("ds");
  ASSERT_EQ(Softbench(Generate(4) + " --out " + ds.string()).exit_code, 0);
  fs::remove(ds / "frames" / "000002.png");
  Damage(ds / "truth" / "mask" / "000001.png");
  Damage(ds / "sensors.csv");
  const std::string out = VerifyOutput(ds, 1);
  EXPECT_THAT(out, HasSubstr("missing  frames/000002.png\n"));
  EXPECT_THAT(out, HasSubstr("damaged  truth/mask/000001.png (SHA-256 differs from manifest.sha256)\n"));
  EXPECT_THAT(out, HasSubstr("damaged  sensors.csv"));
  EXPECT_THAT(out, HasSubstr("error: " + ds.string() + ": 3 file(s) missing or damaged (listed above)"));
}

TEST_F(VerifyCliTest, AManifestThatLeavesOutAFrameIsMissingThatFrame) {
  const fs::path ds = Scratch("ds");
  ASSERT_EQ(Softbench(Generate(3) + " --out " + ds.string()).exit_code, 0);
  std::string manifest = ReadFile(ds / "manifest.sha256");
  const size_t at = manifest.find("  frames/000001.png\n");
  ASSERT_NE(at, std::string::npos);
  const size_t begin = manifest.rfind('\n', at) + 1;
  manifest.erase(begin, at + std::string("  frames/000001.png\n").size() - begin);
  WriteFileAtomically(ds / "manifest.sha256", manifest);
  EXPECT_THAT(VerifyOutput(ds, 1), HasSubstr("missing  frames/000001.png\n"));
}

TEST_F(VerifyCliTest, UnreadableInputIsExitCode2) {
  const fs::path ds = Scratch("ds");
  ASSERT_EQ(Softbench(Generate(2) + " --out " + ds.string()).exit_code, 0);
  WriteFileAtomically(ds / "manifest.sha256", "not a manifest\n");
  EXPECT_THAT(VerifyOutput(ds, 2), HasSubstr("manifest.sha256 line 1: expected 'SHA256  PATH'"));
  fs::remove(ds / "manifest.sha256");
  EXPECT_THAT(VerifyOutput(ds, 2), HasSubstr("manifest.sha256: no such file"));
  VerifyOutput(Scratch("nothing"), 2);
}

// An interrupted run whose saved frame was deleted (or damaged) must not resume into a dataset
// that lacks it: the resume is refused, naming the file.
TEST_F(VerifyCliTest, ResumeRefusesAStagingFolderWithADeletedOrDamagedFrame) {
  for (const bool remove : {true, false}) {
    SCOPED_TRACE(remove ? "deleted" : "damaged");
    const fs::path out = Scratch(remove ? "deleted" : "damaged"), log = Scratch("child.log");
    {
      ChildProcess child(Generate(30) + " --out " + out.string(), log);
      ASSERT_TRUE(child.WaitFor([&] { return FramesSaved(out) >= 4; }, std::chrono::seconds(120))) << ReadFile(log);
      child.Signal(SIGINT);
      const ChildExit e = child.Wait();
      ASSERT_EQ(e.exit_code, 130) << ReadFile(log);
    }
    const fs::path frame = AtomicOutputDir::ResumableStaging(out) / "frames" / "000002.png";
    if (remove) {
      fs::remove(frame);
    } else {
      Damage(frame);
    }
    const CliRun r = Softbench(Generate(30) + " --resume --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_THAT(r.output, HasSubstr(std::string(remove ? "missing: " : "damaged: ") + "frames/000002.png"));
    EXPECT_THAT(r.output, HasSubstr("rerun without --resume"));
    EXPECT_FALSE(fs::exists(out / "dataset.json"));
    // Rerun without --resume: a complete, verified dataset.
    ASSERT_EQ(Softbench(Generate(30) + " --out " + out.string()).exit_code, 0);
    EXPECT_EQ(Softbench("verify " + out.string()).exit_code, 0);
  }
}

TEST_F(VerifyCliTest, SweepMergeFailsAJobWithADamagedFrame) {
  const fs::path dir = Scratch("sweep"), sweep = Scratch("sweep.json");
  WriteFileAtomically(sweep, R"({"scenes": ["round_ball"], "seeds": [1, 2], "frames": 3, "size": "160x120"})");
  ASSERT_EQ(Softbench("generate --quiet --sweep " + sweep.string() + " --out " + dir.string()).exit_code, 0);
  ASSERT_EQ(Softbench("sweep-merge " + dir.string()).exit_code, 0);
  fs::remove(dir / "index.json");
  std::string job;  // the seed-2 job's folder, SCENE_fFORCE_lDRIFT_s2
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.size() > 3 && name.compare(name.size() - 3, 3, "_s2") == 0) job = name;
  }
  ASSERT_FALSE(job.empty());
  Damage(dir / job / "frames" / "000001.png");
  const CliRun r = Softbench("sweep-merge " + dir.string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr(job + ": damaged: frames/000001.png (SHA-256 differs from manifest.sha256)"));
  EXPECT_THAT(r.output, Not(HasSubstr("_s1: ")));
  EXPECT_FALSE(fs::exists(dir / "index.json"));
}

}  // namespace
}  // namespace softbench
