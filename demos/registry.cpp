// The one list of demos, in the thesis's order (chapter 5). A thesis demo is either a scene
// file in scenes/ (read by SceneDemo: the format is docs/scenes.md) or, for those not yet
// converted, a C++ class (see water.cpp); the program, the index page, the physics smoke
// test and the golden tests pick up whatever is listed here.
#include <algorithm>
#include <cstdlib>
#include <sstream>

#include "demos/demo.h"
#include "demos/scene_demo.h"

namespace opensim::demos {
namespace fs = std::filesystem;

namespace {

const DemoInfo* byFile(const std::deque<DemoInfo>& list, const fs::path& file) {
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(file, ec);
  for (const auto& d : list)
    if (!d.file.empty() && d.file == canonical) return &d;
  return nullptr;
}

void appendFolder(std::deque<DemoInfo>& list, const fs::path& folder) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) throw ParamError("scenes: no folder " + folder.string());
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(folder))
    if (entry.path().extension() == ".toml") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files)
    if (!byFile(list, f)) list.push_back(sceneDemoInfo(f));
}

DemoInfo scene(const char* name) {
  return sceneDemoInfo(locateScenes() / (std::string(name) + ".toml"));
}

std::deque<DemoInfo>& demos() {
  static std::deque<DemoInfo> list = [] {
    std::deque<DemoInfo> d = {
        scene("charges"),  // 5.1.1
        scene("planets"),
        scene("rope"),  // 5.1.3
        scene("collision"),
        scene("water"),  // 5.2.1
        scene("fireball"),
        scene("explosion"),  // 5.2.3
        scene("fireworks"),  // 5.2.4
        scene("cloth"),
        scene("reconstruction"),
        // New effects, scene files only: the thesis's "gases" and "flock" (in its table of
        // contents, with no listing), then two it lacks.
        scene("gases"),
        scene("flock"),
        scene("smoke"),
        scene("sparks"),
    };
    // $OPENSIM_SCENES: folders of the user's scenes, separated by ':'.
    if (const char* env = std::getenv("OPENSIM_SCENES"); env && *env) {
      std::stringstream folders(env);
      std::string folder;
      while (std::getline(folders, folder, ':'))
        if (!folder.empty()) appendFolder(d, folder);
    }
    return d;
  }();
  return list;
}

}  // namespace

const std::deque<DemoInfo>& registry() {
  return demos();
}

void addSceneFolder(const fs::path& folder) {
  appendFolder(demos(), folder);
}

const DemoInfo& findDemo(const std::string& name) {
  if (name.ends_with(".toml")) {
    if (const DemoInfo* d = byFile(demos(), name)) return *d;
    return demos().emplace_back(sceneDemoInfo(name));
  }
  const auto& list = demos();
  auto it = std::find_if(list.begin(), list.end(), [&](auto& d) { return d.name == name; });
  if (it != list.end()) return *it;
  std::string names;
  for (const auto& d : list) names += (names.empty() ? "" : ", ") + d.name;
  throw ParamError("unknown demo '" + name + "'; valid demos: " + names +
                   " (or 'all', or a scene file NAME.toml)");
}

}  // namespace opensim::demos
