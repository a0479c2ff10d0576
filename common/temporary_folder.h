#pragma once
// A private folder under the system's temporary folder for intermediate files, removed with all it
// holds when the object goes (also on an exception).
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>

#include "common/error.h"

namespace softbench {

class TemporaryFolder {
 public:
  // `prefix` names the folder's purpose, e.g. "softbench-gnuplot". Throws InputError when it cannot be made.
  explicit TemporaryFolder(const std::string& prefix) {
    std::string pattern = (std::filesystem::temp_directory_path() / (prefix + "-XXXXXX")).string();
    if (mkdtemp(pattern.data()) == nullptr) {
      throw InputError("cannot make a temporary folder in " + std::filesystem::temp_directory_path().string() + ": " +
                       std::strerror(errno));
    }
    path_ = pattern;
  }
  ~TemporaryFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace softbench
