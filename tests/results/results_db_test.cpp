// The results database: rows written and read back with their score parts, one transaction per
// run (a process killed while writing leaves whole rows only), and bad files refused with words.
#include "tools/results/results_db.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "tools/report/run_report.h"
#include "tools/results/results_progress.h"

namespace fs = std::filesystem;
using hudsim::results::ResultsDb;
using hudsim::results::ResultsError;
using hudsim::results::RunRecord;

namespace {

fs::path fresh(const std::string& name) {
  const fs::path dir = fs::path(HUDSIM_BUILD_DIR) / "results_db_test";
  fs::create_directories(dir);
  const fs::path p = dir / name;
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(p.string() + suffix);
  return p;
}

RunRecord attempt(const std::string& trainee, double score, int n) {
  RunRecord r;
  r.trainee = trainee;
  r.scenario = "Move 1.5 t of sand";
  r.scenario_file = "content/scenarios/default.scenario";
  r.machine = "Tractor with front loader";
  r.driver = "autopilot";
  r.started_at = "2026-12-17T19:00:0" + std::to_string(n) + "Z";
  r.outcome = score >= 60 ? "success" : "breakdown";
  r.breakdown = score >= 60 ? "" : "rollover";
  r.score = score;
  r.passed = score >= 60;
  r.sand_delivered_kg = 500.0 * n;
  r.fuel_used_pct = 0.1 * n;
  r.max_roll_deg = 7.5;
  r.duration_s = 135.45;
  r.wall_time_s = NAN;
  r.recording = "run.rec";
  r.state_hash = "0x00000000deadbeef";
  r.seed = 42 + n;
  r.parts = {{"initial", "initial", "the score at the start", 0, 0.0, 100.0},
             {"tilting", "penalty", "2 points a second while: abs(cabin.roll) >= 10 deg", 0, 1.25, -2.5},
             {"delivered", "metric", "1 point per 100 kg", 0, 0.0, 15.0}};
  return r;
}

std::int64_t count_rows(const fs::path& p, const char* table) {
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open_v2(p.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  sqlite3_stmt* s = nullptr;
  const std::string sql = std::string("SELECT count(*) FROM ") + table;
  EXPECT_EQ(sqlite3_prepare_v2(db, sql.c_str(), -1, &s, nullptr), SQLITE_OK);
  EXPECT_EQ(sqlite3_step(s), SQLITE_ROW);
  const std::int64_t n = sqlite3_column_int64(s, 0);
  sqlite3_finalize(s);
  sqlite3_close(db);
  return n;
}

std::string integrity(const fs::path& p) {
  sqlite3* db = nullptr;
  sqlite3_open_v2(p.c_str(), &db, SQLITE_OPEN_READWRITE, nullptr);
  sqlite3_stmt* s = nullptr;
  sqlite3_prepare_v2(db, "PRAGMA integrity_check", -1, &s, nullptr);
  std::string out = sqlite3_step(s) == SQLITE_ROW ? reinterpret_cast<const char*>(sqlite3_column_text(s, 0)) : "no answer";
  sqlite3_finalize(s);
  sqlite3_close(db);
  return out;
}

}  // namespace

TEST(ResultsDb, RowsWrittenAreReadBackWithTheirParts) {
  const fs::path p = fresh("rows.db");
  {
    ResultsDb db(p.string(), ResultsDb::Mode::kReadWrite);
    EXPECT_EQ(db.add(attempt("ana", 52.5, 1)), 1);
    EXPECT_EQ(db.add(attempt("ben", 90.0, 2)), 2);
    EXPECT_EQ(db.add(attempt("ana", 112.5, 3)), 3);
  }
  ResultsDb db(p.string(), ResultsDb::Mode::kReadOnly);
  const auto ana = db.runs_of_trainee("ana");
  ASSERT_EQ(ana.size(), 2u);
  EXPECT_EQ(ana[0].score, 52.5);
  EXPECT_EQ(ana[0].outcome, "breakdown");
  EXPECT_EQ(ana[0].breakdown, "rollover");
  EXPECT_FALSE(ana[0].passed);
  EXPECT_EQ(ana[1].score, 112.5);
  EXPECT_TRUE(ana[1].passed);
  EXPECT_EQ(ana[1].started_at, "2026-12-17T19:00:03Z");
  EXPECT_EQ(ana[1].sand_delivered_kg, 1500.0);
  EXPECT_EQ(ana[1].seed, 45);
  EXPECT_EQ(ana[1].state_hash, "0x00000000deadbeef");
  EXPECT_EQ(ana[1].recording, "run.rec");
  EXPECT_TRUE(std::isnan(ana[1].wall_time_s));  // unmeasured stays unmeasured (NULL), not 0
  ASSERT_EQ(ana[1].parts.size(), 3u);
  EXPECT_EQ(ana[1].parts[1].name, "tilting");
  EXPECT_EQ(ana[1].parts[1].kind, "penalty");
  EXPECT_EQ(ana[1].parts[1].seconds, 1.25);
  EXPECT_EQ(ana[1].parts[1].points, -2.5);
  EXPECT_EQ(db.trainees(), (std::vector<std::string>{"ana", "ben"}));
  EXPECT_EQ(count_rows(p, "score_parts"), 9);
  // The table of `hudsim progress` lists the attempts in order.
  const std::string table = hudsim::results::progress_table(ana);
  EXPECT_NE(table.find("  1  2026-12-17T19:00:01Z"), std::string::npos) << table;
  EXPECT_NE(table.find("breakdown (rollover)"), std::string::npos) << table;
  EXPECT_NE(table.find("112.5"), std::string::npos) << table;
  EXPECT_FALSE(hudsim::results::progress_plot_png("ana", ana).empty());
}

TEST(ResultsDb, RecordFromReportTakesTheScoreLines) {
  hudsim::report::RunReport rep;
  rep.scenario_name = "s";
  rep.outcome = "success";
  rep.score = 101.0;
  rep.passed = true;
  rep.state_hash = 0xabcdefull;
  rep.seed = 7;
  rep.score_lines = {{"initial", "initial", "start", 0, 0.0, 100.0}, {"on_time", "bonus", "end", 1, 0.0, 1.0}};
  const RunRecord r = hudsim::results::record_from_report(rep);
  EXPECT_EQ(r.state_hash, "0x0000000000abcdef");
  EXPECT_EQ(r.seed, 7);
  ASSERT_EQ(r.parts.size(), 2u);
  EXPECT_EQ(r.parts[1].name, "on_time");
  EXPECT_EQ(r.parts[1].count, 1);
}

TEST(ResultsDb, BatchRunsAreFoundByBatchAndFailuresReplaced) {
  const fs::path p = fresh("batch.db");
  ResultsDb db(p.string(), ResultsDb::Mode::kReadWrite);
  RunRecord failed = attempt("batch", NAN, 1);
  failed.batch = "/tmp/b";
  failed.run_key = "r0001";
  failed.status = "timeout";
  db.add(failed);
  RunRecord done = attempt("batch", 80.0, 2);
  done.batch = "/tmp/b";
  done.run_key = "r0000";
  db.add(done);
  db.remove_incomplete("/tmp/b", "r0001");
  db.remove_incomplete("/tmp/b", "r0000");  // a completed run is kept
  const auto runs = db.runs_of_batch("/tmp/b");
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].run_key, "r0000");
  EXPECT_EQ(count_rows(p, "score_parts"), 3);  // the removed run's parts went with it
}

