// The template every demo follows (Box2D-samples style): a small class whose constructor
// builds the scene from its parameters, `step` advances the simulation by one video frame and
// `draw` draws the current state. Each demo is one .cpp file in demos/, listed once in
// registry.cpp with its name, description and thesis section.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "demos/params.h"

namespace opensim::sim {
class ParticleSystem;
}
namespace opensim::render {
class Renderer;
}

namespace opensim::demos {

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
  virtual double time() const = 0;
  // Short solver description for the overlay, e.g. "RK4, dt 0.01".
  virtual std::string solverLabel() const = 0;
};

// How a demo measures its own error, so that its default solver can be chosen by measurement
// (docs/accuracy/demos.md, `opensim bench demos`) and `opensim render --tolerance X` can pick
// one: the default integrator and step are the cheapest that keep this error under
// `tolerance` over the demo's default length at 30 frames a second.
struct ErrorMeasure {
  std::string what;        // e.g. "max particle distance from the reference / 20"
  double tolerance = 1e-3;  // the tolerance the default solver meets
  // The run's error at the current frame. `reference` holds the particle positions of the
  // same demo at the same frame, stepped with RK4 at referenceSubsteps sub-steps a frame
  // (null when needsReference is false). A run's error is the largest over its frames.
  std::function<double(const Demo& run, const Eigen::Matrix3Xd* reference)> atFrame;
  bool needsReference = true;
  int referenceSubsteps = 256;  // 4x the finest step the sweep tries
};

struct DemoInfo {
  std::string name;         // command-line name, e.g. "charges"
  std::string title;        // overlay title, e.g. "Electric charges"
  std::string description;  // one line
  std::string section;      // thesis section, e.g. "5.1.1"
  double defaultSeconds = 10;
  std::vector<double> stillTimes;  // moments (s) written as PNG by default
  std::string defaultOverlays;     // used when --show is not given, e.g. "velocities,forces"
  std::vector<ParamSpec> params;
  ErrorMeasure accuracy;  // see ErrorMeasure; every demo states one
  std::function<std::unique_ptr<Demo>(const Params&, const Assets&)> create;

  // Resolves `assignments` against `params` and builds the demo.
  std::unique_ptr<Demo> make(const std::vector<std::string>& assignments,
                             const Assets& assets) const;
};

// Every demo, in thesis order.
const std::vector<DemoInfo>& registry();
// Throws ParamError listing the valid names if `name` is unknown.
const DemoInfo& findDemo(const std::string& name);

}  // namespace opensim::demos
