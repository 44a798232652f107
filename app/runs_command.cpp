#include "app/runs_command.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/catalogue.h"

namespace opensim::demos {
namespace {

struct RunsArgs {
  std::filesystem::path root = "renders";
  std::string where, sql;
  bool json = false;
};

void printTable(const QueryResult& r) {
  std::vector<size_t> width(r.columns.size());
  for (size_t c = 0; c < r.columns.size(); ++c) {
    width[c] = r.columns[c].size();
    for (const auto& row : r.rows)
      width[c] = std::max(width[c], std::min<size_t>(row[c].size(), 60));
  }
  auto line = [&](const std::vector<std::string>& cells) {
    for (size_t c = 0; c < cells.size(); ++c) {
      std::printf("%-*s%s", int(width[c]), cells[c].substr(0, 60).c_str(),
                  c + 1 < cells.size() ? "  " : "\n");
    }
  };
  line(r.columns);
  for (const auto& row : r.rows) line(row);
}

void printJson(const QueryResult& r) {
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (const auto& row : r.rows) {
    nlohmann::ordered_json o = nlohmann::ordered_json::object();
    for (size_t c = 0; c < r.columns.size(); ++c) o[r.columns[c]] = row[c];
    rows.push_back(o);
  }
  std::printf("%s\n", rows.dump(2).c_str());
}

int runRuns(const RunsArgs& a) {
  if (!a.sql.empty() && !a.where.empty()) {
    std::fprintf(stderr, "opensim runs: give --where or --sql, not both\n");
    return 2;
  }
  if (!std::filesystem::exists(a.root / "runs.sqlite")) {
    std::fprintf(stderr, "opensim runs: %s: no catalogue (render into this folder first)\n",
                 (a.root / "runs.sqlite").c_str());
    return 2;
  }
  try {
    const Catalogue catalogue(a.root);
    const std::string sql =
        !a.sql.empty() ? a.sql
                       : "SELECT id, scene, folder, integrator, width || 'x' || height AS size, "
                         "frames, round(wall_seconds, 2) AS seconds, started FROM runs "
                         "WHERE replaced = 0" +
                             (a.where.empty() ? "" : " AND (" + a.where + ")") + " ORDER BY id";
    const QueryResult r = catalogue.query(sql);
    a.json ? printJson(r) : printTable(r);
    return 0;
  } catch (const CatalogueError& e) {
    std::fprintf(stderr, "opensim runs: %s\n", e.what());
    return 2;
  }
}

}  // namespace

void addRunsCommand(CLI::App& app, std::function<void(int)> setExit) {
  auto args = std::make_shared<RunsArgs>();
  CLI::App* cmd = app.add_subcommand(
      "runs",
      "List or query the catalogue of runs (ROOT/runs.sqlite: tables runs, parameters, "
      "series)");
  cmd->add_option("--out", args->root, "Output root the runs were rendered into")
      ->capture_default_str();
  cmd->add_option("--where", args->where,
                  "SQL condition on the runs table, e.g. 'integrator = \"rk4\"'");
  cmd->add_option("--sql", args->sql, "Any SQL query, e.g. \"SELECT * FROM parameters\"");
  cmd->add_flag("--json", args->json, "Print rows as a JSON array of objects");
  cmd->callback([args, setExit] { setExit(runRuns(*args)); });
}

}  // namespace opensim::demos