TEST(ResultsDb, AFileThatIsNoResultsDatabaseIsRefusedWithItsName) {
  const fs::path junk = fresh("junk.db");
  std::ofstream(junk) << "this is not a database, just a text file that someone named .db\n" << std::string(4096, 'x');
  try {
    ResultsDb db(junk.string(), ResultsDb::Mode::kReadOnly);
    FAIL() << "opened a text file";
  } catch (const ResultsError& e) {
    EXPECT_NE(std::string(e.what()).find(junk.string() + ": not a results database: file is not a database"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(ResultsDb(junk.string(), ResultsDb::Mode::kReadWrite), ResultsError);
  // Another program's SQLite file: refused, left as it was.
  const fs::path other = fresh("other.db");
  sqlite3* db = nullptr;
  sqlite3_open(other.c_str(), &db);
  sqlite3_exec(db, "CREATE TABLE t (x)", nullptr, nullptr, nullptr);
  sqlite3_close(db);
  try {
    ResultsDb r(other.string(), ResultsDb::Mode::kReadWrite);
    FAIL() << "took over another program's database";
  } catch (const ResultsError& e) {
    EXPECT_NE(std::string(e.what()).find("of another program"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ResultsDb((fresh("missing.db")).string(), ResultsDb::Mode::kReadOnly), ResultsError);
}

// A writer killed with SIGKILL in the middle of its transactions: every run it was told had been
// committed is there, whole (its parts too), and the file passes SQLite's integrity check.
TEST(ResultsDb, AProcessKilledWhileWritingLosesNothingCommitted) {
  const fs::path p = fresh("killed.db");
  { ResultsDb db(p.string(), ResultsDb::Mode::kReadWrite); }
  int pipe_fd[2];
  ASSERT_EQ(pipe(pipe_fd), 0);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    close(pipe_fd[0]);
    ResultsDb db(p.string(), ResultsDb::Mode::kReadWrite);
    for (int i = 0;; ++i) {
      RunRecord r = attempt("killed", i, i % 10);
      r.parts.resize(40, r.parts.back());  // a long transaction, so the kill often lands inside one
      db.add(r);
      const char c = 'c';
      if (write(pipe_fd[1], &c, 1) != 1) _exit(1);
    }
  }
  close(pipe_fd[1]);
  int committed = 0;
  char c;
  while (committed < 25 && read(pipe_fd[0], &c, 1) == 1) ++committed;
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  close(pipe_fd[0]);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(integrity(p), "ok");
  ResultsDb db(p.string(), ResultsDb::Mode::kReadOnly);
  const auto runs = db.runs_of_trainee("killed");
  EXPECT_GE(static_cast<int>(runs.size()), committed);
  for (const auto& r : runs) EXPECT_EQ(r.parts.size(), 40u) << "run " << r.id << " is partial";
}
