#include "dataset/manifest.h"

#include <algorithm>
#include <fstream>
#include <set>

#include "common/atomic_output.h"
#include "common/content_hash.h"
#include "common/error.h"

namespace softbench::dataset {
namespace fs = std::filesystem;
namespace {

bool IsHex64(const std::string& s) {
  return s.size() == 64 && std::all_of(s.begin(), s.end(), [](char c) {
           return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
         });
}

// A path that stays inside the dataset: relative, no "..", no empty parts.
bool IsInsidePath(const std::string& p) {
  if (p.empty() || p.front() == '/') return false;
  for (const auto& part : fs::path(p)) {
    if (part == ".." || part == "." || part.empty()) return false;
  }
  return true;
}

// Files every dataset of `info` holds (relative paths), beyond what its manifest lists: the layout
// of DatasetPaths, taken relative to the dataset's root.
std::vector<std::string> RequiredFiles(const DatasetInfo& info) {
  const DatasetPaths relative{""};
  std::vector<fs::path> files = {relative.Info(), relative.Sensors()};
  for (int f = 0; f < info.frame_count; ++f) files.push_back(relative.Frame(f));
  if (info.has_truth) {
    for (int f = 0; f < info.frame_count; ++f) {
      files.push_back(relative.Mask(f));
      files.push_back(relative.Silhouette(f));
    }
    for (const fs::path& csv : {relative.Contours(), relative.Markers(), relative.Grid(), relative.State()}) {
      files.push_back(csv);
    }
  }
  std::vector<std::string> names;
  for (const fs::path& f : files) names.push_back(f.generic_string());
  return names;
}

}  // namespace

std::string ManifestLine(const std::string& relative_path, const std::string& sha256_hex) {
  return sha256_hex + "  " + relative_path + "\n";
}

std::vector<ManifestEntry> ParseManifest(const std::string& text, const std::string& source) {
  std::vector<ManifestEntry> entries;
  std::set<std::string> seen;
  size_t at = 0;
  for (int line = 1; at < text.size(); ++line) {
    const size_t end = std::min(text.find('\n', at), text.size());
    const std::string row = text.substr(at, end - at);
    at = end + 1;
    const std::string where = source + " line " + std::to_string(line);
    if (row.size() < 67 || row.compare(64, 2, "  ") != 0 || !IsHex64(row.substr(0, 64))) {
      throw InputError(where + ": expected 'SHA256  PATH' (64 lowercase hex digits, two spaces, a path)");
    }
    ManifestEntry e{row.substr(66), row.substr(0, 64)};
    if (!IsInsidePath(e.path)) throw InputError(where + ": path '" + e.path + "' is not inside the dataset");
    if (!seen.insert(e.path).second) throw InputError(where + ": " + e.path + " listed twice");
    entries.push_back(std::move(e));
  }
  return entries;
}

std::string Sha256OfFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot open (missing or unreadable)");
  Sha256 h;
  std::vector<char> chunk(1 << 16);
  while (in.read(chunk.data(), static_cast<std::streamsize>(chunk.size())) || in.gcount() > 0) {
    h.Update(chunk.data(), static_cast<size_t>(in.gcount()));
  }
  if (in.bad()) throw InputError(path.string() + ": read failed");
  return h.HexDigest();
}

std::string ManifestCheck::Problems() const {
  std::string text;
  auto list = [&](const char* label, const std::vector<std::string>& files, const char* why) {
    if (files.empty()) return;
    if (!text.empty()) text += "; ";
    text += label;
    for (size_t i = 0; i < files.size(); ++i) text += (i ? ", " : " ") + files[i];
    text += why;
  };
  list("missing:", missing, "");
  list("damaged:", damaged, " (SHA-256 differs from manifest.sha256)");
  return text;
}

ManifestCheck CheckEntries(const fs::path& root, const std::vector<ManifestEntry>& entries) {
  ManifestCheck check;
  for (const ManifestEntry& e : entries) {
    ++check.checked;
    std::error_code ec;
    if (!fs::is_regular_file(root / e.path, ec)) {
      check.missing.push_back(e.path);
      continue;
    }
    std::string hash;
    try {
      hash = Sha256OfFile(root / e.path);
    } catch (const InputError&) {
      check.missing.push_back(e.path);  // there but unreadable: as good as missing
      continue;
    }
    if (hash != e.sha256) check.damaged.push_back(e.path);
  }
  return check;
}

ManifestCheck VerifyDataset(const fs::path& root) {
  std::error_code ec;
  if (!fs::is_directory(root, ec)) throw InputError(root.string() + ": not a folder (expected a dataset folder)");
  const fs::path manifest = root / kManifestFile;
  if (!fs::is_regular_file(manifest, ec)) {
    throw InputError(manifest.string() + ": no such file (not a dataset, or one written before softbench recorded "
                     "the SHA-256 of its files: regenerate it)");
  }
  const std::vector<ManifestEntry> entries = ParseManifest(ReadFile(manifest), manifest.string());
  ManifestCheck check = CheckEntries(root, entries);

  // The manifest must cover the whole dataset, as its dataset.json describes it (when that is intact).
  std::set<std::string> listed;
  for (const ManifestEntry& e : entries) listed.insert(e.path);
  const bool info_ok = listed.count("dataset.json") && fs::is_regular_file(root / "dataset.json", ec) &&
                       std::find(check.damaged.begin(), check.damaged.end(), "dataset.json") == check.damaged.end();
  if (!info_ok) {
    if (!listed.count("dataset.json")) check.missing.push_back("dataset.json");
  } else {
    const DatasetInfo info = ReadInfo(root / "dataset.json");
    for (const std::string& f : RequiredFiles(info)) {
      if (!listed.count(f)) check.missing.push_back(f);
    }
  }

  // Files nobody listed: notes (a track.csv or overlay put in the dataset later is normal); the
  // output marker is softbench's own bookkeeping, written when the folder is committed.
  for (fs::recursive_directory_iterator it(root, ec), end; !ec && it != end; it.increment(ec)) {
    if (!it->is_regular_file()) continue;
    const std::string rel = fs::relative(it->path(), root).generic_string();
    if (rel != kManifestFile && rel != kOutputMarkerFile && !listed.count(rel)) check.unlisted.push_back(rel);
  }
  std::sort(check.unlisted.begin(), check.unlisted.end());
  return check;
}

}  // namespace softbench::dataset
