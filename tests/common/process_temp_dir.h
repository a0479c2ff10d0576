#pragma once
// A folder under the temp dir private to this test process (other build trees may run the same tests
// at the same time): `prefix` followed by the process id; removed with all it holds when destroyed.
#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace softbench {

class ProcessTempDir {
 public:
  explicit ProcessTempDir(const std::string& prefix)
      : path_(std::filesystem::temp_directory_path() / (prefix + std::to_string(getpid()))) {}
  ~ProcessTempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ProcessTempDir(const ProcessTempDir&) = delete;
  ProcessTempDir& operator=(const ProcessTempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace softbench
