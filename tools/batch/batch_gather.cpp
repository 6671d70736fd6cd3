#include "tools/batch/batch_gather.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>

namespace hudsim::tools::batch {

namespace fs = std::filesystem;

std::string log_message(const std::string& log_path) {
  std::ifstream in(log_path);
  std::string line, last, first_error;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    last = line;
    if (first_error.empty() && line.find("error") != std::string::npos) first_error = line;
  }
  std::string m = first_error.empty() ? last : first_error;
  if (m.size() > 300) m = m.substr(0, 300) + "...";
  return m;
}

Gatherer::Gatherer(const Plan& plan, std::string out_dir, std::string key, results::ResultsDb& db)
    : plan_(plan), out_(std::move(out_dir)), key_(std::move(key)), db_(db) {
  reload();
}

void Gatherer::reload() {
  done_.clear();
  for (auto& r : db_.runs_of_batch(key_)) done_[r.run_key] = std::move(r);
}

void Gatherer::forget(const std::string& id) {
  db_.remove_incomplete(key_, id);
  if (auto it = done_.find(id); it != done_.end() && it->second.status != "completed") done_.erase(it);
}

std::string Gatherer::finished(const PlannedRun& run, const RunEnd& end) {
  // The run's own row, if it stored one (completed, or a numerical failure).
  for (auto& r : db_.runs_of_batch(key_))
    if (r.run_key == run.id) done_[run.id] = r;
  auto it = done_.find(run.id);
  const bool stored = it != done_.end() && (end.how == RunEnd::How::kExited && (end.code == 0 || end.code == 1 || end.code == 3));
  std::string account;
  if (stored) {
    const auto& r = it->second;
    account = fmt::format("{} {}: {}{}, score {:.1f}{}", run.id, r.status, r.outcome,
                          r.breakdown.empty() ? "" : " (" + r.breakdown + ")", r.score, r.passed ? " (passed)" : "");
  } else {
    results::RunRecord f;
    f.trainee = plan_.trainee;
    f.scenario_file = run.scenario;
    f.machine = run.machine;
    f.driver = run.driver;
    f.seed = run.seed;
    f.started_at = results::utc_now();
    f.batch = key_;
    f.run_key = run.id;
    f.params = run.params();
    f.score = NAN;
    f.sand_delivered_kg = f.fuel_used_pct = f.max_roll_deg = f.duration_s = f.wall_time_s = NAN;
    f.report = (fs::path(out_) / "runs" / run.id).string();
    const std::string message = log_message((fs::path(f.report) / "log.txt").string());
    switch (end.how) {
      case RunEnd::How::kTimeout:
        f.status = "timeout";
        f.outcome = fmt::format("killed after the timeout of {:g} s", plan_.timeout);
        break;
      case RunEnd::How::kSignalled:
        f.status = "failed";
        f.outcome = fmt::format("crashed (signal {})", end.code);
        break;
      case RunEnd::How::kNotRun:
        f.status = "failed";
        f.outcome = "not run: " + end.detail;
        break;
      case RunEnd::How::kExited:
        f.status = end.code == 2 ? "bad_input" : "failed";
        f.outcome = end.code == 2 ? "bad input (exit 2)" : fmt::format("exit {} without a stored result", end.code);
        break;
    }
    f.exit_code = end.how == RunEnd::How::kExited ? end.code : -1;
    f.breakdown = message;
    // The failure row is the batch's own record; if even that cannot be stored, the CSV keeps it.
    try {
      db_.remove_incomplete(key_, run.id);
      f.id = db_.add(f);
    } catch (const results::ResultsError& e) {
      fmt::print(stderr, "hudsim batch: error: {}\n", e.what());
    }
    done_[run.id] = f;
    account = fmt::format("{} {}: {}{}", run.id, f.status, f.outcome, message.empty() ? "" : ": " + message);
  }
  write_csv();
  return account;
}

int Gatherer::count(const std::string& status) const {
  int n = 0;
  for (const auto& [id, r] : done_) n += r.status == status;
  return n;
}
int Gatherer::passed() const {
  int n = 0;
  for (const auto& [id, r] : done_) n += r.status == "completed" && r.passed;
  return n;
}

namespace {
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return q + "\"";
}
std::string num(double v) { return std::isfinite(v) ? fmt::format("{}", v) : ""; }
}  // namespace

void Gatherer::write_csv() const {
  std::string out = "id,scenario,machine,driver,seed";
  for (const auto& p : plan_.sweeps) out += "," + csv_field(p);
  out += ",status,outcome,breakdown,score,passed,sand_delivered_kg,fuel_used_pct,max_roll_deg,duration_s,wall_time_s,"
         "state_hash,exit_code,report\n";
  for (const auto& run : plan_.runs) {
    out += fmt::format("{},{},{},{},{}", run.id, csv_field(run.scenario), csv_field(run.machine), csv_field(run.driver),
                       run.seed >= 0 ? std::to_string(run.seed) : "");
    for (const auto& v : run.values) out += "," + csv_field(v.text);
    auto it = done_.find(run.id);
    if (it == done_.end()) {
      out += ",pending" + std::string(12, ',') + "\n";
      continue;
    }
    const auto& r = it->second;
    out += fmt::format(",{},{},{},{},{},{},{},{},{},{},{},{},{}\n", r.status, csv_field(r.outcome), csv_field(r.breakdown),
                       num(r.score), r.status == "completed" ? (r.passed ? "1" : "0") : "", num(r.sand_delivered_kg),
                       num(r.fuel_used_pct), num(r.max_roll_deg), num(r.duration_s), num(r.wall_time_s), r.state_hash,
                       r.exit_code, csv_field(r.report));
  }
  const fs::path path = fs::path(out_) / "results.csv";
  const fs::path tmp = fs::path(out_) / "results.csv.tmp";
  {
    std::ofstream f(tmp, std::ios::binary);
    f << out;
    if (!f) {
      fmt::print(stderr, "hudsim batch: error: cannot write {}\n", tmp.string());
      return;
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) fmt::print(stderr, "hudsim batch: error: cannot write {}: {}\n", path.string(), ec.message());
}

}  // namespace hudsim::tools::batch
