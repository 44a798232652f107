#include "demos/frame_source.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <stdexcept>

#include "render/renderer.h"

namespace opensim::demos {

int frameCount(double seconds, int fps) {
  return std::max(1, int(std::lround(seconds * fps)));
}

int frameAt(double seconds, int fps, int frames) {
  return std::clamp(int(std::lround(seconds * fps)), 0, frames - 1);
}

std::string stillName(const std::string& demo, int frame) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "_%05d.png", frame);
  return demo + buf;
}

namespace {
std::string timeAndSolver(const Demo& demo) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "t = %.2f s   %s", demo.time(), demo.solverLabel().c_str());
  return buf;
}
}  // namespace

TitleSizes titleSizes(int height) {
  // DejaVu's capitals are 0.63 of the line height: height / 19 makes them 3.3 % of the frame.
  const float h = float(height);
  return {std::max(10.0f, h / 19), std::max(8.0f, h / 30), std::max(4, height / 40)};
}

void drawTitle(render::Renderer& r, const DemoInfo& info, const Demo& demo, int height,
               const Overlays& overlays) {
  const TitleSizes size = titleSizes(height);
  const render::Color white(1, 1, 1, 0.95f), grey(0.8f, 0.85f, 0.9f, 0.85f);
  r.drawText(size.margin, size.margin, info.heading(), size.title, white);
  r.drawText(size.margin, size.margin + int(size.title * 1.2f), timeAndSolver(demo), size.line,
             grey);
  // The legend of the overlays that are on, bottom left, each in its overlay's colour.
  const struct {
    bool on;
    const char* label;
    const render::Color& colour;
  } legend[] = {{overlays.velocities, "→ velocity", render::palette::velocity},
                {overlays.forces, "→ force", render::palette::force},
                {overlays.springs, "— springs", render::palette::spring}};
  int y = height - size.margin - int(size.line);
  for (auto it = std::rbegin(legend); it != std::rend(legend); ++it) {
    if (!it->on) continue;
    r.drawText(size.margin, y, it->label, size.line, it->colour);
    y -= int(size.line * 1.15f);
  }
}

void drawScene(const DemoInfo& info, const Demo& demo, DrawContext& context) {
  demo.draw(context);
  drawTitle(context.renderer, info, demo, context.height, context.overlays);
}

image::Image drawFrame(const DemoInfo& info, const Demo& demo, DrawContext& context) {
  drawScene(info, demo, context);
  return context.renderer.finishFrame();
}

FrameSource::FrameSource(const DemoInfo& info, std::unique_ptr<Demo> demo, int fps)
    : info_(info), demo_(std::move(demo)), fps_(fps) {
  if (!demo_) throw std::invalid_argument("FrameSource: " + info.name + ": no demo given");
  if (fps <= 0) {
    throw std::invalid_argument("FrameSource: " + info.name + ": fps must be > 0, got " +
                                std::to_string(fps));
  }
}

void FrameSource::advanceTo(int frame) {
  if (frame < frame_) {
    throw std::invalid_argument("FrameSource: " + info_.name + ": frame " + std::to_string(frame) +
                                " is before the current frame " + std::to_string(frame_) +
                                " (a run only goes forward)");
  }
  for (; frame_ < frame; ++frame_) demo_->step(1.0 / fps_);
}

image::Image FrameSource::render(int frame, DrawContext& context) {
  advanceTo(frame);
  return drawFrame(info_, *demo_, context);
}

void FrameSource::draw(int frame, DrawContext& context) {
  advanceTo(frame);
  drawScene(info_, *demo_, context);
}

}  // namespace opensim::demos
