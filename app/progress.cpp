#include "app/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>

namespace opensim::demos {
using Clock = std::chrono::steady_clock;

namespace {
Verbosity level = Verbosity::Normal;
}

Verbosity verbosity() {
  return level;
}
void setVerbosity(Verbosity v) {
  level = v;
}

bool useEscapes(std::FILE* stream) {
  const char* term = std::getenv("TERM");
  const char* noColor = std::getenv("NO_COLOR");
  return ::isatty(fileno(stream)) && !(term && std::string(term) == "dumb") &&
         !(noColor && *noColor);
}

Progress::Progress(std::FILE* stream) : stream_(stream), terminal_(useEscapes(stream)) {}

void Progress::start(const std::string& label, int totalFrames) {
  label_ = label;
  total_ = std::max(totalFrames, 1);
  lastReportedDecile_ = -1;
  started_ = lastDraw_ = Clock::now();
  draw(0, false);
}

void Progress::update(int framesDone) {
  if (terminal_) {
    if (Clock::now() - lastDraw_ < std::chrono::milliseconds(100)) return;
  } else if (framesDone * 10 / total_ == lastReportedDecile_) {
    return;
  }
  draw(framesDone, false);
}

void Progress::finish() {
  draw(total_, true);
}

void Progress::draw(int done, bool final) {
  if (verbosity() == Verbosity::Quiet) return;
  lastDraw_ = Clock::now();
  const double elapsed = std::chrono::duration<double>(lastDraw_ - started_).count();
  const double rate = elapsed > 0 ? done / elapsed : 0;
  const double left = rate > 0 ? (total_ - done) / rate : 0;
  if (terminal_) {
    constexpr int kWidth = 30;
    const int filled = done * kWidth / total_;
    std::fprintf(stream_, "\r\033[K%-16s [%s%s] %4d/%d frames %6.1f fps  %s %4.0fs", label_.c_str(),
                 std::string(filled, '#').c_str(), std::string(kWidth - filled, '.').c_str(), done,
                 total_, rate, final ? "took" : "left", final ? elapsed : left);
    if (final) std::fputc('\n', stream_);
  } else {
    lastReportedDecile_ = done * 10 / total_;
    std::fprintf(stream_, "opensim: %s: %d/%d frames, %.1f fps, %s %.0f s\n", label_.c_str(), done,
                 total_, rate, final ? "took" : "about", final ? elapsed : left);
  }
  std::fflush(stream_);
}

}  // namespace opensim::demos
