#include "common/json_input.h"

#include "common/error.h"

namespace softbench {

nlohmann::json ParseJson(const std::string& text, const std::string& source) {
  if (text.size() > kMaxJsonFileBytes) {
    throw InputError(source + ": larger than " + ByteLimitText(kMaxJsonFileBytes) + ", the limit for a JSON file");
  }
  // The parser itself is iterative; the callback sees each object and array as it opens, at its depth
  // (0 = the top level), so the value is abandoned before any deep part of it exists.
  const auto bounded = [&source](int depth, nlohmann::json::parse_event_t event, nlohmann::json&) {
    if ((event == nlohmann::json::parse_event_t::object_start ||
         event == nlohmann::json::parse_event_t::array_start) &&
        depth >= kMaxJsonDepth) {
      throw InputError(source + ": JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    }
    return true;
  };
  try {
    return nlohmann::json::parse(text, bounded);
  } catch (const nlohmann::json::exception& e) {  // parse_error, or out_of_range for a number too large for a double
    throw InputError(source + ": not valid JSON (" + e.what() + ")");
  }
}

std::string JsonForMessage(const nlohmann::json& value, size_t max_chars) {
  // Values come from files that passed ParseJson, so dump() recurses at most kMaxJsonDepth deep.
  std::string s = value.dump();
  return s.size() > max_chars ? s.substr(0, max_chars - 3) + "..." : s;
}

}  // namespace softbench
