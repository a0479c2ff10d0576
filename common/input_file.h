#pragma once
// Bounded reading of input files: every reader of a file named by a user or found in a dataset goes
// through ReadFile, so a device, a FIFO or a file larger than its kind can be (/dev/zero as a scene,
// a 10 GB "model") is refused with a one-line error instead of being read until memory runs out.
#include <cstdint>
#include <filesystem>
#include <string>

namespace softbench {

// Size limits per kind of file; far above anything softbench writes (a 1500-frame 640x480 track.csv
// is ~10 MB, a model a few MB), below what would exhaust memory (a CSV table holds ~8 bytes per
// character of its file once parsed).
inline constexpr std::uintmax_t kMaxJsonFileBytes = std::uintmax_t{64} << 20;   // scene, dataset.json, model, suite
inline constexpr std::uintmax_t kMaxDataFileBytes = std::uintmax_t{256} << 20;  // CSV tables, images

// Reads a whole regular file of at most `max_bytes`. Throws InputError naming the file when it is
// missing or unreadable, a folder, not a regular file (device, FIFO, socket), or larger than the limit.
std::string ReadFile(const std::filesystem::path& path, std::uintmax_t max_bytes = kMaxDataFileBytes);

// The "N MiB" wording of a limit, for messages.
std::string ByteLimitText(std::uintmax_t bytes);

}  // namespace softbench
