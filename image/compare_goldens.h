// A golden folder (tests/golden: <demo>/<still>.png and thresholds.txt) against a folder of
// renders laid out the same way (`opensim render --golden-stills`): each demo's stills
// compared with that demo's thresholds, as the golden suite compares them, and the results
// as JUnit XML for CI dashboards.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "image/compare_folders.h"
#include "image/golden_thresholds.h"

namespace opensim::image {

struct GoldenDemoResult {
  std::string demo;
  CompareOptions options;  // from the thresholds file
  FolderComparison stills;
  std::vector<std::string> blank;  // rendered stills that are blank or uniform (never a pass)
  std::string missingFolder;       // the renders' folder of this demo, when there is none
  std::string extraFolder;         // a rendered demo without goldens

  bool passed() const {
    return missingFolder.empty() && extraFolder.empty() && blank.empty() && stills.allMatch();
  }
  bool error() const { return stills.errors > 0; }
};

struct GoldenComparison {
  std::filesystem::path goldens, renders;
  std::vector<GoldenDemoResult> demos;  // by name

  int failed() const;
  // 0 when every demo passes, 2 when any still could not be compared, 1 otherwise.
  int exitCode() const;
  std::string summary() const;
};

// Every demo folder of `goldens` (its subfolders with images) against renders/<demo>, with
// goldens/thresholds.txt's settings for the demo; a render folder with no goldens fails.
// Throws GoldenConfigError for a bad thresholds file, ImageError when a folder is missing.
GoldenComparison compareGoldens(const std::filesystem::path& goldens,
                                const std::filesystem::path& renders);

// JUnit XML: one <testsuite> per demo, one <testcase> per still (a <failure> for a still
// that differs, is missing, extra or blank; an <error> for one that could not be compared).
std::string junitXml(const GoldenComparison& comparison);

}  // namespace opensim::image
