#include "demos/visual_measure.h"

#include <algorithm>
#include <numeric>

#include "image/compare.h"
#include "image/flip.h"
#include "render/context.h"
#include "render/renderer.h"

namespace opensim::demos {

VisualBounds VisualBounds::standard() {
  const double jnd = image::defaultPerceptualThreshold(image::Metric::FLIP);
  return {jnd, jnd / 20};
}

bool scoredFrame(int frame, int frames) {
  return frame > 0 && (frame % kEveryNthFrame == 0 || frame == frames - 1);
}

void FlipScore::takeWorst(const FlipScore& other) {
  mean = std::max(mean, other.mean);
  worst = std::max(worst, other.worst);
}

double FlipScore::against(const VisualBounds& bounds) const {
  return std::max(mean / bounds.mean, worst / bounds.worst);
}

FlipScore flipScore(const image::Image& reference, const image::Image& run) {
  const std::vector<float> map = image::flipErrorMap(reference, run);
  FlipScore s;
  if (map.empty()) return s;
  s.mean = std::accumulate(map.begin(), map.end(), 0.0) / double(map.size());
  s.worst = *std::max_element(map.begin(), map.end());
  return s;
}

struct SceneRenderer::Gl {
  render::OffscreenContext context;
  render::Renderer renderer;
  Gl()
      : context(render::ContextOptions{kVisualWidth, kVisualHeight, 4}),
        renderer(context, locateShaders()) {}
};

SceneRenderer::SceneRenderer(const Assets& assets) : gl_(std::make_unique<Gl>()), assets_(assets) {}
SceneRenderer::~SceneRenderer() = default;

image::Image SceneRenderer::render(const DemoInfo& info, const Demo& demo) {
  const Overlays overlays = Overlays::parse(info.defaultOverlays);
  DrawContext context{gl_->renderer, overlays, assets_, kVisualWidth, kVisualHeight};
  demo.draw(context);
  return gl_->renderer.finishFrame();
}

}  // namespace opensim::demos
