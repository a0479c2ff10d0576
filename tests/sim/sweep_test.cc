// Sweep files: expansion order, folder names, shards and bad input (no simulation: fast).
#include "sim/sweep.h"

#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/atomic_output.h"
#include "common/error.h"

namespace softbench::sim {
namespace {
namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// A file private to the running test: ctest runs this binary's tests in parallel.
fs::path WriteSweep(const std::string& name, const std::string& json) {
  const fs::path p = fs::temp_directory_path() /
                     ("softbench_sweep_test_" + std::to_string(getpid()) + "_" +
                      ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" + name + ".json");
  WriteFileAtomically(p, json);
  return p;
}

std::string LoadError(const std::string& json) {
  try {
    LoadSweep(WriteSweep("bad", json), DefaultScenesDir());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SweepTest, ExpandsScenesForcesDriftsAndSeedsInOrder) {
  const Sweep s = LoadSweep(WriteSweep("ok", R"({"scenes": ["round_ball", "oval_ball"], "seeds": {"first": 1, "count": 2},
      "force_levels": [1, 1.2], "lighting_drift": [0, 0.1], "frames": 15, "size": "160x120"})"),
                            DefaultScenesDir());
  ASSERT_EQ(s.jobs.size(), 16u);
  EXPECT_EQ(s.jobs[0].name, "round_ball_f1_l0_s1");
  EXPECT_EQ(s.jobs[1].name, "round_ball_f1_l0_s2");    // seeds innermost
  EXPECT_EQ(s.jobs[2].name, "round_ball_f1_l0.1_s1");  // then lighting drift
  EXPECT_EQ(s.jobs[4].name, "round_ball_f1.2_l0_s1");  // then force level
  EXPECT_EQ(s.jobs[8].name, "oval_ball_f1_l0_s1");     // scenes outermost
  for (size_t i = 0; i < s.jobs.size(); ++i) {
    EXPECT_EQ(s.jobs[i].index, static_cast<int>(i));
    EXPECT_EQ(s.jobs[i].frames, 15);
    EXPECT_EQ(s.jobs[i].width, 160);
    EXPECT_EQ(s.jobs[i].scene_sha256.size(), 64u);
  }
  const Scene job = JobScene(s.jobs[6]);  // round_ball, force 1.2, drift 0.1, seed 1
  EXPECT_DOUBLE_EQ(job.script.force_scale, 1.2);
  EXPECT_DOUBLE_EQ(job.lighting.drift_amplitude, 0.1);
  EXPECT_EQ(job.render.frames, 15);
  EXPECT_EQ(job.render.height, 120);
}

TEST(SweepTest, DefaultsAreTheScenesOwn) {
  const Sweep s = LoadSweep(WriteSweep("defaults", R"({"scenes": ["green_sponge"], "seeds": [4]})"), DefaultScenesDir());
  ASSERT_EQ(s.jobs.size(), 1u);
  const Scene scene = LoadScene(ResolveScene("green_sponge", DefaultScenesDir()));
  EXPECT_EQ(s.jobs[0].frames, scene.render.frames);
  EXPECT_EQ(s.jobs[0].width, scene.render.width);
  EXPECT_DOUBLE_EQ(s.jobs[0].force_level, 1.0);
  EXPECT_DOUBLE_EQ(s.jobs[0].lighting_drift, scene.lighting.drift_amplitude);
}

TEST(SweepTest, ShardsSplitJobsRoundRobin) {
  EXPECT_EQ(ParseShard("2/5").index, 2);
  EXPECT_EQ(ParseShard("2/5").count, 5);
  const Shard s = ParseShard("1/3");
  SweepJob j;
  int mine = 0;
  for (j.index = 0; j.index < 12; ++j.index) mine += s.Contains(j);
  EXPECT_EQ(mine, 4);
  j.index = 4;
  EXPECT_TRUE(s.Contains(j));
}

TEST(SweepTest, BadShardsAreOneClearMessage) {
  for (const char* bad : {"3/2", "0/0", "2/2", "-1/3", "a/b", "1", "1/2/3", ""}) {
    EXPECT_THAT([&] { ParseShard(bad); },
                ThrowsMessage<InputError>(HasSubstr(std::string("--shard ") + bad + ": expected")))
        << bad;
  }
}

TEST(SweepTest, MalformedSweepFilesNameTheFileAndField) {
  EXPECT_THAT(LoadError("{\"scenes\": [\"round_ball\""), HasSubstr("_bad.json: not valid JSON"));
  EXPECT_THAT(LoadError(R"({"seeds": [1]})"), HasSubstr(": scenes is missing"));
  EXPECT_THAT(LoadError(R"({"scenes": [], "seeds": [1]})"), HasSubstr("scenes = [], expected a non-empty array"));
  EXPECT_THAT(LoadError(R"({"scenes": ["round_ball"], "seeds": [1, -2]})"), HasSubstr("seeds[1] = -2, expected an integer >= 0"));
  EXPECT_THAT(LoadError(R"({"scenes": ["round_ball"], "seeds": [1, 1]})"), HasSubstr("seeds[1] = 1 is listed twice"));
  EXPECT_THAT(LoadError(R"({"scenes": ["round_ball"], "seeds": {"first": 1}})"), HasSubstr("seeds.count is missing"));
  EXPECT_THAT(LoadError(R"({"scenes": ["round_ball"], "seeds": [1], "colour": 1})"), HasSubstr("unknown field colour"));
  EXPECT_THAT(LoadError(R"({"scenes": ["round_ball"], "seeds": [1], "size": "160by120"})"),
              HasSubstr("size = \"160by120\", expected \"WIDTHxHEIGHT\""));
  EXPECT_THAT(LoadError(R"({"scenes": ["round_ball"], "seeds": [1], "force_levels": ["high"]})"),
              HasSubstr("force_levels[0] = \"high\", expected a number"));
  EXPECT_THAT(LoadError(R"({"scenes": ["square_ball"], "seeds": [1]})"), HasSubstr("scene 'square_ball': unknown scene"));
  EXPECT_THAT(LoadError(R"({"scenes": ["round_ball", "square_ball"], "seeds": [1]})"),
              HasSubstr("_bad.json: scenes[1]: scene 'square_ball': unknown scene"));
  EXPECT_THAT(LoadError(R"({"scenes": ["round_ball"], "seeds": [1], "frames": 4294967298})"),
              HasSubstr("_bad.json: frames = 4294967298, expected an integer"));
  EXPECT_THAT(LoadError(R"({"scenes": ["round_ball", "round_ball"], "seeds": [1]})"),
              HasSubstr("gives job round_ball_f1_l0_s1 twice"));
}

TEST(SweepTest, ImpossibleJobValuesAreCaughtBeforeAnyJobRuns) {
  EXPECT_THAT(LoadError(R"({"scenes": ["round_ball"], "seeds": [1], "force_levels": [1, 5]})"),
              HasSubstr("job round_ball_f5_l0_s1 (scene"));
  EXPECT_THAT(LoadError(R"({"scenes": ["round_ball"], "seeds": [1], "force_levels": [1, 5]})"),
              HasSubstr("script.force_scale = 5, expected in (0, 2]"));
  EXPECT_THAT(LoadError(R"({"scenes": ["round_ball"], "seeds": [1], "lighting_drift": [0.7]})"),
              HasSubstr("lighting.drift_amplitude = 0.7"));
  EXPECT_THAT(LoadError(R"({"scenes": ["round_ball"], "seeds": [1], "frames": 0})"), HasSubstr("render.frames = 0"));
  EXPECT_THAT(LoadError(R"({"scenes": ["round_ball"], "seeds": [1], "size": "2000x100"})"), HasSubstr("render.width = 2000"));
}

TEST(SweepTest, MergeOfAFolderWithoutAPlanIsBadInput) {
  const fs::path dir = fs::temp_directory_path() / "softbench_sweep_test_noplan";
  fs::remove_all(dir);
  fs::create_directories(dir);
  EXPECT_THAT([&] { MergeSweep(dir); },
              ThrowsMessage<InputError>(HasSubstr("softbench_sweep_test_noplan: no sweep.json")));
}

}  // namespace
}  // namespace softbench::sim
