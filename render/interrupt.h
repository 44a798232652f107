// SIGINT / SIGTERM handling for long renders: the handler only sets a flag; the frame loop
// and every solver sub-step call throwIfInterrupted(); the unfinished MP4 is discarded (the
// previous complete one stays) and the program exits 128 + the signal (130, 143).
#pragma once

#include <stdexcept>

namespace opensim::render {

// Installs handlers for SIGINT and SIGTERM that set the flag (async-signal-safe). A second
// signal while the flag is set ends the process at once (default action).
void installInterruptHandlers();
// True once either signal arrived (or requestInterrupt() was called).
bool interrupted();
// The signal number that arrived, 0 if none: the exit code is then 128 + signal.
int interruptSignal();
// For tests and for programs that want the same path from their own conditions.
void requestInterrupt(int signalNumber);
void clearInterrupt();

// Thrown by throwIfInterrupted(); what() names the signal.
class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(int signalNumber);
  int signalNumber() const { return signal_; }

 private:
  int signal_;
};
void throwIfInterrupted();  // cheap: one atomic load

}  // namespace opensim::render
