#include "apps/stop_signal.h"

#include <csignal>

namespace softbench::apps {
namespace {

// Signal handlers can only reach globals.
std::atomic<bool> g_stop{false};
volatile std::sig_atomic_t g_signal = 0;

extern "C" void OnStopSignal(int signo) {
  g_signal = signo;
  g_stop.store(true);
}

}  // namespace

void InstallStopHandlers() {
  struct sigaction sa {};
  sa.sa_handler = OnStopSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

const std::atomic<bool>& StopRequested() { return g_stop; }

int StopExitCode() { return 128 + (g_signal ? static_cast<int>(g_signal) : SIGINT); }

}  // namespace softbench::apps
