#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "demos/demo.h"
#include "scene/scene.h"

namespace opensim::demos {
namespace fs = std::filesystem;

Overlays Overlays::parse(const std::string& list) {
  Overlays o;
  std::stringstream items(list);
  std::string item;
  while (std::getline(items, item, ',')) {
    if (item.empty() || item == "none") continue;
    if (item == "velocities")
      o.velocities = true;
    else if (item == "forces")
      o.forces = true;
    else if (item == "springs")
      o.springs = true;
    else if (item == "field")
      o.field = true;
    else if (item == "all")
      o.velocities = o.forces = o.springs = o.field = true;
    else
      throw ParamError("--show: unknown overlay '" + item +
                       "'; valid: velocities, forces, springs, field, all, none");
  }
  return o;
}

Assets::Assets(fs::path root) : root_(std::move(root)) {}

fs::path locateDataFolder(const std::string& name, const char* envVar, const fs::path& probe) {
  if (const char* env = envVar ? std::getenv(envVar) : nullptr; env && *env) return env;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return fs::path("share") / "opensim" / name;
  for (fs::path dir = exe.parent_path(); !dir.empty(); dir = dir.parent_path()) {
    std::vector<fs::path> candidates = {dir / "share" / "opensim" / name, dir / name};
    if (std::ifstream marker(dir / "opensim-source-dir.txt"); marker) {
      std::string source;
      std::getline(marker, source);
      candidates.push_back(fs::path(source) / name);
    }
    for (const fs::path& c : candidates)
      if (fs::exists(c / probe, ec)) return c;
    if (dir == dir.root_path()) break;
  }
  return exe.parent_path().parent_path() / "share" / "opensim" / name;
}

fs::path locateShaders() {
  return locateDataFolder("shaders", "OPENSIM_SHADERS", "mesh.vert");
}

Assets Assets::locate() {
  return Assets(locateDataFolder("assets", "OPENSIM_ASSETS", "meshes"));
}

fs::path Assets::file(const std::string& relative) const {
  const fs::path path = root_ / relative;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    throw std::runtime_error("missing asset " + path.string() + "; " +
                             scene::regenerateAssetsHint());
  }
  return path;
}

std::unique_ptr<Demo> DemoInfo::make(const std::vector<std::string>& assignments,
                                     const Assets& assets) const {
  if (createFromSettings) {
    std::vector<std::string> settings;  // a scene's keys: `emitter.X` is `emitters.X`
    for (const auto& a : assignments) settings.push_back(scene::canonicalAssignment(a));
    Params::resolve(name, params, settings);  // checks every value
    return createFromSettings(settings, assets);
  }
  const Params resolved = Params::resolve(name, params, assignments);  // checks every value
  return create(resolved, assets);
}

std::string DemoInfo::heading() const {
  return section.empty() ? title : title + "  (thesis " + section + ")";
}

}  // namespace opensim::demos
