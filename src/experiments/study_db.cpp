#include "study_db.hpp"

#include <sqlite3.h>

#include <memory>

#include "terranav/core/error.hpp"

namespace terranav::study {

namespace {

const char* const kSchema = R"sql(
CREATE TABLE IF NOT EXISTS meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS trials(
  trial_id TEXT PRIMARY KEY, trial_index INTEGER NOT NULL, scenario TEXT NOT NULL,
  family TEXT NOT NULL, task INTEGER NOT NULL, seed INTEGER NOT NULL, method TEXT NOT NULL,
  fingerprint TEXT NOT NULL, status TEXT NOT NULL, reached INTEGER NOT NULL,
  safe INTEGER NOT NULL, physically_safe INTEGER, steps INTEGER NOT NULL,
  sim_time_s REAL NOT NULL, path_length_m REAL NOT NULL, final_distance_m REAL NOT NULL,
  first_fault TEXT NOT NULL, events TEXT NOT NULL, control_mean_ms REAL NOT NULL,
  wall_time_s REAL NOT NULL, build_id TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS trial_levels(trial_id TEXT NOT NULL, position INTEGER NOT NULL,
  factor TEXT NOT NULL, level TEXT NOT NULL, PRIMARY KEY(trial_id, factor));
CREATE TABLE IF NOT EXISTS steps(trial_id TEXT NOT NULL, step INTEGER NOT NULL,
  x REAL NOT NULL, y REAL NOT NULL, yaw REAL NOT NULL, v REAL, w REAL, min_cost REAL,
  collision_free INTEGER, valid INTEGER NOT NULL, goal_distance_m REAL NOT NULL,
  control_ms REAL, PRIMARY KEY(trial_id, step));
)sql";

struct StatementDeleter {
  void operator()(sqlite3_stmt* s) const { sqlite3_finalize(s); }
};
using Statement = std::unique_ptr<sqlite3_stmt, StatementDeleter>;

}  // namespace

StudyDb::StudyDb(const std::string& file) : file_(file) {
  if (sqlite3_open_v2(file.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) !=
      SQLITE_OK) {
    const std::string message = db_ ? sqlite3_errmsg(db_) : "cannot open";
    sqlite3_close(db_);
    db_ = nullptr;
    throwInputError(file, "database", "cannot open the study database: " + message, file);
  }
  sqlite3_busy_timeout(db_, 10000);
  try {
    // WAL with NORMAL sync: a commit survives a killed process without an fsync per trial.
    exec("PRAGMA journal_mode = WAL; PRAGMA synchronous = NORMAL;");
    exec(kSchema);
  } catch (const InputError&) {
    sqlite3_close(db_);  // the destructor does not run for a constructor that throws
    db_ = nullptr;
    throwInputError(file, "database", "not a study database (SQLite) or not writable", file);
  }
}

StudyDb::~StudyDb() { sqlite3_close(db_); }

void StudyDb::exec(const std::string& sql) const {
  char* error = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &error) != SQLITE_OK) {
    const std::string message = error ? error : "unknown error";
    sqlite3_free(error);
    throwInputError(file_, "database", message, sql.substr(0, 60));
  }
}

