// The catalogue of runs: <root>/runs.sqlite, one row per run (the thesis's SQLDataBase, done
// with SQLite). Tables: runs (one row a run; replaced = 1 once a later run with the same
// parameters took its folder), parameters (run_id, key, value), series (run_id, name, frame,
// time, value: per-frame values such as energy). WAL and a busy timeout let several renders
// into one root add their rows at once.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "app/run_record.h"

struct sqlite3;

namespace opensim::demos {

class CatalogueError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct QueryResult {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;  // NULL as ""
};

class Catalogue {
 public:
  // Opens (creating if needed) <root>/runs.sqlite. Throws CatalogueError naming the file.
  explicit Catalogue(const std::filesystem::path& root);
  ~Catalogue();
  Catalogue(const Catalogue&) = delete;
  Catalogue& operator=(const Catalogue&) = delete;

  // Adds the run (its folder name relative to the root) and its parameters in one
  // transaction; earlier rows for the same folder are marked replaced. Returns the run's id.
  std::int64_t add(const RunRecord& record, const std::string& folder);
  void addSeries(std::int64_t run, const std::string& name,
                 const std::vector<std::pair<double, double>>& timeAndValue);
  // Any SQL; throws CatalogueError with SQLite's message.
  QueryResult query(const std::string& sql) const;

 private:
  void exec(const std::string& sql) const;
  std::filesystem::path file_;
  sqlite3* db_ = nullptr;
};

}  // namespace opensim::demos
