#pragma once
// What a command-line mistake is, in words: CLI11's messages ("At Most 1 required but received 2",
// "The following argument was not expected: --bogus", "A subcommand is required" for a mistyped
// command) reworded for the common cases, with the help page to read.
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace softbench::apps {

// The line to print after "error: " for a parse error of `softbench ARGS`. `command` is the
// subcommand being parsed ("" for the program itself); `commands` the program's subcommand names
// (to name a mistyped one and suggest the closest); `args` the arguments after the program name.
std::string ExplainParseError(const std::string& cli11_message, const std::string& command,
                              const std::vector<std::string>& commands, const std::vector<std::string>& args);

// The same for a ParseError thrown by app.parse(argc, argv).
std::string ExplainParseError(const CLI::App& app, const CLI::ParseError& error, int argc, const char* const* argv);

}  // namespace softbench::apps