namespace {

Statement prepare(sqlite3* db, const std::string& file, const char* sql) {
  sqlite3_stmt* s = nullptr;
  if (sqlite3_prepare_v2(db, sql, -1, &s, nullptr) != SQLITE_OK)
    throwInputError(file, "database", sqlite3_errmsg(db), sql);
  return Statement(s);
}

void bindText(sqlite3_stmt* s, int i, const std::string& v) {
  sqlite3_bind_text(s, i, v.c_str(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
}

std::string columnText(sqlite3_stmt* s, int i) {
  const unsigned char* t = sqlite3_column_text(s, i);
  return t ? reinterpret_cast<const char*>(t) : "";
}

void step(sqlite3* db, const std::string& file, sqlite3_stmt* s) {
  if (sqlite3_step(s) != SQLITE_DONE) throwInputError(file, "database", sqlite3_errmsg(db), "");
}

}  // namespace

void StudyDb::setMeta(const std::string& key, const std::string& value) {
  const Statement s =
      prepare(db_, file_, "INSERT OR REPLACE INTO meta(key, value) VALUES(?1, ?2);");
  bindText(s.get(), 1, key);
  bindText(s.get(), 2, value);
  step(db_, file_, s.get());
}

std::optional<std::string> StudyDb::meta(const std::string& key) const {
  const Statement s = prepare(db_, file_, "SELECT value FROM meta WHERE key = ?1;");
  bindText(s.get(), 1, key);
  if (sqlite3_step(s.get()) != SQLITE_ROW) return std::nullopt;
  return columnText(s.get(), 0);
}

std::map<std::string, std::string> StudyDb::allMeta() const {
  std::map<std::string, std::string> out;
  const Statement s = prepare(db_, file_, "SELECT key, value FROM meta;");
  while (sqlite3_step(s.get()) == SQLITE_ROW) out[columnText(s.get(), 0)] = columnText(s.get(), 1);
  return out;
}

std::map<std::string, std::string> StudyDb::fingerprints() const {
  std::map<std::string, std::string> out;
  const Statement s = prepare(db_, file_, "SELECT trial_id, fingerprint FROM trials;");
  while (sqlite3_step(s.get()) == SQLITE_ROW) out[columnText(s.get(), 0)] = columnText(s.get(), 1);
  return out;
}

void StudyDb::insert(const TrialRow& r, const std::vector<StepRow>* steps) {
  exec("BEGIN IMMEDIATE;");
  try {
    for (const char* table : {"trial_levels", "steps"}) {
      const Statement d = prepare(
          db_, file_, (std::string("DELETE FROM ") + table + " WHERE trial_id = ?1;").c_str());
      bindText(d.get(), 1, r.trial_id);
      step(db_, file_, d.get());
    }
    const Statement s = prepare(
        db_, file_,
        "INSERT OR REPLACE INTO trials VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, "
        "?13, ?14, ?15, ?16, ?17, ?18, ?19, ?20, ?21);");
    bindText(s.get(), 1, r.trial_id);
    sqlite3_bind_int64(s.get(), 2, r.trial_index);
    bindText(s.get(), 3, r.scenario);
    bindText(s.get(), 4, r.family);
    sqlite3_bind_int(s.get(), 5, r.task);
    sqlite3_bind_int64(s.get(), 6, r.seed);
    bindText(s.get(), 7, r.method);
    bindText(s.get(), 8, r.fingerprint);
    bindText(s.get(), 9, r.status);
    sqlite3_bind_int(s.get(), 10, r.reached ? 1 : 0);
    sqlite3_bind_int(s.get(), 11, r.safe ? 1 : 0);
    if (r.physically_safe >= 0)
      sqlite3_bind_int(s.get(), 12, r.physically_safe);
    else
      sqlite3_bind_null(s.get(), 12);
    sqlite3_bind_int(s.get(), 13, r.steps);
    sqlite3_bind_double(s.get(), 14, r.sim_time_s);
    sqlite3_bind_double(s.get(), 15, r.path_length_m);
    sqlite3_bind_double(s.get(), 16, r.final_distance_m);
    bindText(s.get(), 17, r.first_fault);
    bindText(s.get(), 18, r.events);
    sqlite3_bind_double(s.get(), 19, r.control_mean_ms);
    sqlite3_bind_double(s.get(), 20, r.wall_time_s);
    bindText(s.get(), 21, r.build_id);
    step(db_, file_, s.get());
    const Statement l = prepare(db_, file_, "INSERT INTO trial_levels VALUES(?1, ?2, ?3, ?4);");
    for (std::size_t i = 0; i < r.levels.size(); ++i) {
      sqlite3_reset(l.get());
      bindText(l.get(), 1, r.trial_id);
      sqlite3_bind_int(l.get(), 2, static_cast<int>(i));
      bindText(l.get(), 3, r.levels[i].first);
      bindText(l.get(), 4, r.levels[i].second);
      step(db_, file_, l.get());
    }
    if (steps) insertSteps(r.trial_id, *steps);
    exec("COMMIT;");
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK;", nullptr, nullptr, nullptr);
    throw;
  }
}

void StudyDb::insertSteps(const std::string& trial_id, const std::vector<StepRow>& steps) {
  const Statement t = prepare(
      db_, file_, "INSERT INTO steps VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12);");
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const StepRow& p = steps[i];
    sqlite3_reset(t.get());
    sqlite3_clear_bindings(t.get());  // NULL where no command was sent
    bindText(t.get(), 1, trial_id);
    sqlite3_bind_int(t.get(), 2, static_cast<int>(i));
    sqlite3_bind_double(t.get(), 3, p.x);
    sqlite3_bind_double(t.get(), 4, p.y);
    sqlite3_bind_double(t.get(), 5, p.yaw);
    if (p.has_command) {
      sqlite3_bind_double(t.get(), 6, p.v);
      sqlite3_bind_double(t.get(), 7, p.w);
      sqlite3_bind_double(t.get(), 8, p.min_cost);
      sqlite3_bind_int(t.get(), 9, p.collision_free);
      sqlite3_bind_double(t.get(), 12, p.control_ms);
    }
    sqlite3_bind_int(t.get(), 10, p.valid ? 1 : 0);
    sqlite3_bind_double(t.get(), 11, p.goal_distance_m);
    step(db_, file_, t.get());
  }
}

std::vector<StepRow> StudyDb::steps(const std::string& trial_id) const {
  std::vector<StepRow> out;
  const Statement s = prepare(db_, file_,
                              "SELECT x, y, yaw, v, w, min_cost, collision_free, valid, "
                              "goal_distance_m, control_ms FROM steps WHERE trial_id = ?1 "
                              "ORDER BY step;");
  bindText(s.get(), 1, trial_id);
  while (sqlite3_step(s.get()) == SQLITE_ROW) {
    StepRow p;
    p.x = sqlite3_column_double(s.get(), 0);
    p.y = sqlite3_column_double(s.get(), 1);
    p.yaw = sqlite3_column_double(s.get(), 2);
    p.has_command = sqlite3_column_type(s.get(), 3) != SQLITE_NULL;
    p.v = sqlite3_column_double(s.get(), 3);
    p.w = sqlite3_column_double(s.get(), 4);
    p.min_cost = sqlite3_column_double(s.get(), 5);
    p.collision_free = sqlite3_column_int(s.get(), 6);
    p.valid = sqlite3_column_int(s.get(), 7) != 0;
    p.goal_distance_m = sqlite3_column_double(s.get(), 8);
    p.control_ms = sqlite3_column_double(s.get(), 9);
    out.push_back(p);
  }
  return out;
}

void StudyDb::pruneTo(const std::set<std::string>& keep) {
  exec("BEGIN IMMEDIATE;");
  try {
    exec("CREATE TEMP TABLE IF NOT EXISTS keep(trial_id TEXT PRIMARY KEY); DELETE FROM keep;");
    const Statement k = prepare(db_, file_, "INSERT INTO keep VALUES(?1);");
    for (const std::string& id : keep) {
      sqlite3_reset(k.get());
      bindText(k.get(), 1, id);
      step(db_, file_, k.get());
    }
    for (const char* table : {"trials", "trial_levels", "steps"})
      exec(std::string("DELETE FROM ") + table +
           " WHERE trial_id NOT IN (SELECT trial_id FROM keep);");
    exec("COMMIT;");
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK;", nullptr, nullptr, nullptr);
    throw;
  }
}

std::vector<TrialRow> StudyDb::rows() const {
  std::map<std::string, std::vector<std::pair<std::string, std::string>>> levels;
  {
    const Statement l = prepare(db_, file_,
                                "SELECT trial_id, factor, level FROM trial_levels "
                                "ORDER BY trial_id, position;");
    while (sqlite3_step(l.get()) == SQLITE_ROW)
      levels[columnText(l.get(), 0)].emplace_back(columnText(l.get(), 1), columnText(l.get(), 2));
  }
  std::vector<TrialRow> out;
  const Statement s = prepare(db_, file_, "SELECT * FROM trials ORDER BY trial_index, trial_id;");
  while (sqlite3_step(s.get()) == SQLITE_ROW) {
    TrialRow r;
    r.trial_id = columnText(s.get(), 0);
    r.trial_index = sqlite3_column_int64(s.get(), 1);
    r.scenario = columnText(s.get(), 2);
    r.family = columnText(s.get(), 3);
    r.task = sqlite3_column_int(s.get(), 4);
    r.seed = sqlite3_column_int64(s.get(), 5);
    r.method = columnText(s.get(), 6);
    r.fingerprint = columnText(s.get(), 7);
    r.status = columnText(s.get(), 8);
    r.reached = sqlite3_column_int(s.get(), 9) != 0;
    r.safe = sqlite3_column_int(s.get(), 10) != 0;
    r.physically_safe =
        sqlite3_column_type(s.get(), 11) == SQLITE_NULL ? -1 : sqlite3_column_int(s.get(), 11);
    r.steps = sqlite3_column_int(s.get(), 12);
    r.sim_time_s = sqlite3_column_double(s.get(), 13);
    r.path_length_m = sqlite3_column_double(s.get(), 14);
    r.final_distance_m = sqlite3_column_double(s.get(), 15);
    r.first_fault = columnText(s.get(), 16);
    r.events = columnText(s.get(), 17);
    r.control_mean_ms = sqlite3_column_double(s.get(), 18);
    r.wall_time_s = sqlite3_column_double(s.get(), 19);
    r.build_id = columnText(s.get(), 20);
    r.levels = levels[r.trial_id];
    out.push_back(std::move(r));
  }
  return out;
}

void StudyDb::mergeFrom(const std::string& other) {
  {
    const StudyDb in(other);  // checks it opens and has the schema
    for (const char* key : {"study", "spec_hash"}) {
      const std::optional<std::string> mine = meta(key), theirs = in.meta(key);
      TERRANAV_REQUIRE(theirs.has_value(), other, key, "not a study database", other);
      if (!mine)
        setMeta(key, *theirs);
      else
        TERRANAV_REQUIRE(*mine == *theirs, other, key,
                         "comes from another study (" + *mine + " expected)", *theirs);
    }
    for (const auto& [key, value] : in.allMeta())
      if (!meta(key)) setMeta(key, value);
  }
  const Statement a = prepare(db_, file_, "ATTACH DATABASE ?1 AS shard;");
  bindText(a.get(), 1, other);
  step(db_, file_, a.get());
  try {
    // A trial in both must agree in everything but timing and the build that ran it.
    const Statement c = prepare(
        db_, file_,
        "SELECT s.trial_id FROM shard.trials s JOIN main.trials m USING(trial_id) WHERE "
        "s.trial_index IS NOT m.trial_index OR s.fingerprint IS NOT m.fingerprint OR "
        "s.status IS NOT m.status OR s.reached IS NOT m.reached OR s.safe IS NOT m.safe OR "
        "s.physically_safe IS NOT m.physically_safe OR s.steps IS NOT m.steps OR "
        "s.sim_time_s IS NOT m.sim_time_s OR s.path_length_m IS NOT m.path_length_m OR "
        "s.final_distance_m IS NOT m.final_distance_m OR s.events IS NOT m.events LIMIT 1;");
    if (sqlite3_step(c.get()) == SQLITE_ROW)
      throwInputError(other, "trials", "a trial differs from the one already merged",
                      columnText(c.get(), 0));
    exec("BEGIN IMMEDIATE;");
    exec("INSERT OR IGNORE INTO main.trials SELECT * FROM shard.trials;");
    exec("INSERT OR IGNORE INTO main.trial_levels SELECT * FROM shard.trial_levels;");
    exec("INSERT OR IGNORE INTO main.steps SELECT * FROM shard.steps;");
    exec("COMMIT;");
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK;", nullptr, nullptr, nullptr);
    sqlite3_exec(db_, "DETACH DATABASE shard;", nullptr, nullptr, nullptr);
    throw;
  }
  exec("DETACH DATABASE shard;");
}

}  // namespace terranav::study
