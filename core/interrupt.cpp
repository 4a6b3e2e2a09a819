#include "core/interrupt.h"

#include <csignal>

#include "core/error.h"

namespace twin {
namespace {

// Written by the handler, read by the trial's thread: an async-signal-safe flag. The handler does
// nothing else (no allocation, no I/O); the trial's loop reads it once per physics step.
volatile std::sig_atomic_t g_signal = 0;
bool g_active = false;
struct sigaction g_previous_int {}, g_previous_term {};

extern "C" void onInterrupt(int sig) {
  g_signal = sig;
  // The next one gets the default action: a trial stuck where it does not check can still be ended.
  std::signal(sig, SIG_DFL);
}

}  // namespace

namespace {

// Handles `sig` unless it arrived ignored: a shell starts background jobs (`twin run ... &` in a
// script) with SIGINT ignored, so that the terminal's Ctrl-C leaves them running, and nohup does
// the same for SIGHUP; they keep that.
void handleUnlessIgnored(int sig, struct sigaction* previous) {
  sigaction(sig, nullptr, previous);
  if (previous->sa_handler == SIG_IGN) return;
  struct sigaction action {};
  action.sa_handler = onInterrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // reads and writes under way (worker threads included) carry on
  sigaction(sig, &action, nullptr);
}

}  // namespace

InterruptScope::InterruptScope() {
  TWIN_DEMAND(!g_active, "one InterruptScope at a time");
  g_signal = 0;
  handleUnlessIgnored(SIGINT, &g_previous_int);
  handleUnlessIgnored(SIGTERM, &g_previous_term);
  g_active = true;
}

InterruptScope::~InterruptScope() {
  sigaction(SIGINT, &g_previous_int, nullptr);
  sigaction(SIGTERM, &g_previous_term, nullptr);
  g_active = false;
  g_signal = 0;
}

bool interruptRequested() { return g_active && g_signal != 0; }

int interruptSignal() { return g_active ? static_cast<int>(g_signal) : 0; }

}  // namespace twin
