// Where the golden tests read and write, whether they update, and the one renderer they share.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "app/golden_stills.h"
#include "demos/demo.h"
#include "render/context.h"
#include "render/renderer.h"
#include "tests/golden/golden_config.h"

namespace opensim::golden {

// The size, rate and MSAA of every golden (demos/golden_stills.h).
inline constexpr int kWidth = demos::kGoldenWidth, kHeight = demos::kGoldenHeight,
                     kFps = demos::kGoldenFps, kSamples = demos::kGoldenSamples;

// Update mode: --update on the command line (see golden_main.cpp) or OPENSIM_UPDATE_GOLDENS=1.
bool updateMode();
void setUpdateMode(bool on);

// The committed goldens: $OPENSIM_GOLDEN_DIR, else tests/golden in the source tree.
std::filesystem::path goldenDir();
// Failure reports: $OPENSIM_GOLDEN_FAILURES, else <build>/tests/golden/golden-failures.
std::filesystem::path failuresDir();
// goldenDir()/thresholds.txt, read once; throws ConfigError naming the line.
const ThresholdsFile& thresholds();
std::filesystem::path stateHashesPath();

// Prints one line of what update mode did ("golden update: ..."); the update script
// collects these lines into its summary.
void logUpdate(const std::string& line);

// The OSMesa context and renderer (kWidth x kHeight) shared by the tests of one process.
struct Stage {
  render::OffscreenContext context;
  render::Renderer renderer;
  demos::Assets assets;
  Stage();
};
Stage& stage();

}  // namespace opensim::golden
