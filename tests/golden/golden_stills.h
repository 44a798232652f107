// Which stills a demo's golden test renders, and rendering them in one run of the demo.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "demos/demo.h"
#include "image/image.h"
#include "tests/golden/golden_config.h"

namespace opensim::golden {

struct StillSpec {
  int frame = 0;
  std::string overlays;  // as for --show
  std::string file;      // golden file name, e.g. "charges_00045.png" or "charges_00045_all.png"
};

// The demo's still times (or the settings' times) as frames at kFps, without repeats, with
// the settings' overlays; plus the middle one again with extraShow overlays (unless "none" or
// the same overlays), named <demo>_<frame>_<overlays, '+' for ','>.png. Sorted by frame.
std::vector<StillSpec> planStills(const demos::DemoInfo& info, const GoldenSettings& settings);

// The middle still of the plan with the demo's own overlays (the sensitivity test's frame).
StillSpec middleStill(const demos::DemoInfo& info, const GoldenSettings& settings);

struct RenderedStill {
  StillSpec spec;
  image::Image image;
};

// One run of the demo with its default parameters, drawing each planned still on the shared
// stage (golden_env.h).
std::vector<RenderedStill> renderStills(const demos::DemoInfo& info,
                                        const std::vector<StillSpec>& stills);

// The golden folder of a demo, goldenDir()/<demo>.
std::filesystem::path demoGoldenDir(const std::string& demo);

}  // namespace opensim::golden
