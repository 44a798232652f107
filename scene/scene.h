// A scene file: read (TOML, with `include` and [overrides]), changed by --set, and built
// into a simulation plus what the drawing needs. Every error of the file is collected and
// thrown at once as a SceneError ("FILE:LINE:COL: key: expected ...").
#pragma once

#include <toml++/toml.h>

#include <Eigen/Core>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "scene/diagnostics.h"
#include "scene/kinds.h"
#include "scene/merges.h"
#include "scene/reader.h"
#include "sim/emitter.h"

namespace opensim::scene {

struct SceneParam {
  std::string name, help;
  double value = 0, min = 0, max = 0;
  bool integer = false;
  std::vector<std::string> choices;  // a word parameter: its words (value unused)
  std::string word;                  // and its word
};

// A particle set or an emitter as the generic view draws it.
struct SetLook {
  std::string name, style;
  int first = 0, count = 0;
  double radius = 1, size = 1;
  Eigen::Vector4d color{1, 1, 1, 1};
  std::filesystem::path texture;  // sprites; empty: a soft spot
  bool additive = true;           // sprites' blend
  // An emitter's: only its living particles are drawn, coloured and sized by age.
  const sim::Emitter* emitter = nullptr;
  std::vector<Eigen::Vector4d> colors;    // over life, evenly spaced
  std::vector<double> sizes;              // over life, factors
  int trail = 0;                          // trails: frames kept
  std::shared_ptr<const sim::Mesh> mesh;  // surface: the set's mesh
};

struct Look {
  std::string view;
  double size = 100;
  std::string camera = "orbit";  // orbit, fixed, follow
  sim::Keyframes<Eigen::Vector3d> target{Eigen::Vector3d::Zero()}, eye{Eigen::Vector3d::Zero()};
  sim::Keyframes<double> distance{2.0}, azimuth{30.0}, elevation{20.0};
  double spin = 0;
  int follow = -1;  // follow: the particle's index in the system
  bool ground = true;
  double groundY = 0;
  double overlayScale = 0, fieldArrow = 0;  // 0: from size, from the cells
  Eigen::Vector4d background{0, 0, 0, 1}, backgroundBottom{0, 0, 0, 1};
  std::string sprites = "auto";  // how additive sprites are drawn: auto, gl, splat
};

struct Accuracy {
  std::string measure, sizeName;
  double tolerance = 1e-3;
  int referenceSubsteps = 256;
};

// A built scene. `sim` is the caller's: build() fills it.
struct Scene {
  std::string name, title, description, section, overlays;
  double length = 10;
  std::vector<double> stills;
  std::string integrator;
  std::string solverReason;    // [solver] reason: empty when the sweep chose the solver
  double solverTolerance = 0;  // [solver] tolerance: renders choose the solver at it (0: none)
  double dt = 1.0 / 30;
  int substeps = 0;  // a frame's solver steps; 0: from dt
  // Simulated seconds per video second.
  double timelapse = 1;
  std::vector<SceneParam> params;
  std::vector<ReadKey> keys;  // every key read, dotted (list --params, --set)
  std::vector<SetLook> sets;
  std::map<std::string, SetRange> ranges;
  std::vector<const sim::SpringList*> springs;
  std::vector<std::shared_ptr<sim::Emitter>> emitters;  // updated after every solver step
  std::vector<std::function<void(double)>> animations;  // keyframed values, at a time
  std::vector<TimedEvent> events;                       // by time, in the order written
  std::vector<const sim::VectorField*> fields;          // the voxel fields (overlay)
  std::vector<ColliderShape> colliderShapes;            // boxes and meshes, for the generic view
  std::vector<std::shared_ptr<Merge>> merges;           // merge colliders (scene/merges.h)
  Look look;
  Accuracy accuracy;
};

// Not copyable: toml++ copies lose the source places (read the file again instead).
class SceneSource {
 public:
  SceneSource(SceneSource&&) = default;
  SceneSource& operator=(SceneSource&&) = default;

  // Reads the file and what it includes; throws SceneError (a syntax error, a missing
  // include, a bad [overrides] path).
  static SceneSource read(const std::filesystem::path& file);
  // Applies "key=value" assignments: a [params] name, a [solver] key (integrator, dt), or
  // a dotted path to any key (sets.rope.count=30). The value is TOML (a number, true,
  // [0, 1, 0], "text"), or else taken as a string. Throws SceneError for a malformed one.
  void set(const std::vector<std::string>& assignments);
  // Builds into `sim` (whose integrator it sets); throws SceneError with every error.
  Scene build(sim::Simulation& sim, const std::filesystem::path& assets) const;

  const std::filesystem::path& file() const { return file_; }
  std::string name() const { return file_.stem().string(); }

 private:
  SceneSource() = default;
  std::filesystem::path file_;
  toml::table tree_;
  std::vector<std::string> files_;  // the file and its includes, includes first
};

// "emitter.sparks.rate=2000" as "emitters.sparks.rate=2000": a named table may be called by
// its singular (emitter, set, force, collider); anything else is returned as it is.
std::string canonicalAssignment(const std::string& assignment);

// Checks a file completely (reads and builds it): the errors, none when it is valid.
std::vector<Diagnostic> check(const std::filesystem::path& file,
                              const std::filesystem::path& assets);

}  // namespace opensim::scene
