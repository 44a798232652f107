// The interface every demo follows (Box2D-samples style): built from its parameters, `step`
// advances the simulation by one video frame and `draw` draws the current state. A demo is a
// scene file (scenes/NAME.toml, read by SceneDemo) or a C++ class in demos/; registry.cpp
// lists them with their name, description and thesis section.
#pragma once

#include <Eigen/Core>
#include <deque>
#include <filesystem>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "demos/params.h"

namespace opensim::sim {
class ParticleSystem;
class Simulation;
}  // namespace opensim::sim
namespace opensim::render {
class Renderer;
}

namespace opensim::demos {

class StateWriter;  // demos/checkpoint.h
class StateReader;

// The thesis's teaching overlays, on demand (`--show velocities,forces,springs,field`).
struct Overlays {
  bool velocities = false;  // blue
  bool forces = false;      // red
  bool springs = false;     // orange
  bool field = false;       // the voxel force field
  // Parses a comma list; throws ParamError naming the bad item and the valid ones.
  static Overlays parse(const std::string& list);
};

// A folder of the program's data (assets, shaders...): $<envVar> if set; else, from the
// executable's folder upwards, <dir>/share/opensim/<name> (installed), <dir>/<name>, or the
// source tree named in <dir>/opensim-source-dir.txt (written by CMake into the build tree),
// the first that holds `probe`. None: the installed location, for the error to name.
std::filesystem::path locateDataFolder(const std::string& name, const char* envVar,
                                       const std::filesystem::path& probe);
// The shaders folder: locateDataFolder("shaders", "OPENSIM_SHADERS", "mesh.vert").
std::filesystem::path locateShaders();

// Where assets live; a missing file is reported with the command that regenerates it.
class Assets {
 public:
  explicit Assets(std::filesystem::path root);
  // Finds the assets folder: locateDataFolder("assets", "OPENSIM_ASSETS", "meshes").
  static Assets locate();
  std::filesystem::path file(const std::string& relative) const;  // throws if missing
  const std::filesystem::path& root() const { return root_; }

 private:
  std::filesystem::path root_;
};

struct DrawContext {
  render::Renderer& renderer;
  const Overlays& overlays;
  const Assets& assets;
  int width = 0, height = 0;
};

class Demo {
 public:
  virtual ~Demo() = default;
  // Advances the simulation by one frame (a demo takes as many solver steps as its dt asks).
  virtual void step(double frameSeconds) = 0;
  // Sets the camera and draws the current state; the caller adds the title overlay.
  virtual void draw(DrawContext& context) const = 0;
  // The particles, for tests, hashes and the generic overlays.
  virtual const sim::ParticleSystem& particles() const = 0;
  // The whole simulation (forces, solver statistics), for overlays, costs and tests.
  virtual const sim::Simulation& simulation() const = 0;
  virtual double time() const = 0;
  // Short solver description for the overlay, e.g. "RK4, dt 0.01".
  virtual std::string solverLabel() const = 0;
  // Checkpoints (demos/checkpoint.h): writes everything later steps and frames depend on
  // that the constructor does not rebuild from the parameters (particles, time, random
  // generators, lifetimes, trails...). restoreState reads it into a demo made with the same
  // parameters, which then steps and draws exactly as the saved one would have. false: this
  // demo cannot, and a chunk of its render replays from frame 0 instead (as exact, slower).
  virtual bool saveState(StateWriter&) const { return false; }
  virtual void restoreState(StateReader&) {
    throw std::logic_error("restoreState: this demo has no checkpoints");
  }
};

// How a demo measures its own error, so that its default solver can be chosen by measurement
// (docs/accuracy/demos.md, `opensim bench demos`) and `opensim render --tolerance X` can pick
// one: the default integrator and step are the cheapest that keep this error under
// `tolerance` over the demo's default length at 30 frames a second.
struct ErrorMeasure {
  std::string what;         // e.g. "max particle distance from the reference / 20"
  double tolerance = 1e-3;  // the tolerance the default solver meets
  // The run's error at the current frame. `reference` holds the particle positions of the
  // same demo at the same frame, stepped with RK4 at referenceSubsteps sub-steps a frame
  // (null when needsReference is false). A run's error is the largest over its frames.
  std::function<double(const Demo& run, const Eigen::Matrix3Xd* reference)> atFrame;
  bool needsReference = true;
  int referenceSubsteps = 256;  // 4x the finest step the sweep tries
  // Empty when the default solver is the sweep's pick at `tolerance` (tests/demos/
  // solver_choice_test.cpp checks it). Otherwise why the default was chosen without the
  // sweep (its reference runs may cost minutes); the demo's own tests then back the reason.
  std::string solverReason;
  // A scene's [solver] tolerance: each render picks its solver by the sweep at this error, as
  // `--tolerance X` does (0: none; the scene's own integrator and steps are used).
  double sceneTolerance = 0;
};

struct DemoInfo {
  std::string name;         // command-line name, e.g. "charges"
  std::string title;        // overlay title, e.g. "Electric charges"
  std::string description;  // one line
  std::string section;      // thesis section, e.g. "5.1.1"; empty for an effect the thesis lacks
  double defaultSeconds = 10;
  std::vector<double> stillTimes;  // moments (s) written as PNG by default
  std::string defaultOverlays;     // used when --show is not given, e.g. "velocities,forces"
  std::vector<ParamSpec> params;
  ErrorMeasure accuracy;  // see ErrorMeasure; every demo states one
  std::function<std::unique_ptr<Demo>(const Params&, const Assets&)> create;
  // A scene file's demo: built from the raw --set assignments (already checked against
  // `params`), so only the keys given change the file. Used instead of `create` when set.
  std::function<std::unique_ptr<Demo>(const std::vector<std::string>&, const Assets&)>
      createFromSettings;
  std::filesystem::path file;  // the scene file a scene's entry was read from
  // "Title  (thesis 5.1.3)", or the title alone when there is no section.
  std::string heading() const;

  // Resolves `assignments` against `params` and builds the demo.
  std::unique_ptr<Demo> make(const std::vector<std::string>& assignments,
                             const Assets& assets) const;
};

// Every demo, in thesis order, then the scenes of the folders given to addSceneFolder.
const std::deque<DemoInfo>& registry();
// Throws ParamError listing the valid names if `name` is unknown. A name ending in .toml is
// a scene file: it is loaded (a bad one throws ParamError with every FILE:LINE:COL error)
// and added to the registry, or the registered demo built from that same file is returned.
const DemoInfo& findDemo(const std::string& name);
// Adds every *.toml scene of `folder` to the registry (`opensim list --scenes DIR`,
// $OPENSIM_SCENES); call before the registry is used to render.
void addSceneFolder(const std::filesystem::path& folder);

}  // namespace opensim::demos
