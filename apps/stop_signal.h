#pragma once
// Ctrl-C for long commands: SIGINT (Ctrl-C) and SIGTERM (batch systems at their time limit) ask the run
// to stop after the unit of work in progress (a frame), so it can clean up or keep what is complete; a
// second signal kills at once.
#include <atomic>

namespace softbench::apps {

// Installs the handlers (SA_RESETHAND: the second signal gets the default action).
void InstallStopHandlers();

// Set by the first SIGINT or SIGTERM.
const std::atomic<bool>& StopRequested();

// 128 + the signal received (130 for SIGINT, 143 for SIGTERM), the shell's convention.
int StopExitCode();

}  // namespace softbench::apps
