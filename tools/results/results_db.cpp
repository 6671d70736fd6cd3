#include "tools/results/results_db.h"

#include <sqlite3.h>

#include <cmath>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fmt/format.h>

#include "tools/report/run_report.h"

namespace hudsim::results {

namespace {

constexpr int kSchemaVersion = 1;
constexpr int kBusyTimeoutMs = 30000;  // a batch of many processes writing at once waits, never fails

const char* const kSchema = R"sql(
CREATE TABLE IF NOT EXISTS runs (
  id INTEGER PRIMARY KEY,
  trainee TEXT NOT NULL, scenario TEXT, scenario_file TEXT, machine TEXT, driver TEXT,
  started_at TEXT, status TEXT NOT NULL, outcome TEXT, breakdown TEXT,
  score REAL, passed INTEGER, sand_delivered_kg REAL, fuel_used_pct REAL, max_roll_deg REAL,
  duration_s REAL, wall_time_s REAL, recording TEXT, report TEXT, state_hash TEXT, seed INTEGER,
  batch TEXT, run_key TEXT, params TEXT, exit_code INTEGER);
CREATE INDEX IF NOT EXISTS runs_trainee ON runs (trainee, id);
CREATE INDEX IF NOT EXISTS runs_batch ON runs (batch, run_key);
CREATE TABLE IF NOT EXISTS score_parts (
  run_id INTEGER NOT NULL REFERENCES runs (id) ON DELETE CASCADE,
  position INTEGER NOT NULL, name TEXT, kind TEXT, detail TEXT, count INTEGER, seconds REAL, points REAL,
  PRIMARY KEY (run_id, position));
)sql";

// A prepared statement, finalized on scope exit.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr) != SQLITE_OK) stmt_ = nullptr;
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  bool ok() const { return stmt_ != nullptr; }
  sqlite3_stmt* get() { return stmt_; }
  void bind(int i, const std::string& s) { sqlite3_bind_text(stmt_, i, s.c_str(), static_cast<int>(s.size()), SQLITE_TRANSIENT); }
  void bind_or_null(int i, const std::string& s) {
    if (s.empty()) sqlite3_bind_null(stmt_, i);
    else bind(i, s);
  }
  void bind(int i, double v) {
    if (std::isfinite(v)) sqlite3_bind_double(stmt_, i, v);
    else sqlite3_bind_null(stmt_, i);
  }
  void bind(int i, std::int64_t v) { sqlite3_bind_int64(stmt_, i, v); }
  std::string text(int c) {
    const unsigned char* t = sqlite3_column_text(stmt_, c);
    return t ? reinterpret_cast<const char*>(t) : "";
  }
  double real(int c) { return sqlite3_column_type(stmt_, c) == SQLITE_NULL ? NAN : sqlite3_column_double(stmt_, c); }
  std::int64_t integer(int c) { return sqlite3_column_int64(stmt_, c); }

 private:
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

}  // namespace

