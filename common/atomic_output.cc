#include "common/atomic_output.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <system_error>
#include <vector>

#include "common/error.h"

namespace softbench {
namespace fs = std::filesystem;

namespace {

fs::path ParentOf(const fs::path& p) {
  const fs::path parent = fs::absolute(p).parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

fs::path TemporarySibling(const fs::path& p) {
  return ParentOf(p) / ("." + fs::absolute(p).filename().string() + ".tmp-" +
                        std::to_string(static_cast<long>(getpid())));
}

// True for a name TemporarySibling makes: ".NAME.tmp-PID".
bool IsTemporarySiblingName(const std::string& name) {
  const size_t at = name.rfind(".tmp-");
  if (name.size() < 2 || name[0] != '.' || at == std::string::npos || at < 2 || at + 5 == name.size()) return false;
  return name.find_first_not_of("0123456789", at + 5) == std::string::npos;
}

// Removes, below `dir`, the temporary files of writers that were killed before their rename (a
// checkpoint written at the moment of a SIGKILL): a resumed run would otherwise commit them.
void RemoveTemporarySiblings(const fs::path& dir) {
  std::error_code ec;
  std::vector<fs::path> stale;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    if (IsTemporarySiblingName(it->path().filename().string())) stale.push_back(it->path());
  }
  for (const fs::path& p : stale) fs::remove_all(p, ec);
}

}  // namespace

fs::path AtomicOutputDir::ResumableStaging(const fs::path& final_dir) {
  return ParentOf(final_dir) / ("." + fs::absolute(final_dir).filename().string() + ".partial");
}

AtomicOutputDir::AtomicOutputDir(fs::path final_dir, bool force, StagingMode mode)
    : final_dir_(std::move(final_dir)), mode_(mode) {
  std::error_code ec;
  if (final_dir_.empty()) throw InputError("output folder: empty path");
  const fs::path parent = ParentOf(final_dir_);
  if (!fs::is_directory(parent, ec)) {
    throw InputError("output folder " + final_dir_.string() + ": parent folder " + parent.string() +
                     " does not exist");
  }
  if (access(parent.c_str(), W_OK) != 0) {
    throw InputError("output folder " + final_dir_.string() + ": parent folder " + parent.string() +
                     " is not writable");
  }
  if (fs::exists(final_dir_, ec)) {
    if (!fs::is_directory(final_dir_, ec)) {
      throw InputError("output folder " + final_dir_.string() + ": exists and is not a folder");
    }
    if (!fs::is_empty(final_dir_, ec) && !force) {
      throw InputError("output folder " + final_dir_.string() +
                       ": exists and is not empty (use --force to replace it)");
    }
    if (!fs::is_empty(final_dir_, ec) && !fs::is_regular_file(final_dir_ / kOutputMarkerFile, ec)) {
      throw InputError("output folder " + final_dir_.string() + ": not written by softbench (no " +
                       kOutputMarkerFile + " in it), so --force does not replace it; remove it yourself or "
                       "choose another folder");
    }
  }
  if (mode_ == StagingMode::kPrivate) {
    staging_ = TemporarySibling(final_dir_);
    fs::remove_all(staging_, ec);
    if (!fs::create_directories(staging_, ec)) {
      throw InputError("output folder " + final_dir_.string() + ": cannot create " + staging_.string() +
                       ": " + ec.message());
    }
    return;
  }
  // Resumable: reuse a staging folder left behind, unless a live process holds its lock.
  staging_ = ResumableStaging(final_dir_);
  found_existing_ = fs::is_directory(staging_, ec);
  if (!found_existing_ && !fs::create_directories(staging_, ec)) {
    throw InputError("output folder " + final_dir_.string() + ": cannot create " + staging_.string() +
                     ": " + ec.message());
  }
  lock_fd_ = open(staging_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (lock_fd_ < 0 || flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    if (lock_fd_ >= 0) close(lock_fd_);
    lock_fd_ = -1;
    throw InputError("output folder " + final_dir_.string() + ": another process is writing it (" +
                     staging_.string() + " is locked)");
  }
  // The lock is ours, so no live writer is in there: what a killed one left half-written goes.
  if (found_existing_) RemoveTemporarySiblings(staging_);
}

AtomicOutputDir::~AtomicOutputDir() {
  if (!committed_ && !(mode_ == StagingMode::kResumable && keep_)) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
  if (lock_fd_ >= 0) close(lock_fd_);
}

void AtomicOutputDir::ClearStaging() {
  std::error_code ec;
  std::vector<fs::path> entries;
  for (const auto& entry : fs::directory_iterator(staging_, ec)) entries.push_back(entry.path());
  for (const fs::path& p : entries) fs::remove_all(p, ec);
  if (ec) throw InputError("output folder " + final_dir_.string() + ": cannot clear " + staging_.string() + ": " + ec.message());
}

void AtomicOutputDir::Commit() {
  std::error_code ec;
  // The marker goes in last, so a staging folder cleared on resume still ends up with it.
  WriteFileAtomically(staging_ / kOutputMarkerFile, "Written by softbench: --force may replace this folder.\n");
  // The old folder is moved aside first, so a crash between the two renames loses nothing.
  fs::path old;
  if (fs::exists(final_dir_, ec)) {
    old = TemporarySibling(final_dir_).string() + ".old";
    fs::remove_all(old, ec);
    fs::rename(final_dir_, old, ec);
    if (ec) throw InputError("output folder " + final_dir_.string() + ": cannot replace: " + ec.message());
  }
  fs::rename(staging_, final_dir_, ec);
  if (ec) throw InputError("output folder " + final_dir_.string() + ": cannot rename into place: " + ec.message());
  committed_ = true;
  if (!old.empty()) fs::remove_all(old, ec);
}

AtomicFileWriter::AtomicFileWriter(fs::path path) : path_(std::move(path)), temporary_(TemporarySibling(path_)) {
  file_ = std::fopen(temporary_.c_str(), "wb");
  if (file_ == nullptr) throw InputError(path_.string() + ": cannot open for writing");
}

AtomicFileWriter::~AtomicFileWriter() {
  if (file_ != nullptr) std::fclose(file_);
  if (!committed_) {
    std::error_code ec;
    fs::remove(temporary_, ec);
  }
}

void AtomicFileWriter::Write(const std::string& piece) {
  if (file_ == nullptr || std::fwrite(piece.data(), 1, piece.size(), file_) != piece.size()) {
    throw InputError(path_.string() + ": write failed");
  }
}

void AtomicFileWriter::Commit() {
  if (file_ == nullptr) throw InputError(path_.string() + ": write failed");
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!closed) throw InputError(path_.string() + ": write failed");
  std::error_code ec;
  fs::rename(temporary_, path_, ec);
  if (ec) throw InputError(path_.string() + ": cannot rename into place");
  committed_ = true;
}

void WriteFileAtomically(const fs::path& path, const std::string& contents) {
  AtomicFileWriter writer(path);
  writer.Write(contents);
  writer.Commit();
}

}  // namespace softbench
