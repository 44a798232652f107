#include "tests/golden/golden_stills.h"

#include <algorithm>

#include "demos/frame_source.h"
#include "tests/golden/golden_env.h"

namespace opensim::golden {

namespace {
std::string overlaysOf(const demos::DemoInfo& info, const GoldenSettings& settings) {
  return settings.show.value_or(info.defaultOverlays);
}

std::vector<int> stillFrames(const demos::DemoInfo& info, const GoldenSettings& settings) {
  const int frames = demos::frameCount(info.defaultSeconds, kFps);
  std::vector<int> result;
  for (double t : settings.times.value_or(info.stillTimes)) {
    result.push_back(demos::frameAt(t, kFps, frames));
  }
  std::sort(result.begin(), result.end());
  result.erase(std::unique(result.begin(), result.end()), result.end());
  if (result.empty()) result.push_back(0);  // a demo without still times: its first frame
  return result;
}
}  // namespace

StillSpec middleStill(const demos::DemoInfo& info, const GoldenSettings& settings) {
  const auto frames = stillFrames(info, settings);
  const int frame = frames[frames.size() / 2];
  return {frame, overlaysOf(info, settings), demos::stillName(info.name, frame)};
}

std::vector<StillSpec> planStills(const demos::DemoInfo& info, const GoldenSettings& settings) {
  std::vector<StillSpec> plan;
  for (int frame : stillFrames(info, settings)) {
    plan.push_back({frame, overlaysOf(info, settings), demos::stillName(info.name, frame)});
  }
  const std::string extra = settings.extraShow;
  if (extra != "none" && extra != overlaysOf(info, settings)) {
    StillSpec s = middleStill(info, settings);
    std::string tag = extra;
    std::replace(tag.begin(), tag.end(), ',', '+');
    s.file = s.file.substr(0, s.file.size() - 4) + "_" + tag + ".png";
    s.overlays = extra;
    plan.push_back(s);
  }
  std::stable_sort(plan.begin(), plan.end(),
                   [](const StillSpec& a, const StillSpec& b) { return a.frame < b.frame; });
  return plan;
}

std::vector<RenderedStill> renderStills(const demos::DemoInfo& info,
                                        const std::vector<StillSpec>& stills) {
  Stage& s = stage();
  demos::FrameSource source(info, info.make({}, s.assets), kFps);
  std::vector<RenderedStill> rendered;
  for (const StillSpec& spec : stills) {
    const demos::Overlays overlays = demos::Overlays::parse(spec.overlays);
    demos::DrawContext context{s.renderer, overlays, s.assets, kWidth, kHeight};
    rendered.push_back({spec, source.render(spec.frame, context)});
  }
  return rendered;
}

std::filesystem::path demoGoldenDir(const std::string& demo) {
  return goldenDir() / demo;
}

}  // namespace opensim::golden
