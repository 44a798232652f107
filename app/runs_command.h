// `opensim runs [--out ROOT] [--where EXPR] [--sql "SELECT ..."] [--json]`: lists and queries
// the catalogue of runs (app/catalogue.h) in ROOT/runs.sqlite.
#pragma once

#include <functional>

namespace CLI {
class App;
}

namespace opensim::demos {

void addRunsCommand(CLI::App& app, std::function<void(int)> setExit);

}  // namespace opensim::demos
