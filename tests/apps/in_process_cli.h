#pragma once
// Runs subcommands of the `softbench` program in-process through CLI11, for the tests that compile an
// apps/cmd_*.cc into themselves (no built program needed, InputError seen as an exception).
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>
#include <gtest/gtest.h>

#include "common/error.h"

namespace softbench::apps {

// Runs `softbench ARGS` with the subcommands `add_commands` registers; returns what it printed to
// stdout; InputError (and any other exception) propagates.
inline std::string RunInProcess(void (*add_commands)(CLI::App&), const std::vector<std::string>& args) {
  CLI::App app;
  app.require_subcommand(1);
  add_commands(app);
  std::vector<std::string> reversed(args.rbegin(), args.rend());
  ::testing::internal::CaptureStdout();
  try {
    app.parse(reversed);
  } catch (...) {
    std::fflush(stdout);
    ::testing::internal::GetCapturedStdout();
    throw;
  }
  std::fflush(stdout);
  return ::testing::internal::GetCapturedStdout();
}

// The InputError message of RunInProcess(add_commands, args), or "" when it succeeds.
inline std::string InputErrorOf(void (*add_commands)(CLI::App&), const std::vector<std::string>& args) {
  try {
    RunInProcess(add_commands, args);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace softbench::apps
