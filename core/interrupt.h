#pragma once

// Ctrl-C (SIGINT) and SIGTERM during a long command. The first asks the running trial to stop
// after its current physics step, so that what it has produced (the trace so far, the dump's
// images and streams) is written out instead of lost; a second ends the process at once, as if
// no handler were installed. A trial that no signal reaches never reads anything but "no": the
// check does not change any trace.

namespace twin {

/// Installs the handlers for its lifetime and restores the ones before it on destruction. One at a
/// time (nesting is an internal error). The request flag starts cleared. A signal the process was
/// started with ignored (SIGINT in a script's background job) stays ignored.
class InterruptScope {
 public:
  InterruptScope();
  ~InterruptScope();
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;
};

/// True once SIGINT or SIGTERM arrived inside an InterruptScope; false outside any scope.
bool interruptRequested();

/// The signal that asked (SIGINT or SIGTERM), 0 if none.
int interruptSignal();

}  // namespace twin
