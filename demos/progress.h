// Progress of a render: a redrawn bar on a terminal, plain lines otherwise (logs, CI).
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace opensim::demos {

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
