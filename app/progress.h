// Progress of a render: a redrawn bar on a terminal, plain "opensim: " lines otherwise (logs,
// CI, TERM=dumb, NO_COLOR); nothing with -q.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace opensim::demos {

// -q / -v: quiet prints errors only; verbose also each file written.
enum class Verbosity { Quiet, Normal, Verbose };
Verbosity verbosity();
void setVerbosity(Verbosity level);

// Cursor and colour escapes only on a terminal, and never with TERM=dumb or NO_COLOR set.
bool useEscapes(std::FILE* stream);

class Progress {
 public:
  explicit Progress(std::FILE* stream = stderr);
  void start(const std::string& label, int totalFrames);
  void update(int framesDone);  // cheap; redraws at most ~10 times a second
  void finish();

 private:
  std::FILE* stream_;
  bool terminal_;
  std::string label_;
  int total_ = 0, lastReportedDecile_ = -1;
  std::chrono::steady_clock::time_point started_, lastDraw_;
  void draw(int done, bool final);
};

}  // namespace opensim::demos
