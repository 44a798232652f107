// The golden suite's thresholds file (tests/golden/thresholds.txt): per-demo comparison
// thresholds and still choices, one line per demo, '#' comments. Read by the golden tests and
// by `opensim compare --goldens` / `opensim render --golden-stills`, so both apply the same
// rules. Errors name the file, the line and what was expected.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "image/compare.h"

namespace opensim::image {

class GoldenConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What one demo's golden test renders and how it compares (see tests/golden/README.md).
struct GoldenSettings {
  CompareOptions compare;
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
  // come first). Throws GoldenConfigError naming path:line for an unknown key, a bad value
  // or a repeated name.
  static ThresholdsFile read(const std::filesystem::path& path);
  const GoldenSettings& settingsFor(const std::string& demo) const;
};

// The golden data files' line format (also the state hashes'): the lines without comments,
// split into words, with their numbers. Throws GoldenConfigError when it cannot be opened.
std::vector<std::pair<int, std::vector<std::string>>> readConfigWords(
    const std::filesystem::path& path);
// A finite number, or GoldenConfigError "<context>expected a finite number, got '...'".
double parseConfigNumber(const std::string& value, const std::string& context);

}  // namespace opensim::image
