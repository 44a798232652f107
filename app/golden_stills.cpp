#include "app/golden_stills.h"

#include <algorithm>
#include <cstdio>

#include "app/progress.h"
#include "app/render_job.h"
#include "app/run_record.h"
#include "demos/frame_source.h"
#include "render/interrupt.h"
#include "render/renderer.h"

namespace opensim::demos {
namespace fs = std::filesystem;

namespace {
std::string overlaysOf(const DemoInfo& info, const image::GoldenSettings& settings) {
  return settings.show.value_or(info.defaultOverlays);
}

std::vector<int> stillFrames(const DemoInfo& info, const image::GoldenSettings& settings) {
  const int frames = frameCount(info.defaultSeconds, kGoldenFps);
  std::vector<int> result;
  for (double t : settings.times.value_or(info.stillTimes)) {
    result.push_back(frameAt(t, kGoldenFps, frames));
  }
  std::sort(result.begin(), result.end());
  result.erase(std::unique(result.begin(), result.end()), result.end());
  if (result.empty()) result.push_back(0);  // a demo without still times: its first frame
  return result;
}
}  // namespace

GoldenStill middleGoldenStill(const DemoInfo& info, const image::GoldenSettings& settings) {
  const auto frames = stillFrames(info, settings);
  const int frame = frames[frames.size() / 2];
  return {frame, overlaysOf(info, settings), stillName(info.name, frame)};
}

std::vector<GoldenStill> planGoldenStills(const DemoInfo& info,
                                          const image::GoldenSettings& settings) {
  std::vector<GoldenStill> plan;
  for (int frame : stillFrames(info, settings)) {
    plan.push_back({frame, overlaysOf(info, settings), stillName(info.name, frame)});
  }
  const std::string extra = settings.extraShow;
  if (extra != "none" && extra != overlaysOf(info, settings)) {
    GoldenStill s = middleGoldenStill(info, settings);
    std::string tag = extra;
    std::replace(tag.begin(), tag.end(), ',', '+');
    s.file = s.file.substr(0, s.file.size() - 4) + "_" + tag + ".png";
    s.overlays = extra;
    plan.push_back(s);
  }
  std::stable_sort(plan.begin(), plan.end(),
                   [](const GoldenStill& a, const GoldenStill& b) { return a.frame < b.frame; });
  return plan;
}

std::vector<RenderedStill> renderGoldenStills(const DemoInfo& info,
                                              const std::vector<GoldenStill>& stills,
                                              render::Renderer& renderer, const Assets& assets) {
  FrameSource source(info, info.make({}, assets), kGoldenFps);
  std::vector<RenderedStill> rendered;
  for (const GoldenStill& spec : stills) {
    render::throwIfInterrupted();
    const Overlays overlays = Overlays::parse(spec.overlays);
    DrawContext context{renderer, overlays, assets, kGoldenWidth, kGoldenHeight};
    rendered.push_back({spec, source.render(spec.frame, context)});
  }
  return rendered;
}

fs::path locateGoldens() {
  return locateDataFolder("tests/golden", "OPENSIM_GOLDEN_DIR", "thresholds.txt");
}

void writeGoldenStills(const std::vector<const DemoInfo*>& demos,
                       const GoldenStillsOptions& options) {
  image::ThresholdsFile thresholds;
  try {
    thresholds = image::ThresholdsFile::read(options.goldens / "thresholds.txt");
  } catch (const image::GoldenConfigError& e) {
    throw ParamError(std::string("--golden-stills: ") + e.what() +
                     " (give the goldens' folder with --goldens DIR)");
  }
  std::error_code ec;
  for (const DemoInfo* info : demos) {
    if (fs::is_symlink(options.out / info->name, ec))
      throw ParamError("--golden-stills: " + (options.out / info->name).string() +
                       " is a render's link to its newest run; give the golden stills a "
                       "folder of their own with --out");
  }
  const Assets assets = Assets::locate();
  render::ContextOptions size{kGoldenWidth, kGoldenHeight, kGoldenSamples};
  size.backend = options.gl;
  GlSession gl(size, options.shaders, assets);
  render::Renderer& renderer = gl.renderer();
  fs::create_directories(options.out);
  for (const DemoInfo* info : demos) {
    const auto plan = planGoldenStills(*info, thresholds.settingsFor(info->name));
    RunFolder folder(options.out, info->name, info->name);  // swapped in whole by commit()
    for (const RenderedStill& still : renderGoldenStills(*info, plan, renderer, assets))
      image::writePngAtomic(folder.working() / still.spec.file, still.image);
    folder.commit();
    if (verbosity() != Verbosity::Quiet)
      std::printf("%-16s %zu golden stills in %s\n", info->name.c_str(), plan.size(),
                  (options.out / info->name).c_str());
  }
}

}  // namespace opensim::demos
