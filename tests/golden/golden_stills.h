// Which stills a demo's golden test renders (demos/golden_stills.h, shared with
// `opensim render --golden-stills`), rendered on the tests' shared stage.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "app/golden_stills.h"
#include "tests/golden/golden_config.h"

namespace opensim::golden {

using StillSpec = demos::GoldenStill;
using demos::RenderedStill;

inline std::vector<StillSpec> planStills(const demos::DemoInfo& info,
                                         const GoldenSettings& settings) {
  return demos::planGoldenStills(info, settings);
}
inline StillSpec middleStill(const demos::DemoInfo& info, const GoldenSettings& settings) {
  return demos::middleGoldenStill(info, settings);
}

// One run of the demo with its default parameters, drawing each planned still on the shared
// stage (golden_env.h).
std::vector<RenderedStill> renderStills(const demos::DemoInfo& info,
                                        const std::vector<StillSpec>& stills);

// The golden folder of a demo, goldenDir()/<demo>.
std::filesystem::path demoGoldenDir(const std::string& demo);

}  // namespace opensim::golden
