#include "render/interrupt.h"

#include <atomic>
#include <csignal>
#include <string>

namespace opensim::render {
namespace {

// Lock-free atomics are async-signal-safe; a handler may do nothing else.
std::atomic<int> caughtSignal{0};
static_assert(std::atomic<int>::is_always_lock_free);

// The first signal asks the frame loop to stop cleanly; a second one means "now": the
// default action ends the process (the final file name is still never half-written, as
// everything in progress lives under a temporary name).
extern "C" void onInterrupt(int signalNumber) {
  if (caughtSignal.exchange(signalNumber) != 0) {
    std::signal(signalNumber, SIG_DFL);
    std::raise(signalNumber);
  }
}

}  // namespace

void installInterruptHandlers() {
  struct sigaction action {};
  action.sa_handler = onInterrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // blocking writes resume; the frame loop checks the flag
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool interrupted() {
  return caughtSignal.load() != 0;
}
int interruptSignal() {
  return caughtSignal.load();
}
void requestInterrupt(int signalNumber) {
  caughtSignal.store(signalNumber);
}
void clearInterrupt() {
  caughtSignal.store(0);
}

Interrupted::Interrupted(int signalNumber)
    : std::runtime_error(std::string("interrupted by ") +
                         (signalNumber == SIGINT    ? "SIGINT"
                          : signalNumber == SIGTERM ? "SIGTERM"
                                                    : "signal " + std::to_string(signalNumber))),
      signal_(signalNumber) {}

void throwIfInterrupted() {
  if (const int s = caughtSignal.load()) throw Interrupted(s);
}

}  // namespace opensim::render
