#pragma once
// Folders removed with all they hold when the object goes (also on an exception): RemovedFolder, for a
// path the caller chose, and TemporaryFolder, a private folder under the system's temporary folder for
// intermediate files.
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>
#include <utility>

#include "common/error.h"

namespace softbench {

// Owns `path` (made or not): removes it with all it holds when destroyed.
class RemovedFolder {
 public:
  explicit RemovedFolder(std::filesystem::path path) : path_(std::move(path)) {}
  ~RemovedFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  RemovedFolder(const RemovedFolder&) = delete;
  RemovedFolder& operator=(const RemovedFolder&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

class TemporaryFolder : public RemovedFolder {
 public:
  // `prefix` names the folder's purpose, e.g. "softbench-gnuplot". Throws InputError when it cannot be made.
  explicit TemporaryFolder(const std::string& prefix) : RemovedFolder(Make(prefix)) {}

 private:
  static std::filesystem::path Make(const std::string& prefix) {
    std::string pattern = (std::filesystem::temp_directory_path() / (prefix + "-XXXXXX")).string();
    if (mkdtemp(pattern.data()) == nullptr) {
      throw InputError("cannot make a temporary folder in " + std::filesystem::temp_directory_path().string() + ": " +
                       std::strerror(errno));
    }
    return pattern;
  }
};

}  // namespace softbench
