// The scene commands: `opensim check FILE...`, `opensim new NAME [--from SCENE]`,
// `opensim scene --schema|--markdown`, and `--scenes DIR` on list and render.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace opensim::demos {

// Every error of each file on `err` as FILE:LINE:COL lines; returns 0 when all are valid, 2
// otherwise. Writes nothing.
int checkScenes(const std::vector<std::string>& files, std::FILE* out, std::FILE* err);
// The text of a new scene: a commented starting point, or a copy of `from` (a demo name or a
// file) with a header saying where it came from.
std::string newSceneText(const std::string& name, const std::string& from);

void addSceneCommands(CLI::App& app, std::function<void(int)> setExit);

}  // namespace opensim::demos
