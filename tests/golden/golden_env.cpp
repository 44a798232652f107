#include "tests/golden/golden_env.h"

#include <cstdio>
#include <cstdlib>

#include "app/render_job.h"

#ifndef OPENSIM_GOLDEN_SOURCE_DIR
#error "OPENSIM_GOLDEN_SOURCE_DIR must name tests/golden in the source tree"
#endif
#ifndef OPENSIM_GOLDEN_FAILURES_DIR
#error "OPENSIM_GOLDEN_FAILURES_DIR must name the folder for failure reports"
#endif

namespace opensim::golden {
namespace fs = std::filesystem;

namespace {
bool& updateFlag() {
  static bool flag = [] {
    const char* env = std::getenv("OPENSIM_UPDATE_GOLDENS");
    return env && std::string(env) == "1";
  }();
  return flag;
}

fs::path fromEnv(const char* name, const char* fallback) {
  const char* env = std::getenv(name);
  return env && *env ? fs::path(env) : fs::path(fallback);
}
}  // namespace

bool updateMode() {
  return updateFlag();
}
void setUpdateMode(bool on) {
  updateFlag() = on;
}

fs::path goldenDir() {
  return fromEnv("OPENSIM_GOLDEN_DIR", OPENSIM_GOLDEN_SOURCE_DIR);
}
fs::path failuresDir() {
  return fromEnv("OPENSIM_GOLDEN_FAILURES", OPENSIM_GOLDEN_FAILURES_DIR);
}
fs::path stateHashesPath() {
  return goldenDir() / "state_hashes.txt";
}

const ThresholdsFile& thresholds() {
  static const ThresholdsFile file = ThresholdsFile::read(goldenDir() / "thresholds.txt");
  return file;
}

void logUpdate(const std::string& line) {
  std::printf("golden update: %s\n", line.c_str());
  std::fflush(stdout);
}

Stage::Stage()
    : context({kWidth, kHeight, kSamples}),
      renderer(context, demos::locateShaders()),
      assets(demos::Assets::locate()) {}

Stage& stage() {
  static Stage s;
  return s;
}

}  // namespace opensim::golden
