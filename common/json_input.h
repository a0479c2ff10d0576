#pragma once
// The one bounded entry point of every JSON reader (scene, dataset.json, model, suite, baseline,
// sweep, checkpoints): hostile nesting and size are refused before nlohmann::json builds the value,
// because its dump() and copy are recursive (a value nested 100 000 deep in a field of the wrong type
// overflowed the stack while the error message was built).
#include <string>

#include <nlohmann/json.hpp>

#include "common/input_file.h"

namespace softbench {

inline constexpr int kMaxJsonDepth = 64;  // softbench's own files nest at most 5 deep

// Parses `text`. Throws InputError "SOURCE: JSON nested deeper than 64 levels" or "SOURCE: larger
// than 64 MiB ..." before the value is built, and "SOURCE: not valid JSON (DETAIL)" for a syntax error
// (a truncated file) or a number too large for a double. Fields are read with JsonFields
// (common/json_fields.h).
nlohmann::json ParseJson(const std::string& text, const std::string& source);

// A JSON value for an error message: compact, at most `max_chars` characters ("..." when cut).
std::string JsonForMessage(const nlohmann::json& value, size_t max_chars = 60);

}  // namespace softbench
