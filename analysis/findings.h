// The prose and the detail tables of the accuracy report's Markdown page, drawn from the data.
#pragma once

#include <string>

#include "analysis/report.h"

namespace opensim::analysis {

// "## Findings": orders against theory, drift, stability, the frame step, tunnelling.
std::string findingsMarkdown(const Report& report);
// The Kepler drift, stability, frame-step and tunnelling tables.
std::string detailsMarkdown(const Report& report);

}  // namespace opensim::analysis
