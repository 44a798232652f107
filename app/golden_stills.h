// The stills the golden suite compares (tests/golden): which frames with which overlays, at
// which size, and rendering them in one run of a demo. Shared by the golden tests and by
// `opensim render --golden-stills`, so `opensim compare --goldens` checks exactly what the
// suite checks.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "demos/demo.h"
#include "image/golden_thresholds.h"
#include "image/image.h"
#include "render/context.h"

namespace opensim::demos {

// The size, rate and MSAA of every golden: small enough to keep the suite fast, the same fps
// and samples as `opensim render` so a golden equals the program's still at this size.
inline constexpr int kGoldenWidth = 320, kGoldenHeight = 180, kGoldenFps = 30, kGoldenSamples = 4;

struct GoldenStill {
  int frame = 0;
  std::string overlays;  // as for --show
  std::string file;      // golden file name, e.g. "charges_00045.png" or "charges_00045_all.png"
};

// The demo's still times (or the settings' times) as frames at kGoldenFps, without repeats,
// with the settings' overlays; plus the middle one again with extraShow overlays (unless
// "none" or the same overlays), named <demo>_<frame>_<overlays, '+' for ','>.png. By frame.
std::vector<GoldenStill> planGoldenStills(const DemoInfo& info,
                                          const image::GoldenSettings& settings);

// The middle still of the plan with the demo's own overlays (the sensitivity test's frame).
GoldenStill middleGoldenStill(const DemoInfo& info, const image::GoldenSettings& settings);

struct RenderedStill {
  GoldenStill spec;
  image::Image image;
};

// One run of the demo with its default parameters, drawing each planned still with
// `renderer` (a kGoldenWidth x kGoldenHeight context with kGoldenSamples).
std::vector<RenderedStill> renderGoldenStills(const DemoInfo& info,
                                              const std::vector<GoldenStill>& stills,
                                              render::Renderer& renderer, const Assets& assets);

// The committed goldens: $OPENSIM_GOLDEN_DIR, else tests/golden of the source tree.
std::filesystem::path locateGoldens();

struct GoldenStillsOptions {
  std::filesystem::path out, goldens;              // goldens: holds thresholds.txt
  std::filesystem::path shaders;                   // default: located
  render::GlBackend gl = render::GlBackend::Auto;  // --gl
};

// `opensim render DEMO... --golden-stills`: each demo's planned stills into
// <out>/<demo>/<file>, a fresh folder swapped in whole for an older one (a render's link
// <out>/<demo> is refused). Throws ParamError for an unreadable thresholds file.
void writeGoldenStills(const std::vector<const DemoInfo*>& demos,
                       const GoldenStillsOptions& options);

}  // namespace opensim::demos
