// Runs the opensim program as a child process with a time limit, capturing its output.
#pragma once

#include <csignal>
#include <filesystem>
#include <string>
#include <vector>

namespace opensim::battery {

struct ChildResult {
  int exitCode = -1;  // -1 when killed by a signal or timed out
  int signal = 0;     // the signal that ended it (a crash), 0 if it exited
  bool timedOut = false;
  std::string out, err;
  double seconds = 0;
};

struct ChildOptions {
  double timeoutSeconds = 60;
  std::vector<std::string> environment;  // extra NAME=value entries
  long fileSizeLimit = -1;               // RLIMIT_FSIZE in bytes (SIGXFSZ ignored), -1: none
  // Send this signal once the child's stderr contains `signalWhen` (e.g. a progress line).
  int sendSignal = 0;
  std::string signalWhen;
};

ChildResult runProgram(const std::vector<std::string>& args, const ChildOptions& options = {});

}  // namespace opensim::battery
