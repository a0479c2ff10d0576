#include "common/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <system_error>

#include "common/error.h"

namespace softbench {
namespace fs = std::filesystem;

namespace {

// Closes a descriptor on every path out of ReadFile.
struct FdCloser {
  int fd;
  ~FdCloser() {
    if (fd >= 0) close(fd);
  }
};

}  // namespace

std::string ByteLimitText(std::uintmax_t bytes) {
  return bytes >= (std::uintmax_t{1} << 20) ? std::to_string(bytes >> 20) + " MiB" : std::to_string(bytes) + " bytes";
}

std::string ReadFile(const fs::path& path, std::uintmax_t max_bytes) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(path.string() + ": is a folder, expected a file");
  // O_NONBLOCK: opening a FIFO without a writer would otherwise wait forever.
  const FdCloser in{open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
  if (in.fd < 0) throw InputError(path.string() + ": cannot open (missing or unreadable)");
  // The type is checked on the open descriptor, so the file cannot be swapped after the check.
  struct stat st {};
  if (fstat(in.fd, &st) != 0) throw InputError(path.string() + ": cannot open (missing or unreadable)");
  if (!S_ISREG(st.st_mode)) {
    throw InputError(path.string() + ": not a regular file (a device, pipe or socket), expected a file");
  }
  const auto too_large = [&] {
    return InputError(path.string() + ": larger than " + ByteLimitText(max_bytes) + ", the limit for this kind of file");
  };
  if (static_cast<std::uintmax_t>(st.st_size) > max_bytes) throw too_large();
  // Read to the end, never past the limit (the file may grow while it is read).
  std::string text;
  text.reserve(static_cast<size_t>(st.st_size));
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = read(in.fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError(path.string() + ": read failed (" + std::system_category().message(errno) + ")");
    if (n == 0) break;
    if (text.size() + static_cast<size_t>(n) > max_bytes) throw too_large();
    text.append(buffer, static_cast<size_t>(n));
  }
  return text;
}

}  // namespace softbench
