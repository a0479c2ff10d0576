#include "common/output_guard.h"

#include <unistd.h>

#include <algorithm>
#include <system_error>

#include "common/error.h"

namespace softbench {
namespace fs = std::filesystem;

namespace {

// Absolute, symbolic links of the existing part resolved, "." and ".." gone, no trailing separator.
fs::path Resolved(const fs::path& p) {
  std::error_code ec;
  fs::path r = fs::weakly_canonical(fs::absolute(p), ec);
  if (ec) r = fs::absolute(p).lexically_normal();
  if (r.has_filename() || r == r.root_path()) return r;
  return r.parent_path();
}

// True when `inner` is `outer` or lies below it, component by component.
bool IsWithin(const fs::path& inner, const fs::path& outer) {
  const auto mismatch = std::mismatch(outer.begin(), outer.end(), inner.begin(), inner.end());
  return mismatch.first == outer.end();
}

}  // namespace

void CheckOutputSparesInputs(const fs::path& output, const std::vector<fs::path>& inputs, const std::string& label) {
  const fs::path out = Resolved(output);
  for (const fs::path& input : inputs) {
    if (input.empty()) continue;
    const fs::path in = Resolved(input);
    const std::string prefix = label + " " + output.string() + ": ";
    const std::string why = " (a command never overwrites what it reads)";
    if (out == in) throw InputError(prefix + "is an input of this command, " + input.string() + why);
    if (IsWithin(in, out)) throw InputError(prefix + "holds the input " + input.string() + why);
    if (IsWithin(out, in)) throw InputError(prefix + "lies inside the input " + input.string() + why);
  }
}

bool IsSafePathComponent(const std::string& name) {
  if (name.empty() || name.size() > 100 || name[0] == '.') return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '.' ||
           c == '-';
  });
}

void CheckOutputsSpareInputs(const std::vector<NamedOutput>& outputs, const std::vector<fs::path>& inputs) {
  for (const NamedOutput& o : outputs) {
    if (!o.path.empty()) CheckOutputSparesInputs(o.path, inputs, o.label);
  }
}

void CheckOutputFilesWritable(const std::vector<NamedOutput>& outputs) {
  for (const NamedOutput& o : outputs) {
    if (o.path.empty()) continue;
    std::error_code ec;
    const fs::path folder = o.path.has_parent_path() ? o.path.parent_path() : fs::path(".");
    const std::string where = o.label + " " + o.path.string();
    if (fs::is_directory(o.path, ec)) throw InputError(where + ": is a folder, expected a file name");
    if (!fs::is_directory(folder, ec)) throw InputError(where + ": folder " + folder.string() + " does not exist");
    if (::access(folder.c_str(), W_OK) != 0) {
      throw InputError(where + ": folder " + folder.string() + " is not writable");
    }
  }
}

std::string WrittenLine(const std::vector<NamedOutput>& outputs) {
  std::string line;
  for (const NamedOutput& o : outputs) {
    if (!o.path.empty()) line += (line.empty() ? "wrote " : ", ") + o.path.string();
  }
  return line;
}

}  // namespace softbench
