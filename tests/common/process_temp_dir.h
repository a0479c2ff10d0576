#pragma once
// The tests' temporary folders, each private to this test process (other build trees may run the same
// tests at the same time) and removed with all it holds when destroyed (common/temporary_folder.h).
//   ProcessFolder(prefix): the path `prefix` followed by the process id, EmptyFolder: (re)made empty;
//   ProcessTempDir: that folder, not made;
//   FreshProcessTempDir: the same, made empty at once;
//   TempDirTest: a fixture whose every test gets its own empty folder dir_.
#include <unistd.h>

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "common/temporary_folder.h"

namespace softbench {

inline std::filesystem::path ProcessFolder(const std::string& prefix) {
  return std::filesystem::temp_directory_path() / (prefix + std::to_string(getpid()));
}

inline void EmptyFolder(const std::filesystem::path& dir) {
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
}

class ProcessTempDir : public RemovedFolder {
 public:
  explicit ProcessTempDir(const std::string& prefix) : RemovedFolder(ProcessFolder(prefix)) {}
};

class FreshProcessTempDir : public ProcessTempDir {
 public:
  explicit FreshProcessTempDir(const std::string& prefix) : ProcessTempDir(prefix) { EmptyFolder(path()); }
};

// dir_ is softbench_SUITE_TEST_PID (e.g. softbench_InputTest_ReadFileRefuses..._4242), empty when the
// test starts and removed when it ends; a fixture derives from it, or is it (using MyTest = TempDirTest).
class TempDirTest : public ::testing::Test {
 protected:
  const FreshProcessTempDir temp_{FolderPrefix()};
  const std::filesystem::path& dir_ = temp_.path();

 private:
  static std::string FolderPrefix() {
    const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string prefix = std::string("softbench_") + test->test_suite_name() + "_" + test->name() + "_";
    for (char& c : prefix) {
      if (c == '/') c = '_';  // parameterized suites and tests
    }
    return prefix;
  }
};

}  // namespace softbench
