#pragma once
// Writing outputs so that nothing half-written ever looks complete: everything goes into a hidden
// temporary sibling first and is renamed into place only when complete (rename is atomic on POSIX).
#include <cstdio>
#include <filesystem>
#include <string>

#include "common/input_file.h"  // ReadFile, which callers of this header have always had

namespace softbench {

// Where an AtomicOutputDir stages its work.
enum class StagingMode {
  kPrivate,    // ".NAME.tmp-PID": private to this process, always removed unless committed
  kResumable,  // ".NAME.partial": found again by a later process (resume); locked while in use
};

// Every output folder softbench writes holds this file; `--force` replaces only folders that do, so a
// mistyped --out never deletes a folder of the user's (a dataset, a home folder).
inline constexpr const char* kOutputMarkerFile = ".softbench-output";

// A dataset-like output folder. The constructor checks that `final_dir` may be written (its parent
// exists and is writable; it is absent or empty, or `force` is set and it holds kOutputMarkerFile) and
// creates the temporary folder; Commit() writes the marker and replaces `final_dir` by it. Destroyed without Commit(), it removes the temporary folder and
// leaves `final_dir` exactly as it was (kResumable: unless Keep() was called). Throws InputError
// naming the folder and the problem, also when another process holds the kResumable staging folder.
class AtomicOutputDir {
 public:
  AtomicOutputDir(std::filesystem::path final_dir, bool force, StagingMode mode = StagingMode::kPrivate);
  ~AtomicOutputDir();
  AtomicOutputDir(const AtomicOutputDir&) = delete;
  AtomicOutputDir& operator=(const AtomicOutputDir&) = delete;

  // Where to write while the work is in progress.
  const std::filesystem::path& staging() const { return staging_; }
  const std::filesystem::path& final_dir() const { return final_dir_; }
  void Commit();

  // kResumable: the staging folder existed already (left by an interrupted run); its files are kept.
  bool found_existing() const { return found_existing_; }
  // Deletes everything inside the staging folder (to start over rather than continue).
  void ClearStaging();
  // kResumable: leave the staging folder for a later run when destroyed without Commit().
  void Keep() { keep_ = true; }

  // The staging folder a kResumable AtomicOutputDir uses for `final_dir`: PARENT/.NAME.partial.
  static std::filesystem::path ResumableStaging(const std::filesystem::path& final_dir);

 private:
  std::filesystem::path final_dir_;
  std::filesystem::path staging_;
  StagingMode mode_;
  bool committed_ = false;
  bool found_existing_ = false;
  bool keep_ = false;
  int lock_fd_ = -1;  // kResumable: the staging folder, flock()ed against a second writer
};

// A file written piece by piece (a long run streams its results instead of holding them): the pieces go
// to a hidden temporary sibling, which Commit() renames to `path`. Destroyed without Commit() (an
// error, Ctrl-C), it removes the temporary file and leaves `path` as it was. Throws InputError naming
// `path` when it cannot be opened, written or renamed.
class AtomicFileWriter {
 public:
  explicit AtomicFileWriter(std::filesystem::path path);
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  void Write(const std::string& piece);
  void Commit();

 private:
  std::filesystem::path path_;
  std::filesystem::path temporary_;
  std::FILE* file_ = nullptr;
  bool committed_ = false;
};

// Writes `contents` to `path` through a temporary file in the same folder and a rename.
// Throws InputError naming the file when it cannot be written.
void WriteFileAtomically(const std::filesystem::path& path, const std::string& contents);

}  // namespace softbench
