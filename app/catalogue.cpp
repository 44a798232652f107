#include "app/catalogue.h"

#include <sqlite3.h>

namespace opensim::demos {
namespace {

constexpr const char* kSchema = R"(
CREATE TABLE IF NOT EXISTS runs (
  id INTEGER PRIMARY KEY, folder TEXT NOT NULL, scene TEXT NOT NULL, key TEXT NOT NULL,
  started TEXT, integrator TEXT, solver TEXT, width INTEGER, height INTEGER, fps INTEGER,
  frames INTEGER, seconds REAL, overlays TEXT, seed INTEGER, wall_seconds REAL,
  state_hash TEXT, version TEXT, source_commit TEXT, command TEXT, record TEXT,
  replaced INTEGER NOT NULL DEFAULT 0);
CREATE TABLE IF NOT EXISTS parameters (
  run_id INTEGER NOT NULL REFERENCES runs(id), key TEXT NOT NULL, value TEXT);
CREATE TABLE IF NOT EXISTS series (
  run_id INTEGER NOT NULL REFERENCES runs(id), name TEXT NOT NULL, frame INTEGER,
  time REAL, value REAL);
CREATE INDEX IF NOT EXISTS parameters_by_run ON parameters(run_id);
CREATE INDEX IF NOT EXISTS series_by_run ON series(run_id, name);
)";

// A prepared statement, finalised on scope exit.
class Statement {
 public:
  Statement(sqlite3* db, const std::string& sql, const std::string& file) : db_(db) {
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt_, nullptr) != SQLITE_OK) {
      throw CatalogueError(file + ": " + sqlite3_errmsg(db) + " in: " + sql);
    }
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  Statement& bind(int i, const std::string& v) {
    sqlite3_bind_text(stmt_, i, v.c_str(), -1, SQLITE_TRANSIENT);
    return *this;
  }
  Statement& bind(int i, double v) {
    sqlite3_bind_double(stmt_, i, v);
    return *this;
  }
  Statement& bind(int i, std::int64_t v) {
    sqlite3_bind_int64(stmt_, i, v);
    return *this;
  }
  Statement& bind(int i, int v) { return bind(i, std::int64_t(v)); }
  bool step(const std::string& file) {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    throw CatalogueError(file + ": " + sqlite3_errmsg(db_));
  }
  void reset() {
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
  }
  sqlite3_stmt* get() const { return stmt_; }

 private:
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

std::string hex(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

}  // namespace

Catalogue::Catalogue(const std::filesystem::path& root) : file_(root / "runs.sqlite") {
  std::filesystem::create_directories(root);
  if (sqlite3_open(file_.c_str(), &db_) != SQLITE_OK) {
    const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    throw CatalogueError(file_.string() + ": cannot open the catalogue: " + why);
  }
  sqlite3_busy_timeout(db_, 60000);  // concurrent renders wait for each other's short writes
  try {
    exec("PRAGMA journal_mode=WAL");
    exec("BEGIN IMMEDIATE");
    exec(kSchema);
    exec("COMMIT");
  } catch (...) {
    sqlite3_close(db_);
    throw;
  }
}

Catalogue::~Catalogue() {
  sqlite3_close(db_);
}

void Catalogue::exec(const std::string& sql) const {
  char* message = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK) {
    const std::string why = message ? message : sqlite3_errmsg(db_);
    sqlite3_free(message);
    throw CatalogueError(file_.string() + ": " + why);
  }
}

std::int64_t Catalogue::add(const RunRecord& r, const std::string& folder) {
  const std::string file = file_.string();
  exec("BEGIN IMMEDIATE");
  try {
    Statement(db_, "UPDATE runs SET replaced = 1 WHERE folder = ?", file)
        .bind(1, folder)
        .step(file);
    Statement run(db_,
                  "INSERT INTO runs (folder, scene, key, started, integrator, solver, width, "
                  "height, fps, frames, seconds, overlays, seed, wall_seconds, state_hash, "
                  "version, source_commit, command, record) "
                  "VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)",
                  file);
    run.bind(1, folder).bind(2, r.scene).bind(3, r.key()).bind(4, r.started);
    run.bind(5, r.integrator).bind(6, r.solver).bind(7, r.width).bind(8, r.height);
    run.bind(9, r.fps).bind(10, r.frames).bind(11, r.seconds).bind(12, r.overlays);
    if (r.seed) run.bind(13, std::int64_t(*r.seed));
    run.bind(14, r.wallSeconds).bind(15, hex(r.stateHash)).bind(16, programVersion());
    run.bind(17, sourceCommit()).bind(18, r.command()).bind(19, r.toJson());
    run.step(file);
    const std::int64_t id = sqlite3_last_insert_rowid(db_);
    Statement param(db_, "INSERT INTO parameters (run_id, key, value) VALUES (?,?,?)", file);
    for (const auto& [k, v] : r.parameters) {
      param.bind(1, id).bind(2, k).bind(3, v).step(file);
      param.reset();
    }
    exec("COMMIT");
    return id;
  } catch (...) {
    exec("ROLLBACK");
    throw;
  }
}

void Catalogue::addSeries(std::int64_t run, const std::string& name,
                          const std::vector<std::pair<double, double>>& timeAndValue) {
  const std::string file = file_.string();
  exec("BEGIN IMMEDIATE");
  try {
    Statement row(db_, "INSERT INTO series (run_id, name, frame, time, value) VALUES (?,?,?,?,?)",
                  file);
    for (size_t i = 0; i < timeAndValue.size(); ++i) {
      row.bind(1, run).bind(2, name).bind(3, std::int64_t(i));
      row.bind(4, timeAndValue[i].first).bind(5, timeAndValue[i].second).step(file);
      row.reset();
    }
    exec("COMMIT");
  } catch (...) {
    exec("ROLLBACK");
    throw;
  }
}

QueryResult Catalogue::query(const std::string& sql) const {
  Statement stmt(db_, sql, file_.string());
  QueryResult result;
  const int n = sqlite3_column_count(stmt.get());
  for (int c = 0; c < n; ++c) result.columns.emplace_back(sqlite3_column_name(stmt.get(), c));
  while (stmt.step(file_.string())) {
    std::vector<std::string> row;
    for (int c = 0; c < n; ++c) {
      const auto* text = sqlite3_column_text(stmt.get(), c);
      row.emplace_back(text ? reinterpret_cast<const char*>(text) : "");
    }
    result.rows.push_back(std::move(row));
  }
  return result;
}

}  // namespace opensim::demos
