// The generic data-driven demo: a scene file (scene/scene.h) built into a ParticleDemo and
// drawn by the view its [look] names (scene_views.cpp). The thesis's demos are such files in
// scenes/; `opensim render rope` and `opensim render scenes/rope.toml` are the same run.
#pragma once

#include <deque>
#include <filesystem>

#include "demos/particle_demo.h"
#include "scene/scene.h"

namespace opensim::demos {

class SceneDemo : public ParticleDemo {
 public:
  // Throws scene::SceneError with every error of the file.
  SceneDemo(const scene::SceneSource& source, const Assets& assets);
  void step(double frameSeconds) override;  // and keeps the frames trails draw
  void draw(DrawContext& context) const override;
  const scene::Scene& scene() const { return scene_; }
  // The particle positions of the last frames, newest last (as many as the longest trail).
  const std::deque<Eigen::Matrix3Xf>& history() const { return history_; }
  // The particles as built, before the first step (a view's orbit prediction).
  const Eigen::Matrix3Xd& startPositions() const { return startPositions_; }
  const Eigen::Matrix3Xd& startVelocities() const { return startVelocities_; }
  // |E - E0| / |E0| since the start, 0 once a merge took energy away (the energy-and-deviation
  // measure; E0 is kept only for it).
  double energyDrift() const;
  // The solver, and the time-lapse when [solver] timelapse is not 1.
  std::string solverLabel() const override;

 protected:
  void afterStep(double dt) override;  // the emitters, keyframed values, events
  // The emitters, the events' timeline and random streams, the trails' frames and the merge
  // times (the rest is the particles').
  void saveExtra(StateWriter& out) const override;
  void restoreExtra(StateReader& in) override;

 private:
  void timeline();  // keyframed values and due events at the current time
  scene::Scene scene_;
  size_t historyFrames_ = 0;
  std::deque<Eigen::Matrix3Xf> history_;
  Eigen::Matrix3Xd startPositions_, startVelocities_;
  double startEnergy_ = 0;
};

// A view: how a scene is drawn (its camera, its sets' styles, its decorations). The generic
// "orbit" view draws any scene; others are named components a scene picks with look.view.
using View = void (*)(const SceneDemo& demo, DrawContext& context);
// The view of that name; null when none is registered (a test checks every name the schema
// allows has one).
View findView(const std::string& name);

// The registry entry of a scene file: its title, parameters (its [params], integrator, dt
// and every key it sets, dotted), error measure and factory. Throws ParamError carrying
// every FILE:LINE:COL error of a bad file.
DemoInfo sceneDemoInfo(const std::filesystem::path& file);

// The built-in scenes folder: $OPENSIM_SCENES_BUILTIN, beside the executable, or the source tree.
std::filesystem::path locateScenes();

}  // namespace opensim::demos
