#pragma once
namespace softbench {
// Written into every dataset and model file so results can be traced to the code that made them.
// Raise the minor version whenever generated datasets change (their truth, frames or sensors).
inline constexpr const char* kSoftwareVersion = "softbench 0.6.0";
}  // namespace softbench
