#include "apps/parse_errors.h"

#include <algorithm>
#include <regex>
#include <sstream>

namespace softbench::apps {
namespace {

// Levenshtein distance, for "did you mean".
size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::string Join(const std::vector<std::string>& words) {
  std::string text;
  for (const std::string& w : words) text += (text.empty() ? "" : ", ") + w;
  return text;
}

std::string Reword(const std::string& m, const std::vector<std::string>& commands, const std::vector<std::string>& args,
                   const std::string& command) {
  std::smatch g;
  if (std::regex_match(m, g, std::regex(R"((\S+): At Most 1 required but received (\d+))"))) {
    return g[1].str() + " is given " + g[2].str() + " times; give it once";
  }
  if (std::regex_match(m, g, std::regex(R"(Could not convert: (\S+) = (.*))"))) {
    return g[1].str() + " = '" + g[2].str() + "': not a number";
  }
  if (std::regex_match(m, g, std::regex(R"(The following arguments? (?:was|were) not expected: (.*))"))) {
    // CLI11 lists the unknown option with the values that followed it ("3 --frams").
    std::vector<std::string> options, others;
    std::istringstream words(g[1].str());
    for (std::string w; words >> w;) (w.rfind('-', 0) == 0 ? options : others).push_back(w);
    if (!options.empty()) return (options.size() == 1 ? "unknown option " : "unknown options ") + Join(options);
    return (others.size() == 1 ? "unexpected argument " : "unexpected arguments ") + Join(others);
  }
  if (std::regex_match(m, g, std::regex(R"(([A-Za-z_]+) is required)"))) {  // a positional
    std::string name = g[1].str();
    std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return std::toupper(c); });
    return "missing " + name;
  }
  if (m == "A subcommand is required" && command.empty()) {
    // A first word that is not a command is taken by CLI11 for no command at all.
    const auto word = std::find_if(args.begin(), args.end(), [](const std::string& a) { return a.rfind('-', 0) != 0; });
    if (word == args.end()) return "no command given; one of: " + Join(commands);
    std::string text = "unknown command '" + *word + "'";
    const auto closest = std::min_element(commands.begin(), commands.end(), [&](const auto& a, const auto& b) {
      return EditDistance(*word, a) < EditDistance(*word, b);
    });
    if (closest != commands.end() && EditDistance(*word, *closest) <= 2) text += "; did you mean '" + *closest + "'?";
    return text + " (commands: " + Join(commands) + ")";
  }
  return m;
}

}  // namespace

std::string ExplainParseError(const std::string& cli11_message, const std::string& command,
                              const std::vector<std::string>& commands, const std::vector<std::string>& args) {
  const std::string help = command.empty() ? "softbench --help" : "softbench " + command + " --help";
  return (command.empty() ? "" : command + ": ") + Reword(cli11_message, commands, args, command) + " (see " + help + ")";
}

std::string ExplainParseError(const CLI::App& app, const CLI::ParseError& error, int argc, const char* const* argv) {
  std::vector<std::string> commands;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    commands.push_back(sub->get_name());
  }
  // The command being parsed: the deepest one CLI11 had selected.
  std::string command;
  for (const CLI::App* sub : app.get_subcommands()) command = sub->get_name();
  return ExplainParseError(error.what(), command, commands, std::vector<std::string>(argv + 1, argv + argc));
}

}  // namespace softbench::apps
