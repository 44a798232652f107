// SIGINT / SIGTERM handling for long renders: the handler only sets a flag; the frame loop
// checks interrupted(), finishes the MP4 of the frames done so far and exits non-zero.
#pragma once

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

}  // namespace opensim::render
