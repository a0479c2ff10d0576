// Sweeps through the real program: a 12-job sweep run shard by shard with GNU parallel -j2 and merged
// gives the same datasets (same SHA-256 per job) as the same sweep run in one process; merge reports
// missing jobs; a job is the same dataset as the equivalent single generate; bad sweep input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "common/atomic_output.h"
#include "common/content_hash.h"
#include "tests/apps/cli_runner.h"
#include "tests/apps/scratch_paths.h"

namespace softbench {
namespace {
namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;

const std::string kProgram = std::string(SOFTBENCH_BINARY_DIR) + "/apps/softbench";

// Scratch paths of the running test, removed when it passes (kept for a look when it fails).
fs::path Scratch(const std::string& name) { return ScratchPath("softbench_sweep_cli_", name); }

class SweepCliTest : public ScratchTest {};

CliRun Softbench(const std::string& args) { return RunSoftbench(args, Scratch("log.txt")); }

// 3 scenes × 2 force levels × 2 seeds, 15 frames at 160×120.
fs::path TwelveJobSweep() {
  const fs::path p = Scratch("sweep.json");
  WriteFileAtomically(p, R"({"scenes": ["round_ball", "oval_ball", "yellow_sponge"], "force_levels": [1, 1.15],
                             "seeds": [1, 2], "lighting_drift": [0.1], "frames": 15, "size": "160x120"})");
  return p;
}

TEST_F(SweepCliTest, ParallelShardsGiveTheSameDatasetsAsOneByOne) {
  const fs::path sweep = TwelveJobSweep();
  const fs::path seq = Scratch("seq"), par = Scratch("par");

  // One by one, in one process.
  const CliRun one = Softbench("generate --quiet --sweep " + sweep.string() + " --out " + seq.string());
  ASSERT_EQ(one.exit_code, 0) << one.output;
  EXPECT_THAT(one.output, HasSubstr("12 of 12 jobs; 12 generated"));

  // Four shards, two at a time, with GNU parallel.
  const std::string cmd = "parallel -j2 --halt now,fail=1 " + kProgram + " generate --quiet --sweep " + sweep.string() +
                          " --shard {}/4 --out " + par.string() + " ::: 0 1 2 3 > " + Scratch("parallel.log").string() +
                          " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << ReadFile(Scratch("parallel.log"));

  // Merged, both index the same 12 datasets with the same hashes (index.json holds no paths).
  const CliRun merge_seq = Softbench("sweep-merge " + seq.string());
  ASSERT_EQ(merge_seq.exit_code, 0) << merge_seq.output;
  EXPECT_THAT(merge_seq.output, HasSubstr("12 of 12 jobs complete"));
  ASSERT_EQ(Softbench("sweep-merge " + par.string()).exit_code, 0);
  const nlohmann::json index = nlohmann::json::parse(ReadFile(seq / "index.json"));
  ASSERT_EQ(index["jobs"].size(), 12u);
  EXPECT_EQ(ReadFile(seq / "index.json"), ReadFile(par / "index.json"));
  for (const auto& job : index["jobs"]) {
    EXPECT_EQ(job["frame_count"], 15);
    EXPECT_EQ(HashFolder(par / job["folder"].get<std::string>()), job["sha256"]) << job["folder"];
  }
  // Different parameters, different datasets.
  std::set<std::string> hashes;
  for (const auto& job : index["jobs"]) hashes.insert(job["sha256"].get<std::string>());
  EXPECT_EQ(hashes.size(), 12u);

  // A job is the dataset of the equivalent single generate (its "command" in the index).
  const auto& job5 = index["jobs"][5];
  EXPECT_EQ(job5["name"], "oval_ball_f1_l0.1_s2");
  const fs::path single = Scratch("single");
  const std::string command = job5["command"].get<std::string>().substr(std::string("softbench ").size());
  ASSERT_EQ(Softbench(command + " --quiet --out " + single.string()).exit_code, 0);
  EXPECT_EQ(HashFolder(single), job5["sha256"]);

  // Resuming a finished sweep does nothing; a missing job fails the merge and is named.
  const CliRun again = Softbench("generate --quiet --sweep " + sweep.string() + " --resume --out " + seq.string());
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_THAT(again.output, HasSubstr("0 generated, 12 complete already"));
  fs::rename(seq / "round_ball_f1.15_l0.1_s2", Scratch("moved"));
  fs::remove(seq / "index.json");
  const CliRun missing = Softbench("sweep-merge " + seq.string());
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_THAT(missing.output, HasSubstr("job 3 round_ball_f1.15_l0.1_s2: missing"));
  EXPECT_THAT(missing.output, HasSubstr("1 of 12 jobs missing or incomplete"));
  EXPECT_FALSE(fs::exists(seq / "index.json"));
  // --resume redoes just that job.
  const CliRun redo = Softbench("generate --quiet --sweep " + sweep.string() + " --shard 3/4 --resume --out " + seq.string());
  ASSERT_EQ(redo.exit_code, 0) << redo.output;
  EXPECT_THAT(redo.output, HasSubstr("3 of 12 jobs; 1 generated, 2 complete already"));
  ASSERT_EQ(Softbench("sweep-merge " + seq.string()).exit_code, 0);
  EXPECT_EQ(ReadFile(seq / "index.json"), ReadFile(par / "index.json"));
}

TEST_F(SweepCliTest, BadSweepInputIsOneClearLine) {
  const fs::path sweep = TwelveJobSweep();
  const fs::path out = Scratch("out");
  struct Case {
    std::string args, expected;
  } cases[] = {
      {"--sweep " + sweep.string() + " --shard 3/2 --out " + out.string(), "error: --shard 3/2: expected 0 <= I < N"},
      {"--sweep " + sweep.string() + " --shard 0/0 --out " + out.string(), "error: --shard 0/0: expected 0 <= I < N"},
      {"--sweep " + sweep.string() + " --shard half --out " + out.string(), "error: --shard half: expected I/N"},
      {"--sweep " + sweep.string(), "error: --sweep needs --out DIR"},
      {"--sweep " + (out / "none.json").string() + " --out " + out.string(), "none.json: cannot open"},
      {"--shard 0/2 --out " + out.string(), "error: generate: --shard requires --sweep (see softbench generate --help)"},
      {"--sweep " + sweep.string() + " --scene oval_ball --out " + out.string(), "excludes"},
  };
  for (const Case& c : cases) {
    const CliRun r = Softbench("generate " + c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.output;
    EXPECT_THAT(r.output, HasSubstr(c.expected)) << c.args;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  }
  // A folder holding another sweep is refused before anything runs.
  fs::create_directories(out);
  WriteFileAtomically(out / "sweep.json", "{}");
  const CliRun other = Softbench("generate --sweep " + sweep.string() + " --out " + out.string());
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_THAT(other.output, HasSubstr("holds a different sweep"));
  EXPECT_EQ(Softbench("sweep-merge " + (out / "nothing").string()).exit_code, 2);
}

}  // namespace
}  // namespace softbench
