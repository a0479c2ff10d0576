#pragma once
// A measured figure as JSON: NaN and ±inf are not JSON numbers, so a figure that was not measured
// (NaN) is written as null, never as a number that reads as measured.
#include <cmath>

#include <nlohmann/json.hpp>

namespace softbench {

inline nlohmann::json NumberOrNull(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace softbench
