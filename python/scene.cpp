#include "python/scene.h"

#include <pybind11/pybind11.h>

#include <algorithm>
#include <cstdio>

#include "app/render_job.h"
#include "demos/error_measures.h"
#include "python/bindings.h"
#include "python/python_scene.h"
#include "render/context.h"
#include "render/mp4_writer.h"
#include "render/renderer.h"

namespace opensim::python {
namespace py = pybind11;
namespace fs = std::filesystem;

namespace {

void checkFps(int fps) {
  if (fps <= 0 || fps > 1000)
    throw demos::ParamError("Scene: fps must be in [1, 1000], got " + std::to_string(fps));
}

const demos::DemoInfo& builtinOrFile(const std::string& nameOrPath) {
  const auto& all = demos::registry();
  for (const auto& d : all)
    if (d.name == nameOrPath) return d;
  // A scene file (NAME.toml, checked and loaded with every error at once) or a builtin name;
  // throws ParamError listing the valid names.
  return demos::findDemo(nameOrPath);
}

std::string keyOf(const std::string& assignment) {
  return assignment.substr(0, assignment.find('='));
}

// A renderer of the request's size over a fresh off-screen context.
struct Canvas {
  render::OffscreenContext context;
  render::Renderer renderer;
  explicit Canvas(const RenderRequest& r)
      : context({r.width, r.height, r.samples}), renderer(context, demos::locateShaders()) {}
};

}  // namespace

Scene::Scene(const std::string& nameOrPath, std::vector<std::string> assignments, int fps)
    : info_(&builtinOrFile(nameOrPath)),
      assignments_(std::move(assignments)),
      assets_(demos::Assets::locate()),
      fps_(fps) {
  checkFps(fps);
  source_ = std::make_unique<demos::FrameSource>(*info_, info_->make(assignments_, assets_), fps);
}

Scene::Scene(std::shared_ptr<sim::Simulation> simulation, double maxDt, std::string title, int fps)
    : assets_(demos::Assets::locate()), fps_(fps), pythonSimulation_(std::move(simulation)) {
  checkFps(fps);
  if (!pythonSimulation_) throw std::invalid_argument("Scene: no simulation given");
  ownInfo_.name = "python";
  ownInfo_.title = std::move(title);
  ownInfo_.defaultSeconds = 5;
  source_ = std::make_unique<demos::FrameSource>(
      ownInfo_, std::make_unique<SimulationScene>(pythonSimulation_, maxDt), fps);
}

const sim::Simulation& Scene::simulation() const {
  if (pythonSimulation_) return *pythonSimulation_;
  return demos::simulationOf(demo(), "Scene");
}

void Scene::step(int frames) {
  if (frames < 0)
    throw std::invalid_argument("Scene.step: frames must be >= 0, got " + std::to_string(frames));
  const int end = frame() + frames;
  while (frame() < end) {
    checkSignals();
    py::gil_scoped_release unlocked;
    source_->advanceTo(frame() + 1);
  }
}

double Scene::error() {
  if (!info_)
    throw std::invalid_argument("Scene.error: a scene built from Python states no error measure");
  const demos::ErrorMeasure& measure = info_->accuracy;
  if (!measure.needsReference) return measure.atFrame(demo(), nullptr);
  if (!reference_) {
    // As the solver sweep does (demos/solver_choice.cpp): RK4 at referenceSubsteps steps a
    // frame of simulated time, which one probe frame measures (time-lapse demos step more).
    auto probe = info_->make(assignments_, assets_);
    probe->step(1.0 / fps_);
    char dt[40];
    std::snprintf(dt, sizeof dt, "dt=%.17g", probe->time() / measure.referenceSubsteps);
    std::vector<std::string> settings;
    for (const auto& a : assignments_)
      if (keyOf(a) != "integrator" && keyOf(a) != "dt") settings.push_back(a);
    settings.insert(settings.end(), {"integrator=rk4", dt});
    reference_ = info_->make(settings, assets_);
    referenceFrame_ = 0;
  }
  while (referenceFrame_ < frame()) {
    checkSignals();
    py::gil_scoped_release unlocked;
    reference_->step(1.0 / fps_);
    ++referenceFrame_;
  }
  return measure.atFrame(demo(), &reference_->particles().positions());
}

namespace {
demos::Overlays overlaysFor(const demos::DemoInfo& info, const RenderRequest& r) {
  return demos::Overlays::parse(r.show.value_or(info.defaultOverlays));
}
}  // namespace

image::Image Scene::still(const RenderRequest& request) {
  const demos::Overlays overlays = overlaysFor(info(), request);
  py::gil_scoped_release unlocked;
  Canvas canvas(request);
  demos::DrawContext context{canvas.renderer, overlays, assets_, request.width, request.height};
  if (builtin()) return source_->render(frame(), context);
  demo().draw(context);
  return canvas.renderer.finishFrame();
}

void Scene::render(const fs::path& path, std::optional<double> seconds,
                   const RenderRequest& request) {
  const demos::Overlays overlays = overlaysFor(info(), request);
  const int frames = demos::frameCount(seconds.value_or(info().defaultSeconds), fps_);
  std::optional<py::gil_scoped_release> unlocked(std::in_place);
  Canvas canvas(request);
  demos::DrawContext context{canvas.renderer, overlays, assets_, request.width, request.height};
  render::Mp4Writer video(path, request.width, request.height, render::VideoOptions{fps_});
  const int first = frame();
  for (int i = 0; i < frames; ++i) {
    unlocked.reset();
    if (PyErr_CheckSignals() != 0) {
      if (i > 0) video.finish();  // a playable video of the frames done so far
      throw py::error_already_set();
    }
    unlocked.emplace();
    source_->advanceTo(first + i);
    image::Image img = video.recycledFrame();
    if (builtin()) {
      img = demos::drawFrame(*info_, demo(), context);
    } else {
      demo().draw(context);
      canvas.renderer.finishFrame(img);
    }
    video.addFrame(std::move(img));
  }
  video.finish();
}

}  // namespace opensim::python
