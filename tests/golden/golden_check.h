// Checking rendered stills against their goldens (or, in update mode, rewriting the goldens
// that no longer match), and the failure folder a failing demo leaves behind.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "image/compare.h"
#include "tests/golden/golden_stills.h"

namespace opensim::golden {

enum class StillStatus {
  Matched,    // passed against the golden or one of its alternates
  Created,    // update mode: there was no golden; written
  Updated,    // update mode: no golden or alternate matched; the primary golden rewritten
  Missing,    // no golden file (never created outside update mode)
  Differs,    // no golden or alternate matched
  Blank,      // the render is blank or uniform: never a golden, never a pass
  BadGolden,  // the golden that matched is itself blank or uniform
};

struct StillCheck {
  RenderedStill still;
  std::filesystem::path golden;  // the primary golden's path
  StillStatus status = StillStatus::Differs;
  std::optional<image::AlternateComparison> comparison;
  std::string message;  // one line for the test output

  bool ok() const {
    return status == StillStatus::Matched || status == StillStatus::Created ||
           status == StillStatus::Updated;
  }
};

// Compares `still` with demoDir/<file> and its alternates. In update mode a still that
// does not match (beyond the tolerance of `options`) replaces the primary golden; one that
// matches leaves every file untouched.
StillCheck checkStill(RenderedStill still, const std::filesystem::path& demoDir,
                      const image::CompareOptions& options, bool update);

// Writes failuresDir()/<demo>/: the HTML report (expected | actual | amplified difference
// and the figures, see image::writeReport), figures.txt, and for each still the rendered
// image under its golden name (so an intended change can be reviewed, then accepted with
// scripts/update-goldens.sh). Replaces what a previous run left there. Returns the folder.
std::filesystem::path writeFailureReport(const std::string& demo,
                                         const std::vector<StillCheck>& checks,
                                         const image::CompareOptions& options);

// Files in demoDir that are neither a planned still's golden nor one of its alternates.
std::vector<std::filesystem::path> staleFiles(const std::filesystem::path& demoDir,
                                              const std::vector<StillSpec>& plan);

const char* toString(StillStatus status);

}  // namespace opensim::golden
