#pragma once
// Outputs never destroy inputs: every command checks each output path (a file it writes, a folder it
// replaces) against the paths it reads before it writes anything.
#include <filesystem>
#include <string>
#include <vector>

namespace softbench {

// Throws InputError when `output` is one of `inputs`, holds one of them, or lies inside one (paths
// compared after resolving symbolic links and "..", so another spelling of the same place is caught).
// `label` names the output in the message, e.g. "--overlay".
void CheckOutputSparesInputs(const std::filesystem::path& output, const std::vector<std::filesystem::path>& inputs,
                             const std::string& label);

// An output of a command and the flag that names it; an empty path (not asked for) is skipped.
struct NamedOutput {
  std::string label;
  std::filesystem::path path;
};
// Every output of a command against every input, before anything is written.
void CheckOutputsSpareInputs(const std::vector<NamedOutput>& outputs, const std::vector<std::filesystem::path>& inputs);

// Before the work starts: each output file's folder exists and may be written, and the file is not a
// folder. Without it a typo in --json ended a long run with "cannot open for writing" and nothing.
void CheckOutputFilesWritable(const std::vector<NamedOutput>& outputs);

// "wrote A, B" (the paths, in order) for the outputs that were asked for; "" when none was.
std::string WrittenLine(const std::vector<NamedOutput>& outputs);

// True when a name read from a file may become one component of a path (an output folder, a cache
// entry, a model file): letters, digits, '_', '.' and '-' only, 1..100 characters, not starting
// with '.' (so never "..", a hidden file or a path with a '/').
bool IsSafePathComponent(const std::string& name);

// The expectation IsSafePathComponent states, for messages.
inline constexpr const char* kSafePathComponentRule =
    "1..100 of [A-Za-z0-9_.-], not starting with '.' (it names files and folders)";

}  // namespace softbench
