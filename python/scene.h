// A scene for Python: a builtin demo (demos/registry.cpp) made with parameters, or a
// Simulation built in Python, run frame by frame at `fps` (frame i shows t = i / fps, as
// `opensim render` does), with its energies, its error measure and its rendering.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "demos/frame_source.h"
#include "image/image.h"
#include "sim/simulation.h"

namespace opensim::python {

struct RenderRequest {
  int width = 1280, height = 720, samples = 4;
  std::optional<std::string> show;  // overlays; default: the demo's own
};

class Scene {
 public:
  // A builtin demo by name, with "key=value" assignments. Throws ParamError for an unknown
  // name or parameter, and std::invalid_argument for a scene file (not supported yet).
  Scene(const std::string& nameOrPath, std::vector<std::string> assignments, int fps);
  // A simulation built in Python; a frame is split into equal steps no larger than maxDt.
  Scene(std::shared_ptr<sim::Simulation> simulation, double maxDt, std::string title, int fps);
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  // Steps `frames` frames; Ctrl-C (KeyboardInterrupt) stops between frames.
  void step(int frames);
  const demos::Demo& demo() const { return source_->demo(); }
  const demos::DemoInfo& info() const { return info_ ? *info_ : ownInfo_; }
  bool builtin() const { return info_ != nullptr; }
  int frame() const { return source_->frame(); }
  int fps() const { return fps_; }
  const std::vector<std::string>& assignments() const { return assignments_; }
  const sim::Simulation& simulation() const;

  // The demo's error measure at the current frame (demos/demo.h ErrorMeasure); the RK4
  // reference it compares against is run alongside, on demand.
  double error();

  // The current frame as an image (no stepping).
  image::Image still(const RenderRequest& request);
  // An MP4 of `seconds` from the current frame on (the scene is left at the last frame
  // drawn). KeyboardInterrupt stops it between frames and keeps the frames done so far.
  void render(const std::filesystem::path& path, std::optional<double> seconds,
              const RenderRequest& request);

 private:
  const demos::DemoInfo* info_ = nullptr;  // builtin demos
  demos::DemoInfo ownInfo_;                // scenes built in Python
  std::vector<std::string> assignments_;
  demos::Assets assets_;
  int fps_;
  std::unique_ptr<demos::FrameSource> source_;
  std::shared_ptr<sim::Simulation> pythonSimulation_;
  std::unique_ptr<demos::Demo> reference_;
  int referenceFrame_ = 0;
};

}  // namespace opensim::python