RunRecord record_from_report(const report::RunReport& r) {
  RunRecord rec;
  rec.scenario = r.scenario_name;
  rec.scenario_file = r.scenario_file;
  rec.machine = r.machine_name;
  rec.driver = r.driver;
  rec.outcome = r.outcome;
  rec.breakdown = r.breakdown;
  rec.score = r.score;
  rec.passed = r.passed;
  rec.sand_delivered_kg = r.sand_delivered_kg;
  rec.fuel_used_pct = r.fuel_used_pct;
  rec.max_roll_deg = r.max_roll_deg;
  rec.duration_s = r.sim_time_s;
  rec.wall_time_s = r.wall_time_s;
  rec.state_hash = fmt::format("0x{:016x}", r.state_hash);
  rec.seed = static_cast<std::int64_t>(r.seed);
  for (const auto& l : r.score_lines) rec.parts.push_back({l.name, l.kind, l.detail, l.count, l.seconds, l.points});
  return rec;
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string default_results_path() {
  if (const char* p = std::getenv("HUDSIM_RESULTS"); p && *p) return p;
  if (const char* x = std::getenv("XDG_DATA_HOME"); x && *x) return (std::filesystem::path(x) / "hudsim" / "results.db").string();
  if (const char* h = std::getenv("HOME"); h && *h)
    return (std::filesystem::path(h) / ".local" / "share" / "hudsim" / "results.db").string();
  return {};
}

ResultsDb::ResultsDb(const std::string& path, Mode mode) : path_(path) {
  if (path.empty()) throw ResultsError("no results database: give --results FILE or set HUDSIM_RESULTS");
  std::error_code ec;
  if (mode == Mode::kReadOnly) {
    if (!std::filesystem::exists(path, ec)) throw ResultsError(fmt::format("{}: no such results database", path));
  } else {
    const auto dir = std::filesystem::path(path).parent_path();
    if (!dir.empty()) std::filesystem::create_directories(dir, ec);
  }
  const int flags = mode == Mode::kReadOnly ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
  if (sqlite3_open_v2(path.c_str(), &db_, flags, nullptr) != SQLITE_OK) fail("cannot open");
  sqlite3_busy_timeout(db_, kBusyTimeoutMs);
  sqlite3_extended_result_codes(db_, 1);
  // Reading the header is the first access: a file that is not a database fails here.
  std::int64_t v = 0, objects = 0;
  {
    Statement version(db_, "PRAGMA user_version");
    if (!version.ok() || sqlite3_step(version.get()) != SQLITE_ROW) fail("not a results database");
    v = version.integer(0);
    Statement tables(db_, "SELECT count(*) FROM sqlite_master");
    if (!tables.ok() || sqlite3_step(tables.get()) != SQLITE_ROW) fail("not a results database");
    objects = tables.integer(0);
  }  // both finalized: no read transaction stays open
  if (v == 0 && objects > 0) throw ResultsError(fmt::format("{}: an SQLite database of another program (no hudsim results schema)", path));
  if (v > kSchemaVersion)
    throw ResultsError(fmt::format("{}: results schema version {} is newer than this program's ({})", path, v, kSchemaVersion));
  if (mode == Mode::kReadOnly) {
    if (v == 0) throw ResultsError(fmt::format("{}: an empty database (no runs stored yet)", path));
    return;
  }
  exec("PRAGMA journal_mode = WAL");
  exec("PRAGMA synchronous = NORMAL");
  exec("PRAGMA foreign_keys = ON");
  if (v == 0) {
    exec("BEGIN IMMEDIATE");
    exec(kSchema);
    exec(fmt::format("PRAGMA user_version = {}", kSchemaVersion).c_str());
    exec("COMMIT");
  }
}

ResultsDb::~ResultsDb() { sqlite3_close_v2(db_); }

void ResultsDb::fail(const std::string& what) const {
  const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
  throw ResultsError(fmt::format("{}: {}: {}", path_, what, why));
}

void ResultsDb::exec(const char* sql) const {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string why = err ? err : sqlite3_errmsg(db_);
    sqlite3_free(err);
    if (sqlite3_get_autocommit(db_) == 0) sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw ResultsError(fmt::format("{}: {}", path_, why));
  }
}

std::int64_t ResultsDb::add(const RunRecord& r) {
  exec("BEGIN IMMEDIATE");
  Statement s(db_,
              "INSERT INTO runs (trainee, scenario, scenario_file, machine, driver, started_at, status, outcome, breakdown, "
              "score, passed, sand_delivered_kg, fuel_used_pct, max_roll_deg, duration_s, wall_time_s, recording, report, "
              "state_hash, seed, batch, run_key, params, exit_code) "
              "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15, ?16, ?17, ?18, ?19, ?20, ?21, ?22, ?23, ?24)");
  auto rollback = [&](const char* what) {
    const std::string why = sqlite3_errmsg(db_);
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw ResultsError(fmt::format("{}: {}: {}", path_, what, why));
  };
  if (!s.ok()) rollback("cannot store the run");
  s.bind(1, r.trainee);
  s.bind_or_null(2, r.scenario);
  s.bind_or_null(3, r.scenario_file);
  s.bind_or_null(4, r.machine);
  s.bind_or_null(5, r.driver);
  s.bind_or_null(6, r.started_at);
  s.bind(7, r.status);
  s.bind_or_null(8, r.outcome);
  s.bind_or_null(9, r.breakdown);
  s.bind(10, r.score);
  s.bind(11, std::int64_t{r.passed ? 1 : 0});
  s.bind(12, r.sand_delivered_kg);
  s.bind(13, r.fuel_used_pct);
  s.bind(14, r.max_roll_deg);
  s.bind(15, r.duration_s);
  s.bind(16, r.wall_time_s);
  s.bind_or_null(17, r.recording);
  s.bind_or_null(18, r.report);
  s.bind_or_null(19, r.state_hash);
  s.bind(20, r.seed);
  s.bind_or_null(21, r.batch);
  s.bind_or_null(22, r.run_key);
  s.bind_or_null(23, r.params);
  s.bind(24, std::int64_t{r.exit_code});
  if (sqlite3_step(s.get()) != SQLITE_DONE) rollback("cannot store the run");
  const std::int64_t id = sqlite3_last_insert_rowid(db_);
  Statement p(db_, "INSERT INTO score_parts (run_id, position, name, kind, detail, count, seconds, points) "
                   "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)");
  if (!p.ok()) rollback("cannot store the score parts");
  for (std::size_t i = 0; i < r.parts.size(); ++i) {
    const ScorePart& part = r.parts[i];
    sqlite3_reset(p.get());
    p.bind(1, id);
    p.bind(2, static_cast<std::int64_t>(i));
    p.bind(3, part.name);
    p.bind(4, part.kind);
    p.bind(5, part.detail);
    p.bind(6, std::int64_t{part.count});
    p.bind(7, part.seconds);
    p.bind(8, part.points);
    if (sqlite3_step(p.get()) != SQLITE_DONE) rollback("cannot store the score parts");
  }
  exec("COMMIT");
  return id;
}

