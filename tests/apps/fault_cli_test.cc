// Determinism and faults through the real program: the same generate twice gives the same hash and
// the same track twice the same track.csv bytes; generate, track and train killed mid-run (SIGINT,
// SIGKILL) never leave a file that looks complete, and rerunning (generate: --resume) gives exactly
// what an uninterrupted run gives.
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
using Clock = std::chrono::steady_clock;

// Scratch paths of the running test, removed when it passes (kept for a look when it fails).
fs::path Scratch(const std::string& name) { return ScratchPath("softbench_fault_cli_", name); }

class FaultCliTest : public ScratchTest {};

CliRun Softbench(const std::string& args) { return RunSoftbench(args, Scratch("log.txt")); }

// generate at 160×120; 30 frames take a few seconds, long enough to be caught mid-run.
std::string Generate(int frames) {
  return "generate --quiet --scene round_ball --size 160x120 --seed 3 --frames " + std::to_string(frames);
}
const std::string kGenerate = Generate(30);

TEST_F(FaultCliTest, SameGenerateTwiceGivesTheSameHash) {
  const fs::path a = Scratch("a"), b = Scratch("b");
  ASSERT_EQ(Softbench(Generate(6) + " --out " + a.string()).exit_code, 0);
  ASSERT_EQ(Softbench(Generate(6) + " --out " + b.string()).exit_code, 0);
  EXPECT_EQ(HashFolder(a), HashFolder(b));
}

// Starts `kGenerate` into `out`, signals it once it has saved at least 5 frames, and returns how it
// ended; the child's output goes to `log`.
ChildExit InterruptGenerate(const fs::path& out, int signo, const fs::path& log) {
  ChildProcess child(kGenerate + " --out " + out.string(), log);
  EXPECT_TRUE(child.WaitFor([&] { return FramesSaved(out) >= 5; }, std::chrono::seconds(120))) << ReadFile(log);
  child.Signal(signo);
  return child.Wait();
}

