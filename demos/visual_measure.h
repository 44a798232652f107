// The visual measure of a demo's solver (issue 15): a run's frames against the reference
// run's, rendered small without the title (whose solver line differs by design), with the
// demo's default overlays, every kEveryNthFrame-th frame and the last, scored with LDR-FLIP
// (image/flip.h) at the paper's default viewer. A run is indistinguishable from the
// reference when, on every scored frame, the mean FLIP is at most bounds.mean and no pixel's
// FLIP exceeds bounds.worst. chooseSolver (demos/solver_choice.h) sweeps with it for
// `opensim bench demos --measure visual` and `opensim render --tolerance visual`.
#pragma once

#include <memory>
#include <vector>

#include "demos/demo.h"
#include "image/image.h"

namespace opensim::demos {

struct VisualBounds {
  // No pixel over one just-noticeable difference: FLIP's error for two flat patches a HyAB
  // distance 2.3 apart (Sharma 2003), the compare tier's per-pixel threshold (about 0.10).
  double worst;
  // Mean over a frame: what one just-noticeable pixel in twenty gives (a small share of
  // a frame may sit near the limit, not the whole picture).
  double mean;
  static VisualBounds standard();
};

// The size the frames are rendered at, and which frames are scored.
inline constexpr int kVisualWidth = 320, kVisualHeight = 180, kEveryNthFrame = 30;
bool scoredFrame(int frame, int frames);

// One frame's FLIP figures, and a run's: the largest of each over its scored frames.
struct FlipScore {
  double mean = 0, worst = 0;
  void takeWorst(const FlipScore& other);
  // max(mean / bounds.mean, worst / bounds.worst): at most 1 means indistinguishable.
  double against(const VisualBounds& bounds) const;
};
FlipScore flipScore(const image::Image& reference, const image::Image& run);

// Renders demos' scenes (no title) at kVisualWidth x kVisualHeight with 4x MSAA, as the
// golden stills are drawn, on a context of its own.
class SceneRenderer {
 public:
  explicit SceneRenderer(const Assets& assets);
  ~SceneRenderer();
  image::Image render(const DemoInfo& info, const Demo& demo);

 private:
  struct Gl;
  std::unique_ptr<Gl> gl_;
  const Assets& assets_;
};

}  // namespace opensim::demos
