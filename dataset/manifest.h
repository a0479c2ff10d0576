#pragma once
// manifest.sha256: the SHA-256 of every file of a dataset (docs/dataset.md, "Integrity"), one line
// per file in sha256sum's format ("HEX  RELATIVE/PATH"), so `sha256sum -c manifest.sha256` checks a
// dataset without softbench. Written by `generate` (streamed frame by frame, so `--resume` can check
// the frames already saved) and by `import`; checked by `--resume`, `sweep-merge` and `verify`.
#include <filesystem>
#include <string>
#include <vector>

#include "dataset/dataset.h"

namespace softbench::dataset {

inline constexpr const char* kManifestFile = "manifest.sha256";

// One line of the manifest: a file relative to the dataset root ('/'-separated) and its SHA-256.
struct ManifestEntry {
  std::string path;    // e.g. "frames/000003.png"
  std::string sha256;  // 64 lowercase hex digits
};

// "HEX  PATH\n".
std::string ManifestLine(const std::string& relative_path, const std::string& sha256_hex);

// Parses a manifest's text; throws InputError naming `source` and the line when a line is not
// "64 hex digits, two spaces, a relative path inside the dataset" or a path is listed twice.
std::vector<ManifestEntry> ParseManifest(const std::string& text, const std::string& source);

// What checking a dataset against its manifest found. Paths are relative to the dataset root.
struct ManifestCheck {
  int checked = 0;                    // files listed and compared
  std::vector<std::string> missing;   // listed but absent, or a file the dataset needs but not listed
  std::vector<std::string> damaged;   // present, but its SHA-256 differs from the manifest's
  std::vector<std::string> unlisted;  // present but not listed (e.g. a track.csv put there later)
  bool ok() const { return missing.empty() && damaged.empty(); }
  // "missing: frames/000003.png; damaged: truth/mask/000004.png (SHA-256 differs from manifest.sha256)"
  std::string Problems() const;
};

// Compares every listed file under `root` with its hash.
ManifestCheck CheckEntries(const std::filesystem::path& root, const std::vector<ManifestEntry>& entries);

// Checks a whole dataset: reads ROOT/manifest.sha256 (InputError when absent or malformed), checks
// every listed file, then that it lists every file the dataset needs: dataset.json, sensors.csv,
// each frame of dataset.json's frame_count and, unless it is a recording, the truth files.
ManifestCheck VerifyDataset(const std::filesystem::path& root);

// The SHA-256 of a file, hex. Throws InputError naming it when it cannot be read.
std::string Sha256OfFile(const std::filesystem::path& path);

}  // namespace softbench::dataset