TEST_F(FaultCliTest, GenerateStoppedBySigintOrKilledBySigkillResumesByteIdentical) {
  const fs::path ref = Scratch("ref"), out = Scratch("out"), log = Scratch("child.log");
  ASSERT_EQ(Softbench(kGenerate + " --out " + ref.string()).exit_code, 0);
  const std::string reference = HashFolder(ref);

  // SIGINT: a clean stop, exit code 130, the command to finish; no dataset folder.
  const ChildExit stopped = InterruptGenerate(out, SIGINT, log);
  EXPECT_TRUE(stopped.exited);
  EXPECT_EQ(stopped.exit_code, 130);
  EXPECT_THAT(ReadFile(log), HasSubstr("interrupted: "));
  EXPECT_THAT(ReadFile(log), HasSubstr(" --resume"));
  EXPECT_FALSE(fs::exists(out)) << "an interrupted run must not leave a dataset folder";
  const int saved = FramesSaved(out);
  EXPECT_GE(saved, 5);
  EXPECT_LT(saved, 30);
  // Resuming it with other options is refused and keeps it; with the same options finishes it.
  const CliRun other = Softbench(kGenerate + " --fps 25 --resume --out " + out.string());
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_THAT(other.output, HasSubstr("holds an interrupted run of other inputs"));
  EXPECT_EQ(FramesSaved(out), saved);
  const CliRun resumed = Softbench(kGenerate + " --resume --out " + out.string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_THAT(resumed.output, HasSubstr("resumed at frame " + std::to_string(saved)));
  EXPECT_EQ(HashFolder(out), reference);
  EXPECT_FALSE(fs::exists(AtomicOutputDir::ResumableStaging(out)));
  // Resuming a complete dataset does nothing.
  const CliRun again = Softbench(kGenerate + " --resume --out " + out.string());
  EXPECT_EQ(again.exit_code, 0);
  EXPECT_THAT(again.output, HasSubstr("complete already"));

  // SIGKILL: no chance to clean up; still no dataset.json, and --resume finishes it.
  fs::remove_all(out);
  const ChildExit killed = InterruptGenerate(out, SIGKILL, log);
  EXPECT_EQ(killed.signal, SIGKILL);
  EXPECT_FALSE(fs::exists(out / "dataset.json"));
  const CliRun after_kill = Softbench(kGenerate + " --resume --out " + out.string());
  ASSERT_EQ(after_kill.exit_code, 0) << after_kill.output;
  EXPECT_THAT(after_kill.output, HasSubstr("resumed at frame"));
  EXPECT_EQ(HashFolder(out), reference);
}

TEST_F(FaultCliTest, ResumeWithNothingToResumeInANonEmptyFolderIsBadInput) {
  const fs::path out = Scratch("out");
  fs::create_directories(out);
  WriteFileAtomically(out / "notes.txt", "mine");
  const CliRun r = Softbench(kGenerate + " --resume --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("error: --resume: output folder " + out.string() + " is not empty and there is no"));
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1);
  EXPECT_EQ(ReadFile(out / "notes.txt"), "mine");
}

// Runs `args` uninterrupted (the reference, timed), then twice more killed half-way (SIGINT, then
// SIGKILL): each time `output` must not exist afterwards, and a rerun must give the same `content`.
void KillMidRunThenRerun(const std::string& args, const fs::path& output,
                         const std::function<std::string(const fs::path&)>& content) {
  const auto start = Clock::now();
  const CliRun ref = Softbench(args);
  ASSERT_EQ(ref.exit_code, 0) << ref.output;
  const auto took = Clock::now() - start;
  const std::string reference = content(output);
  const fs::path log = Scratch("child.log");
  for (int signo : {SIGINT, SIGKILL}) {
    fs::remove(output);
    // Kill at half the reference time; if that was too late (the run was done), try earlier.
    bool killed = false;
    for (double fraction : {0.5, 0.3, 0.15}) {
      ChildProcess child(args, log);
      std::this_thread::sleep_for(std::chrono::duration_cast<std::chrono::milliseconds>(took * fraction));
      child.Signal(signo);
      const ChildExit e = child.Wait();
      // A command that handles SIGINT stops cleanly with 128 + signal; one that does not dies of it.
      const bool stopped = e.exited && e.exit_code == 128 + signo;
      if (e.exited && !stopped) {
        ASSERT_EQ(e.exit_code, 0) << ReadFile(log);
        fs::remove(output);
        continue;
      }
      if (!stopped) {
        EXPECT_EQ(e.signal, signo);
      }
      killed = true;
      break;
    }
    ASSERT_TRUE(killed) << "never caught the run mid-way";
    EXPECT_FALSE(fs::exists(output)) << output << " after signal " << signo;
    if (signo == SIGINT) {
      // Nothing half-written left behind either, not even the hidden temporary file.
      for (const auto& entry : fs::directory_iterator(output.parent_path())) {
        EXPECT_NE(entry.path().filename().string().rfind("." + output.filename().string(), 0), 0u)
            << entry.path() << " left after SIGINT";
      }
    }
    const CliRun rerun = Softbench(args);
    ASSERT_EQ(rerun.exit_code, 0) << rerun.output;
    EXPECT_EQ(content(output), reference) << "rerun after signal " << signo;
  }
}

TEST_F(FaultCliTest, TrackAndTrainKilledMidRunLeaveNoOutputAndRerunTheSame) {
  const fs::path data = Scratch("data");
  ASSERT_EQ(Softbench(Generate(30) + " --out " + data.string()).exit_code, 0);
  // track: deterministic (twice the same bytes), and a killed one leaves no track.csv.
  const fs::path first = Scratch("first.csv"), track = Scratch("track.csv");
  ASSERT_EQ(Softbench("track " + data.string() + " --out " + first.string()).exit_code, 0);
  KillMidRunThenRerun("track " + data.string() + " --out " + track.string(), track,
                      [](const fs::path& p) { return ReadFile(p); });
  EXPECT_EQ(ReadFile(track), ReadFile(first)) << "track twice must give the same bytes";

  // train: a killed one leaves no model file; the rerun's model equals the uninterrupted one's
  // (but for its wall-clock training time).
  const fs::path model = Scratch("model.json");
  auto content = [](const fs::path& p) {
    nlohmann::json j = nlohmann::json::parse(ReadFile(p));
    j["training"].erase("seconds");
    return j.dump();
  };
  KillMidRunThenRerun("train " + data.string() + " --track " + first.string() +
                          " --epochs 3000 --goal 0 --early-stop 0 --out " + model.string(),
                      model, content);
}

}  // namespace
}  // namespace softbench