void ResultsDb::remove_incomplete(const std::string& batch, const std::string& run_key) {
  Statement s(db_, "DELETE FROM runs WHERE batch = ?1 AND run_key = ?2 AND status != 'completed'");
  if (!s.ok()) fail("cannot remove a failed run");
  s.bind(1, batch);
  s.bind(2, run_key);
  if (sqlite3_step(s.get()) != SQLITE_DONE) fail("cannot remove a failed run");
}

std::vector<RunRecord> ResultsDb::select(const char* where, const std::string& value) const {
  const std::string sql = fmt::format(
      "SELECT id, trainee, scenario, scenario_file, machine, driver, started_at, status, outcome, breakdown, score, passed, "
      "sand_delivered_kg, fuel_used_pct, max_roll_deg, duration_s, wall_time_s, recording, report, state_hash, seed, "
      "batch, run_key, params, exit_code FROM runs WHERE {} = ?1 ORDER BY id",
      where);
  Statement s(db_, sql.c_str());
  if (!s.ok()) fail("cannot read the runs");
  s.bind(1, value);
  std::vector<RunRecord> out;
  int rc;
  while ((rc = sqlite3_step(s.get())) == SQLITE_ROW) {
    RunRecord r;
    r.id = s.integer(0);
    r.trainee = s.text(1);
    r.scenario = s.text(2);
    r.scenario_file = s.text(3);
    r.machine = s.text(4);
    r.driver = s.text(5);
    r.started_at = s.text(6);
    r.status = s.text(7);
    r.outcome = s.text(8);
    r.breakdown = s.text(9);
    r.score = s.real(10);
    r.passed = s.integer(11) != 0;
    r.sand_delivered_kg = s.real(12);
    r.fuel_used_pct = s.real(13);
    r.max_roll_deg = s.real(14);
    r.duration_s = s.real(15);
    r.wall_time_s = s.real(16);
    r.recording = s.text(17);
    r.report = s.text(18);
    r.state_hash = s.text(19);
    r.seed = s.integer(20);
    r.batch = s.text(21);
    r.run_key = s.text(22);
    r.params = s.text(23);
    r.exit_code = static_cast<int>(s.integer(24));
    out.push_back(std::move(r));
  }
  if (rc != SQLITE_DONE) fail("cannot read the runs");
  Statement p(db_, "SELECT name, kind, detail, count, seconds, points FROM score_parts WHERE run_id = ?1 ORDER BY position");
  if (!p.ok()) fail("cannot read the score parts");
  for (RunRecord& r : out) {
    sqlite3_reset(p.get());
    p.bind(1, r.id);
    while ((rc = sqlite3_step(p.get())) == SQLITE_ROW)
      r.parts.push_back({p.text(0), p.text(1), p.text(2), static_cast<int>(p.integer(3)), p.real(4), p.real(5)});
    if (rc != SQLITE_DONE) fail("cannot read the score parts");
  }
  return out;
}

std::vector<RunRecord> ResultsDb::runs_of_trainee(const std::string& trainee) const { return select("trainee", trainee); }
std::vector<RunRecord> ResultsDb::runs_of_batch(const std::string& batch) const { return select("batch", batch); }

std::vector<std::string> ResultsDb::trainees() const {
  Statement s(db_, "SELECT DISTINCT trainee FROM runs ORDER BY trainee");
  if (!s.ok()) fail("cannot read the trainees");
  std::vector<std::string> out;
  int rc;
  while ((rc = sqlite3_step(s.get())) == SQLITE_ROW) out.push_back(s.text(0));
  if (rc != SQLITE_DONE) fail("cannot read the trainees");
  return out;
}

}  // namespace hudsim::results
