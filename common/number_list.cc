#include "common/number_list.h"

#include <cmath>
#include <cstdlib>
#include <regex>

#include "common/error.h"

namespace softbench {

std::vector<double> ParseNumberList(const std::string& flag, const std::string& text, const std::string& meaning) {
  std::vector<double> values;
  size_t start = 0;
  while (true) {  // every cell, the empty ones too ("1,,2" and "1,2," are errors)
    const size_t comma = text.find(',', start);
    const std::string cell = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    char* end = nullptr;
    const double v = std::strtod(cell.c_str(), &end);
    if (cell.empty() || end != cell.c_str() + cell.size() || !std::isfinite(v)) {
      throw InputError(flag + " = '" + text + "': '" + cell + "' is not a finite number (expected " + meaning + ")");
    }
    values.push_back(v);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return values;
}

std::vector<double> ParseNumberList(const std::string& flag, const std::string& text, size_t count,
                                    const std::string& meaning) {
  const std::vector<double> values = ParseNumberList(flag, text, meaning);
  if (values.size() != count) {
    throw InputError(flag + " = '" + text + "': expected " + std::to_string(count) + " comma-separated values (" +
                     meaning + "), got " + std::to_string(values.size()));
  }
  return values;
}

std::optional<std::pair<int, int>> ParseWidthHeight(const std::string& text) {
  std::smatch m;
  if (!std::regex_match(text, m, std::regex("([0-9]{1,5})x([0-9]{1,5})"))) return std::nullopt;
  return std::make_pair(std::stoi(m[1]), std::stoi(m[2]));
}

}  // namespace softbench
