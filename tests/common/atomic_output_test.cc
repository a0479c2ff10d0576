#include "common/atomic_output.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "common/error.h"
#include "tests/common/matchers.h"
#include "tests/common/process_temp_dir.h"

namespace softbench {
namespace {
namespace fs = std::filesystem;

class AtomicOutputTest : public TempDirTest {};

TEST_F(AtomicOutputTest, CommitMovesStagingIntoPlace) {
  const fs::path out = dir_ / "ds";
  {
    AtomicOutputDir dir(out, false);
    std::ofstream(dir.staging() / "a.txt") << "x";
    EXPECT_FALSE(fs::exists(out));
    dir.Commit();
  }
  EXPECT_TRUE(fs::exists(out / "a.txt"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(AtomicOutputTest, AbandonedWriteLeavesNothing) {
  const fs::path out = dir_ / "ds";
  {
    AtomicOutputDir dir(out, false);
    std::ofstream(dir.staging() / "a.txt") << "x";
  }
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(AtomicOutputTest, RefusesNonEmptyWithoutForceAndKeepsIt) {
  const fs::path out = dir_ / "ds";
  fs::create_directories(out);
  std::ofstream(out / "keep.txt") << "old";
  EXPECT_THAT([&] { AtomicOutputDir dir(out, false); },
              ThrowsMessage<InputError>(HasSubstr("exists and is not empty (use --force")));
  EXPECT_TRUE(fs::exists(out / "keep.txt"));
  // Not written by softbench: --force does not replace it either.
  EXPECT_THAT([&] { AtomicOutputDir dir(out, true); },
              ThrowsMessage<InputError>(HasSubstr("not written by softbench (no .softbench-output in it)")));
  EXPECT_TRUE(fs::exists(out / "keep.txt"));
}

TEST_F(AtomicOutputTest, ForceReplacesAFolderWithTheMarkerThatCommitWrites) {
  const fs::path out = dir_ / "ds";
  {
    AtomicOutputDir first(out, false);
    std::ofstream(first.staging() / "old.txt") << "old";
    first.Commit();
  }
  EXPECT_TRUE(fs::is_regular_file(out / kOutputMarkerFile));
  AtomicOutputDir forced(out, true);
  forced.Commit();
  EXPECT_FALSE(fs::exists(out / "old.txt"));
  EXPECT_TRUE(fs::is_regular_file(out / kOutputMarkerFile));
}

TEST_F(AtomicOutputTest, RefusesMissingParent) {
  EXPECT_THAT([&] { AtomicOutputDir dir(dir_ / "no" / "such" / "ds", false); },
              ThrowsMessage<InputError>(HasSubstr("does not exist")));
}

TEST_F(AtomicOutputTest, WriteFileAtomicallyReplacesContents) {
  const fs::path f = dir_ / "f.txt";
  WriteFileAtomically(f, "one");
  WriteFileAtomically(f, "two");
  EXPECT_EQ(ReadFile(f), "two");
  EXPECT_THROW(ReadFile(dir_ / "missing.txt"), InputError);
}

// A writer killed between writing its temporary file and renaming it (a checkpoint at the moment of
// a SIGKILL) leaves ".NAME.tmp-PID" in the staging folder; the resumed run must not commit it.
TEST_F(AtomicOutputTest, ResumingRemovesTemporariesOfAKilledWriterAndKeepsTheRest) {
  const fs::path out = dir_ / "ds";
  const fs::path staging = AtomicOutputDir::ResumableStaging(out);
  fs::create_directories(staging / "frames");
  for (const fs::path& f : {staging / ".resume.json.tmp-7372", staging / "frames" / ".000003.png.tmp-12",
                            staging / "resume.json", staging / "frames" / "000002.png", staging / ".hidden",
                            staging / "notes.tmp-5", staging / ".odd.tmp-x"}) {
    std::ofstream(f) << "x";
  }
  AtomicOutputDir dir(out, false, StagingMode::kResumable);
  ASSERT_TRUE(dir.found_existing());
  EXPECT_FALSE(fs::exists(staging / ".resume.json.tmp-7372"));
  EXPECT_FALSE(fs::exists(staging / "frames" / ".000003.png.tmp-12"));
  for (const fs::path& kept : {staging / "resume.json", staging / "frames" / "000002.png", staging / ".hidden",
                               staging / "notes.tmp-5", staging / ".odd.tmp-x"}) {
    EXPECT_TRUE(fs::exists(kept)) << kept;
  }
}

TEST_F(AtomicOutputTest, ResumableStagingIsKeptOnRequestAndFoundAgain) {
  const fs::path out = dir_ / "ds";
  const fs::path staging = AtomicOutputDir::ResumableStaging(out);
  EXPECT_EQ(staging, dir_ / ".ds.partial");
  {
    AtomicOutputDir dir(out, false, StagingMode::kResumable);
    EXPECT_FALSE(dir.found_existing());
    WriteFileAtomically(dir.staging() / "part.txt", "half");
    // A second writer of the same folder is refused while the first holds the lock.
    EXPECT_THAT([&] { AtomicOutputDir second(out, false, StagingMode::kResumable); },
                ThrowsMessage<InputError>(HasSubstr("another process is writing it")));
    dir.Keep();
  }
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(ReadFile(staging / "part.txt"), "half");
  {
    AtomicOutputDir dir(out, false, StagingMode::kResumable);
    EXPECT_TRUE(dir.found_existing());
    dir.ClearStaging();
    EXPECT_TRUE(fs::is_empty(dir.staging()));
    WriteFileAtomically(dir.staging() / "done.txt", "all");
    dir.Commit();
  }
  EXPECT_EQ(ReadFile(out / "done.txt"), "all");
  EXPECT_FALSE(fs::exists(staging));
  {
    AtomicOutputDir dir(dir_ / "other", false, StagingMode::kResumable);  // not kept: removed
  }
  EXPECT_FALSE(fs::exists(AtomicOutputDir::ResumableStaging(dir_ / "other")));
}

}  // namespace
}  // namespace softbench
