#pragma once
// Scratch paths for the tests that run the real program: one per (process, test, name) under the temp
// dir, removed with their resumable staging folders when the test passes (kept for a look when it
// fails).
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/atomic_output.h"

namespace softbench {

// Scratch paths of the running test.
inline std::vector<std::filesystem::path>& ScratchPaths() {
  static std::vector<std::filesystem::path> paths;
  return paths;
}

// A fresh path `prefix`PID_TEST_`name` (nothing there, nor at its staging folder), removed after the
// test by ScratchTest.
inline std::filesystem::path ScratchPath(const std::string& prefix, const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path p = fs::temp_directory_path() /
                     (prefix + std::to_string(getpid()) + "_" +
                      ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" + name);
  fs::remove_all(p);
  fs::remove_all(AtomicOutputDir::ResumableStaging(p));
  ScratchPaths().push_back(p);
  return p;
}

// A fixture that removes the test's scratch paths when it passes.
class ScratchTest : public ::testing::Test {
 protected:
  void TearDown() override {
    if (HasFailure()) return;
    for (const std::filesystem::path& p : ScratchPaths()) {
      std::filesystem::remove_all(p);
      std::filesystem::remove_all(AtomicOutputDir::ResumableStaging(p));
    }
    ScratchPaths().clear();
  }
};

}  // namespace softbench
