// A scene file: read (TOML, with `include` and [overrides]), changed by --set, and built
// into a simulation plus what the drawing needs. Every error of the file is collected and
// thrown at once as a SceneError ("FILE:LINE:COL: key: expected ...").
#pragma once

#include <toml++/toml.h>

#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "scene/diagnostics.h"
#include "scene/kinds.h"
#include "scene/reader.h"

namespace opensim::scene {

struct SceneParam {
  std::string name, help;
  double value = 0, min = 0, max = 0;
  bool integer = false;
};

// A particle set as the generic view draws it.
struct SetLook {
  std::string name, style;
  int first = 0, count = 0;
  double radius = 1;
  Eigen::Vector4d color{1, 1, 1, 1};
};

struct Look {
  std::string view;
  double size = 100;
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  double distance = 2, azimuth = 30, elevation = 20, spin = 0;
  bool ground = true;
  double groundY = 0;
  Eigen::Vector4d background{0, 0, 0, 1};
};

struct Accuracy {
  std::string measure, sizeName;
  double tolerance = 1e-3;
};

// A built scene. `sim` is the caller's: build() fills it.
struct Scene {
  std::string name, title, description, section, overlays;
  double length = 10;
  std::vector<double> stills;
  std::string integrator;
  double dt = 1.0 / 30;
  std::vector<SceneParam> params;
  std::vector<ReadKey> keys;  // every key read, dotted (list --params, --set)
  std::vector<SetLook> sets;
  std::map<std::string, SetRange> ranges;
  std::vector<const sim::SpringList*> springs;
  std::vector<ColliderShape> colliderShapes;  // boxes and meshes, for the generic view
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

// Checks a file completely (reads and builds it): the errors, none when it is valid.
std::vector<Diagnostic> check(const std::filesystem::path& file,
                              const std::filesystem::path& assets);

}  // namespace opensim::scene
