// A synthetic run report for the report tests and report_bench (tools/report/run_report.h).
#pragma once

#include <cmath>
#include <cstddef>
#include <string>

#include "tools/report/run_report.h"

namespace hudsim::report::testing {

// ---------------------------------------------------------------- a synthetic run
// `rows` samples at 10 Hz of `extra` + 6 signals (bucket mass, height, tilt, position, engine
// speed in rpm from rad/s) and `steps` step times.
inline RunReport make_report(std::size_t rows, std::size_t extra, std::size_t steps) {
  RunReport r;
  r.scenario_name = "Move 1.5 t of sand";
  r.scenario_file = "content/scenarios/default.scenario";
  r.machine_name = "Tractor with front loader";
  r.machine_file = "content/machines/tractor.machine";
  r.driver = "autopilot";
  r.version = "0.1 (test)";
  r.build = "x86-64-v3, GNU 12.2.0";
  r.sources = {{"default.scenario", 0x1234}, {"../machines/tractor.machine", 0xabcdef}};
  r.outcome = "success";
  r.score = 87.5;
  r.pass_mark = 60;
  r.passed = true;
  r.score_lines = {{"start", "initial", "", 0, 0, 100},
                   {"over_rev", "penalty", "engine.speed > 2300 rpm, per occurrence", 2, 0, -10},
                   {"roll", "penalty", "abs(cabin.roll) > 10 deg, per second", 0, 2.5, -2.5}};
  r.timeline = {{"approach", "Drive to the pile", 0, 8.5, true, 0},
                {"dig", "Fill the bucket", 8.5, 14, true, 0},
                {"dump", "Dump in the zone", 14, 40, true, 0},
                {"approach", "Drive to the pile", 40, 52, false, 1}};
  r.tasks_completed = 3;
  r.cycles = 1;
  r.sand_delivered_kg = 450, r.sand_spilled_kg = 12.5, r.sand_in_bucket_kg = 0, r.sand_in_field_kg = 57537.5,
  r.sand_initial_kg = 58000;
  r.h = 0.0013;
  r.sim_time_s = static_cast<double>(rows) * 0.1;
  r.wall_time_s = r.sim_time_s / 12;
  r.real_time_factor = 12;
  r.fuel_used_pct = 1.25;
  r.max_roll_deg = 3.5;
  r.state_hash = 0x00c0ffee12345678ull;
  r.seed = 7;
  r.places = {{"pile", "pile", 12, 0, 6, 5}, {"zone", "dump", 6, 10, 4, 4}};
  r.signal_names = {"bucket.mass", "bucket.height", "bucket.tilt", "vehicle.x", "vehicle.y", "engine.speed"};
  r.signal_units = {"kg", "m", "deg", "m", "m", "rpm"};
  r.signal_factors = {1, 1, M_PI / 180, 1, 1, 2 * M_PI / 60};
  for (std::size_t k = 0; k < extra; ++k) {
    r.signal_names.push_back("extra.signal_" + std::to_string(k));
    r.signal_units.push_back(k % 2 ? "1" : "bar");
    r.signal_factors.push_back(k % 2 ? 1.0 : 1e5);
  }
  const std::size_t n = r.signal_names.size();
  r.times.resize(rows);
  r.values.resize(rows * n);
  for (std::size_t i = 0; i < rows; ++i) {
    const double t = 0.1 * static_cast<double>(i + 1);
    r.times[i] = t;
    double* v = &r.values[i * n];
    const double phase = std::fmod(t, 40.0);
    v[0] = phase > 12 && phase < 38 ? 450 + 20 * std::sin(3 * t) : 0.0;
    v[1] = 0.2 + 1.5 * (1 - std::cos(phase / 40 * 2 * M_PI));
    v[2] = (-10 + 40 * std::sin(phase / 40 * 2 * M_PI)) * M_PI / 180;
    v[3] = 12 * std::sin(phase / 40 * M_PI);
    v[4] = 10 * (1 - std::cos(phase / 40 * M_PI)) / 2;
    v[5] = (900 + 1200 * std::abs(std::sin(t / 5))) * 2 * M_PI / 60;
    for (std::size_t k = 6; k < n; ++k) v[k] = std::sin(t + static_cast<double>(k)) * 1e5;
  }
  r.step_time_ns.resize(steps);
  std::uint64_t x = 88172645463325252ull;  // xorshift: deterministic jitter
  for (std::size_t i = 0; i < steps; ++i) {
    x ^= x << 13, x ^= x >> 7, x ^= x << 17;
    r.step_time_ns[i] = 25000 + static_cast<std::int64_t>(x % 20000) + (x % 997 == 0 ? 150000 : 0);
  }
  fill_step_statistics(r);
  return r;
}

}  // namespace hudsim::report::testing
