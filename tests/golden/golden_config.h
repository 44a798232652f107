// The golden tests' data files: per-demo thresholds and still choices (thresholds.txt) and
// the committed simulation state hashes (state_hashes.txt). Both are plain text, one line
// per demo, '#' comments; errors name the file, the line and what was expected.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "image/compare.h"

namespace opensim::golden {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What one demo's golden test renders and how it compares (see README.md for the keys).
struct GoldenSettings {
  image::CompareOptions compare;
  std::optional<std::vector<double>> times;  // still times (s); default: the demo's stillTimes
  std::optional<std::string> show;           // overlays of those stills; default: the demo's
  std::string extraShow = "all";             // one more still with these overlays; "none": off
  int hashFrames = 60;                       // frames stepped before the state hash
};

struct ThresholdsFile {
  std::filesystem::path path;
  GoldenSettings defaults;
  std::map<std::string, GoldenSettings> demos;  // "default" overridden key by key
  std::map<std::string, int> lineOf;            // demo name -> line, for messages

  // Reads `path`: lines "NAME key=value ..." where NAME is a demo or "default" (which must
  // come first). Throws ConfigError naming path:line for an unknown key, a bad value or a
  // repeated name.
  static ThresholdsFile read(const std::filesystem::path& path);
  const GoldenSettings& settingsFor(const std::string& demo) const;
};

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
