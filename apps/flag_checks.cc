#include "apps/flag_checks.h"

#include <cmath>
#include <cstdlib>
#include <string>

#include "common/csv.h"
#include "common/error.h"
#include "common/number_list.h"

namespace softbench::apps {

CLI::Validator FiniteIn(double min, double max) {
  const std::string range = "[" + FormatCsvNumber(min) + ", " + FormatCsvNumber(max) + "]";
  return CLI::Validator(
      [min, max, range](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        const bool number = !text.empty() && end == text.c_str() + text.size();
        if (number && std::isfinite(v) && v >= min && v <= max) return "";
        return "value " + text + ", expected a finite number in " + range;
      },
      "NUMBER in " + range);
}

std::pair<int, int> ParseSizeFlag(const std::string& text) {
  if (const auto size = ParseWidthHeight(text)) return *size;
  throw InputError("--size " + text + ": expected WIDTHxHEIGHT, e.g. 320x240");
}

}  // namespace softbench::apps
