// The golden tests' data files: per-demo thresholds and still choices (thresholds.txt, read by
// image/golden_thresholds.h) and the committed simulation state hashes
// (state_hashes.txt). Both are plain text, one line per demo, '#' comments; errors name the
// file, the line and what was expected.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>

#include "image/golden_thresholds.h"

namespace opensim::golden {

// The thresholds file is the library's (shared with `opensim compare --goldens`).
using ConfigError = image::GoldenConfigError;
using image::GoldenSettings;
using image::ThresholdsFile;

struct StateHash {
  int frames = 0;
  int particles = 0;
  std::uint64_t hash = 0;
  double centroid[3] = {0, 0, 0};  // mean position, to tell a rounding change from a real one
};

// "NAME FRAMES PARTICLES 0xHASH CX CY CZ" lines. A missing file reads as empty.
std::map<std::string, StateHash> readStateHashes(const std::filesystem::path& path);
// Rewrites the file (atomically, sorted by name) with the header comment.
void writeStateHashes(const std::filesystem::path& path,
                      const std::map<std::string, StateHash>& hashes);
std::string formatStateHash(const std::string& name, const StateHash& h);

}  // namespace opensim::golden
