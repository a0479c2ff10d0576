#pragma once
// Text placed in HTML or XML (the report page, regress's JUnit file): the five characters that
// markup gives a meaning replaced by their entities, which both languages define.
#include <string>

namespace softbench {

inline std::string EscapeMarkup(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace softbench
