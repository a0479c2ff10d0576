#pragma once
// A flag's comma-separated numbers ("0.06,0.40,0.30", "1200,1300,1250").
#include <string>
#include <vector>

namespace softbench {

// `text` -> exactly `count` finite numbers, or InputError "FLAG = 'TEXT': 'CELL' is not a finite number
// (expected MEANING)" / "FLAG = 'TEXT': expected COUNT comma-separated values (MEANING), got N".
std::vector<double> ParseNumberList(const std::string& flag, const std::string& text, size_t count,
                                    const std::string& meaning);
// As many finite numbers as `text` holds (at least one).
std::vector<double> ParseNumberList(const std::string& flag, const std::string& text, const std::string& meaning);

}  // namespace softbench
