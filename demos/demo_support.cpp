#include <cstdlib>
#include <sstream>
#include <unistd.h>

#include "demos/demo.h"

#ifndef OPENSIM_SOURCE_ASSETS
#define OPENSIM_SOURCE_ASSETS ""
#endif

namespace opensim::demos {
namespace fs = std::filesystem;

Overlays Overlays::parse(const std::string& list) {
  Overlays o;
  std::stringstream items(list);
  std::string item;
  while (std::getline(items, item, ',')) {
    if (item.empty() || item == "none") continue;
    if (item == "velocities") o.velocities = true;
    else if (item == "forces") o.forces = true;
    else if (item == "springs") o.springs = true;
    else if (item == "field") o.field = true;
    else if (item == "all") o.velocities = o.forces = o.springs = o.field = true;
    else
      throw ParamError("--show: unknown overlay '" + item +
                       "'; valid: velocities, forces, springs, field, all, none");
  }
  return o;
}

Assets::Assets(fs::path root) : root_(std::move(root)) {}

Assets Assets::locate() {
  if (const char* env = std::getenv("OPENSIM_ASSETS"); env && *env) return Assets(env);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  for (fs::path dir = exe.parent_path(); !ec && !dir.empty() && dir != dir.root_path();
       dir = dir.parent_path()) {
    if (fs::is_directory(dir / "assets" / "meshes", ec)) return Assets(dir / "assets");
  }
  return Assets(OPENSIM_SOURCE_ASSETS);
}

fs::path Assets::file(const std::string& relative) const {
  const fs::path path = root_ / relative;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    throw std::runtime_error(
        "missing asset " + path.string() +
        "; regenerate the assets with: cmake --build build/release --target make_assets"
        " (or set OPENSIM_ASSETS to the folder that holds them)");
  }
  return path;
}

std::unique_ptr<Demo> DemoInfo::make(const std::vector<std::string>& assignments,
                                     const Assets& assets) const {
  const Params resolved = Params::resolve(name, params, assignments);  // checks every value
  if (createFromSettings) return createFromSettings(assignments, assets);
  return create(resolved, assets);
}

std::string DemoInfo::heading() const {
  return section.empty() ? title : title + "  (thesis " + section + ")";
}

}  // namespace opensim::demos
