#pragma once
// Numbers as users type them: a flag's comma-separated numbers ("0.06,0.40,0.30") and frame sizes
// ("160x120").
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace softbench {

// `text` -> exactly `count` finite numbers, or InputError "FLAG = 'TEXT': 'CELL' is not a finite number
// (expected MEANING)" / "FLAG = 'TEXT': expected COUNT comma-separated values (MEANING), got N".
std::vector<double> ParseNumberList(const std::string& flag, const std::string& text, size_t count,
                                    const std::string& meaning);
// As many finite numbers as `text` holds (at least one).
std::vector<double> ParseNumberList(const std::string& flag, const std::string& text, const std::string& meaning);

// "WIDTHxHEIGHT" ("160x120", up to 5 digits each) -> {width, height}; nullopt when it is not that.
std::optional<std::pair<int, int>> ParseWidthHeight(const std::string& text);

}  // namespace softbench
