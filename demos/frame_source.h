// One video frame of a demo: the scene, then the title overlay, read back as an image. Shared
// by the render job (the `opensim render` frame loop) and the golden tests, so a golden image
// is exactly the still the program writes at the same size, fps and overlays.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "demos/demo.h"
#include "image/image.h"

namespace opensim::demos {

// Frames in a run of `seconds` at `fps` (at least 1).
int frameCount(double seconds, int fps);
// The frame showing time `seconds` (frame i shows t = i / fps), clamped to [0, frames - 1].
int frameAt(double seconds, int fps, int frames);
// The still's file name: "<demo>_<frame, 5 digits>.png", e.g. "charges_00045.png".
std::string stillName(const std::string& demo, int frame);

// Text sizes in pixels (line heights) for a frame `height` pixels high.
struct TitleSizes {
  float title, line;
  int margin;
};
TitleSizes titleSizes(int height);
// The title overlay: demo title and thesis section, then the time and solver line, and a
// legend of the overlays that are on.
void drawTitle(render::Renderer& renderer, const DemoInfo& info, const Demo& demo, int height,
               const Overlays& overlays);
// demo.draw, drawTitle, then the read-back: the frame as the program writes it.
image::Image drawFrame(const DemoInfo& info, const Demo& demo, DrawContext& context);

// One run of a demo from t = 0, stepped 1 / fps per frame, drawing only the frames asked for
// (the simulation is the expensive part at small sizes; undrawn frames only step).
class FrameSource {
 public:
  FrameSource(const DemoInfo& info, std::unique_ptr<Demo> demo, int fps);

  // Steps until the demo shows `frame`; throws std::invalid_argument for a frame already
  // passed (a run only goes forward).
  void advanceTo(int frame);
  // advanceTo(frame), then drawFrame with `context` (its renderer, overlays and size).
  image::Image render(int frame, DrawContext& context);

  int frame() const { return frame_; }
  const Demo& demo() const { return *demo_; }
  const DemoInfo& info() const { return info_; }

 private:
  const DemoInfo& info_;
  std::unique_ptr<Demo> demo_;
  int fps_;
  int frame_ = 0;
};

}  // namespace opensim::demos
