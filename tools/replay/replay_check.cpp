#include "tools/replay/replay_check.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "hudsim_build_info.h"  // generated: HUDSIM_PROGRAM_VERSION, HUDSIM_COMPILER
#include "tools/hudsim_engine_job.h"

namespace hudsim::tools {

namespace fs = std::filesystem;

// ---------------------------------------------------------------- what a run depends on
const BuildInfo& this_build() {
  static const BuildInfo info = [] {
    BuildInfo b;
    b.program = HUDSIM_PROGRAM_VERSION;
#if defined(__x86_64__) || defined(_M_X64)
#if defined(__AVX2__) && defined(__FMA__) && defined(__BMI2__)
    b.arch = "x86-64-v3";
#else
    b.arch = "baseline";
#endif
#elif defined(__aarch64__)
    b.arch = "aarch64";
#else
    b.arch = "unknown-isa";
#endif
    b.compiler = HUDSIM_COMPILER;
    return b;
  }();
  return info;
}

std::uint64_t fnv1a64(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ull;
  }
  return h;
}

namespace {

fs::path absolute_normal(const fs::path& p) {
  std::error_code ec;
  fs::path a = fs::absolute(p, ec);
  return (ec ? p : a).lexically_normal();
}

fs::path scenario_dir(const std::string& scenario) { return absolute_normal(fs::path(scenario)).parent_path(); }

// `path` relative to the scenario's folder (absolute when it has no relative form).
std::string relative_to(const fs::path& dir, const fs::path& path) {
  const fs::path a = absolute_normal(path);
  fs::path rel = a.lexically_relative(dir);
  return rel.empty() ? a.generic_string() : rel.generic_string();
}

// How a recorded path is shown: resolved against the scenario's folder, relative to the
// current folder when inside it ("content/machines/tractor.machine").
std::string shown(const fs::path& dir, const std::string& rel) {
  const fs::path a = (fs::path(rel).is_absolute() ? fs::path(rel) : dir / rel).lexically_normal();
  std::error_code ec;
  const fs::path cwd = fs::current_path(ec);
  if (!ec) {
    const fs::path r = a.lexically_relative(cwd);
    if (!r.empty() && *r.begin() != "..") return r.generic_string();
  }
  return a.generic_string();
}

bool read_bytes(const fs::path& p, std::string& out) {
  std::ifstream f(p, std::ios::binary);
  if (!f) return false;
  std::ostringstream ss;
  ss << f.rdbuf();
  out = ss.str();
  return static_cast<bool>(f) || f.eof();
}

std::string compiler_of(const std::string& build) {
  const auto sp = build.find(' ');
  return sp == std::string::npos ? std::string() : build.substr(sp + 1);
}

}  // namespace

std::vector<engine::RecordedFile> content_files(const dsl::Session& session, const dsl::MachineDesc& machine,
                                                const std::string& scenario_path) {
  const fs::path dir = scenario_dir(scenario_path);
  std::vector<engine::RecordedFile> out;
  std::set<std::string> seen;
  for (int i = 0; i < session.sources.size(); ++i) {
    const dsl::SourceFile& f = session.sources.file(i);
    const std::string rel = relative_to(dir, f.path);
    if (seen.insert(rel).second) out.push_back({rel, fnv1a64(f.text)});
  }
  for (const auto& m : machine.contact.meshes) {
    std::string bytes;
    if (m.file.empty() || !read_bytes(m.file, bytes)) continue;  // the assembly reports a missing mesh
    const std::string rel = relative_to(dir, m.file);
    if (seen.insert(rel).second) out.push_back({rel, fnv1a64(bytes)});
  }
  return out;
}

// ---------------------------------------------------------------- the trace
TraceRecorder::TraceRecorder(const engine::SignalBus& bus, std::int64_t every, std::int64_t steps) {
  trace_.every = std::max<std::int64_t>(every, 1);
  for (const auto& info : bus.infos()) trace_.names.push_back(info.name);
  capacity_ = static_cast<std::size_t>(std::max<std::int64_t>(steps, 0) / trace_.every + 1);
  trace_.steps.reserve(capacity_);
  trace_.values.reserve(capacity_ * trace_.names.size());
}

void TraceRecorder::update(const engine::StepContext& ctx) {
  if (trace_.steps.size() >= capacity_) return;
  trace_.steps.push_back(ctx.step + 1);  // the state after this step's physics
  const auto values = ctx.bus->values();
  trace_.values.insert(trace_.values.end(), values.begin(), values.begin() + static_cast<std::ptrdiff_t>(trace_.names.size()));
}

TraceRecorder& add_trace(engine::Simulation& sim, std::int64_t steps, double rate_hz) {
  const engine::Rate rate = engine::Rate::hz(rate_hz);
  auto owned = std::make_unique<TraceRecorder>(sim.bus(), rate.period(sim.h()), steps);
  TraceRecorder& t = *owned;
  sim.add_system({"trace", engine::Stage::kRecord, rate}, std::move(owned));
  return t;
}

void stamp_recording(engine::Recording& rec, const std::vector<engine::RecordedFile>& files, const TraceRecorder* trace) {
  const BuildInfo& b = this_build();
  rec.program = b.program;
  rec.build = b.build();
  rec.content = files;
  if (trace) rec.trace = trace->trace();
}

// ---------------------------------------------------------------- the checks
std::vector<std::string> provenance_differences(const engine::Recording& rec, const std::string& scenario, const BuildInfo& now) {
  std::vector<std::string> out;
  if (rec.version < 2) {
    out.push_back(fmt::format("the recording is version {}: it names no content hashes, program version, build or signal "
                              "trace, so only the final state hash is compared",
                              rec.version));
    return out;
  }
  const fs::path dir = scenario_dir(scenario);
  for (const auto& f : rec.content) {
    std::string bytes;
    const fs::path p = fs::path(f.path).is_absolute() ? fs::path(f.path) : dir / f.path;
    if (!read_bytes(p, bytes)) {
      out.push_back(fmt::format("content file {} was read by the recorded run and is missing now", shown(dir, f.path)));
      continue;
    }
    const std::uint64_t h = fnv1a64(bytes);
    if (h != f.hash)
      out.push_back(fmt::format("content file {} changed since the recording (hash 0x{:016x} vs 0x{:016x} recorded)",
                                shown(dir, f.path), h, f.hash));
  }
  if (rec.build != now.build()) {
    const bool same_compiler = compiler_of(rec.build) == now.compiler;
    out.push_back(fmt::format("recorded on {}, replaying on {}: results may differ in the last bits{}",
                              rec.build.empty() ? "an unnamed build" : rec.build, now.build(),
                              same_compiler ? " (the instruction sets differ: FMA rounds once)" : ""));
  }
  if (rec.program != now.program)
    out.push_back(fmt::format("recorded by hudsim {}, replaying with hudsim {}: the program changed, results may differ",
                              rec.program.empty() ? "(unknown version)" : rec.program, now.program));
  return out;
}

std::vector<std::string> unrecorded_files(const engine::Recording& rec, const std::vector<engine::RecordedFile>& now,
                                          const std::string& scenario) {
  std::vector<std::string> out;
  if (rec.version < 2) return out;
  const fs::path dir = scenario_dir(scenario);
  for (const auto& f : now) {
    const bool known = std::any_of(rec.content.begin(), rec.content.end(), [&](const auto& r) { return r.path == f.path; });
    if (!known) out.push_back(fmt::format("content file {} is read now but was not by the recorded run", shown(dir, f.path)));
  }
  return out;
}

bool DriftResult::identical() const {
  if (!notes.empty()) return false;
  return std::all_of(signals.begin(), signals.end(), [](const auto& s) { return !std::isfinite(s.first_at_s); });
}

DriftResult trace_drift(const engine::SignalTrace& recorded, const engine::SignalTrace& replayed, double h, const UnitOf& unit_of) {
  DriftResult d;
  const std::size_t nr = recorded.names.size(), np = replayed.names.size();
  std::map<std::string, std::size_t> replayed_index;
  for (std::size_t i = 0; i < np; ++i) replayed_index[replayed.names[i]] = i;
  std::vector<std::pair<std::size_t, std::size_t>> pairs;  // (recorded column, replayed column)
  std::vector<std::string> gone;
  for (std::size_t i = 0; i < nr; ++i) {
    auto it = replayed_index.find(recorded.names[i]);
    if (it == replayed_index.end()) {
      gone.push_back(recorded.names[i]);
      continue;
    }
    pairs.emplace_back(i, it->second);
    const DisplayUnit u = unit_of ? unit_of(recorded.names[i]) : DisplayUnit{};
    d.signals.push_back({recorded.names[i], u.unit, 0.0, report::kUnset, report::kUnset});
  }
  std::vector<std::string> added;
  std::set<std::string> recorded_names(recorded.names.begin(), recorded.names.end());
  for (const auto& n : replayed.names)
    if (!recorded_names.count(n)) added.push_back(n);
  const auto join = [](const std::vector<std::string>& v) {
    std::string s;
    for (std::size_t i = 0; i < v.size() && i < 8; ++i) s += (i ? ", " : "") + v[i];
    if (v.size() > 8) s += fmt::format(" and {} more", v.size() - 8);
    return s;
  };
  if (!gone.empty()) d.notes.push_back(fmt::format("recorded signals the replay does not publish: {}", join(gone)));
  if (!added.empty()) d.notes.push_back(fmt::format("signals published now but not recorded: {}", join(added)));

  std::vector<double> factor(pairs.size(), 1.0);
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const DisplayUnit u = unit_of ? unit_of(recorded.names[pairs[k].first]) : DisplayUnit{};
    factor[k] = std::isfinite(u.factor) && u.factor != 0.0 ? u.factor : 1.0;
  }
  // Merge the rows by step.
  const std::size_t rr = std::min(recorded.rows(), nr ? recorded.values.size() / nr : 0);
  const std::size_t rp = std::min(replayed.rows(), np ? replayed.values.size() / np : 0);
  std::size_t i = 0, j = 0, unmatched = 0;
  while (i < rr && j < rp) {
    if (recorded.steps[i] < replayed.steps[j]) {
      ++i, ++unmatched;
      continue;
    }
    if (replayed.steps[j] < recorded.steps[i]) {
      ++j;
      continue;
    }
    const double t = static_cast<double>(recorded.steps[i]) * h;
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const double a = recorded.values[i * nr + pairs[k].first], b = replayed.values[j * np + pairs[k].second];
      if (std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b)) continue;
      report::SignalDrift& s = d.signals[k];
      if (!std::isfinite(s.first_at_s)) s.first_at_s = t;
      double dev = std::abs(a - b) / factor[k];
      if (std::isnan(dev)) dev = std::numeric_limits<double>::infinity();  // one side non-finite
      if (dev > s.max_deviation || !std::isfinite(s.max_at_s)) {
        s.max_deviation = dev;
        s.max_at_s = t;
      }
    }
    ++d.rows_compared, ++i, ++j;
  }
  unmatched += rr - i;
  if (unmatched > 0)
    d.notes.push_back(fmt::format("{} recorded trace rows have no replayed row (the replay ended early or its rate differs)", unmatched));
  return d;
}

std::string format_drift(const DriftResult& d, double rate_hz) {
  std::string out;
  std::vector<const report::SignalDrift*> differ;
  for (const auto& s : d.signals)
    if (std::isfinite(s.first_at_s)) differ.push_back(&s);
  std::stable_sort(differ.begin(), differ.end(), [](auto* a, auto* b) { return a->first_at_s < b->first_at_s; });
  out += fmt::format("drift against the recorded trace ({} rows at {:.3g} Hz, {} signals): {} identical, {} differ\n",
                     d.rows_compared, rate_hz, d.signals.size(), d.signals.size() - differ.size(), differ.size());
  for (const auto& n : d.notes) out += fmt::format("  note: {}\n", n);
  if (!differ.empty()) {
    out += fmt::format("  {:<32} {:>24} {:>12} {:>18}\n", "signal", "largest deviation", "at", "first deviated at");
    constexpr std::size_t kShown = 24;
    for (std::size_t k = 0; k < differ.size() && k < kShown; ++k) {
      const auto* s = differ[k];
      const std::string dev = std::isfinite(s->max_deviation)
                                  ? fmt::format("{:.3g}{}{}", s->max_deviation, s->unit == "1" ? "" : " ", s->unit == "1" ? "" : s->unit)
                                  : std::string("non-finite");
      out += fmt::format("  {:<32} {:>24} {:>10.2f} s {:>16.2f} s\n", s->name, dev, s->max_at_s, s->first_at_s);
    }
    if (differ.size() > kShown)
      out += fmt::format("  ... and {} more signals (every one in the report: hudsim replay --report DIR)\n", differ.size() - kShown);
  }
  return out;
}

// ---------------------------------------------------------------- the generic part of a report
report::RunReport report_from_run(const engine::Simulation& sim, const JobContent& content, const engine::RunResult& r,
                                  const engine::SignalLog* signals, const std::vector<std::string>& signal_names) {
  report::RunReport rep;
  rep.scenario_name = content.scenario_name;
  rep.scenario_file = content.scenario_path;
  rep.machine_name = content.machine.name;
  rep.machine_file = content.machine.source_file;
  rep.version = this_build().program;
  rep.build = this_build().build();
  for (const auto& f : content.files) rep.sources.push_back({f.path, f.hash});
  rep.h = sim.h();
  rep.sim_time_s = r.sim_time;
  rep.wall_time_s = r.timing.wall_s;
  rep.real_time_factor = r.timing.wall_s > 0.0 ? r.timing.sim_s / r.timing.wall_s : report::kUnset;
  rep.state_hash = r.state_hash;
  rep.step_time_ns = sim.timer().samples();
  report::fill_step_statistics(rep);
  for (const auto& p : content.world.sand.piles) rep.places.push_back({"pile", p.name, p.x, p.y, p.size_x, p.size_y});
  for (const auto& z : content.world.zones) rep.places.push_back({"zone", z.name, z.x, z.y, z.size_x, z.size_y});
  if (signals) {
    const engine::SignalBus& bus = sim.bus();
    std::vector<std::string> names = signal_names;
    if (names.empty())
      for (const auto& info : bus.infos()) names.push_back(info.name);
    for (const auto& n : names) {
      const dsl::SensorDesc* d = content.machine.sensors.find(n);
      rep.signal_names.push_back(n);
      if (d && !d->unit.empty() && d->unit_factor != 0.0) {
        rep.signal_units.push_back(d->unit);
        rep.signal_factors.push_back(d->unit_factor);
        rep.signal_offsets.push_back(d->unit_offset);
      } else {
        const auto id = bus.find(n);
        rep.signal_units.push_back(id ? bus.info(*id).unit : "1");
        rep.signal_factors.push_back(1.0);
        rep.signal_offsets.push_back(0.0);
      }
    }
    const std::size_t n = names.size();
    rep.times.reserve(signals->rows());
    rep.values.reserve(signals->rows() * n);
    for (std::size_t row = 0; row < signals->rows(); ++row) {
      rep.times.push_back(signals->time(row));
      for (std::size_t c = 0; c < n; ++c) rep.values.push_back(signals->value(row, c));
    }
  }
  return rep;
}

// ---------------------------------------------------------------- the replay
int replay_recording(const std::string& path, const ReplayOptions& options) {
  engine::Recording rec = engine::load_recording(path);  // throws TextError
  const std::string plugin_name(physics::MachinePlugin{}.name());
  if (rec.plugin != plugin_name) {
    fmt::print(stderr, "{}: error: recorded with the plugin '{}'; this build replays '{}'\n", path, rec.plugin, plugin_name);
    return 2;
  }
  // The recorded scenario path is as the run was given it (relative to where it ran); when it is
  // not found from here, look next to the recording.
  std::string scenario = rec.source;
  {
    std::error_code ec;
    const fs::path beside = fs::path(path).parent_path() / rec.source;
    if (fs::path(rec.source).is_relative() && !fs::exists(rec.source, ec) && fs::exists(beside, ec)) {
      scenario = beside.lexically_normal().string();
      fmt::print("hudsim replay: the recorded scenario {} is not here; using {} (next to the recording)\n", rec.source, scenario);
    }
  }
  // What the recording depends on, before anything runs (a changed file may not even load).
  std::vector<std::string> notes = provenance_differences(rec, scenario, this_build());
  const auto print_notes = [&](const std::vector<std::string>& n) {
    for (const auto& s : n) fmt::print("hudsim replay: {}\n", s);
  };
  print_notes(notes);
  if (notes.empty())
    fmt::print("hudsim replay: the {} content files, the program ({}) and the build ({}) are as recorded\n", rec.content.size(),
               rec.program, rec.build);

  const JobContent content = load_job_content(scenario, rec.seed);  // throws std::invalid_argument
  const std::vector<std::string> more = unrecorded_files(rec, content.files, scenario);
  print_notes(more);
  notes.insert(notes.end(), more.begin(), more.end());

  engine::SimulationConfig config;
  config.h = rec.h;
  const std::size_t changes = rec.changes.size();
  auto simp = make_machine_simulation(content, std::make_unique<engine::ReplaySource>(rec.changes, fmt::format("'{}'", path)), config);
  engine::Simulation& sim = *simp;
  if (options.setup) options.setup(sim, content);
  // The same trace as the run's: its period in steps.
  const std::int64_t every = rec.trace.every > 0 ? rec.trace.every : engine::Rate::hz(kTraceRateHz).period(rec.h);
  TraceRecorder* trace = nullptr;
  {
    auto owned = std::make_unique<TraceRecorder>(sim.bus(), every, rec.steps);
    trace = owned.get();
    sim.add_system({"trace", engine::Stage::kRecord, engine::Rate::every(every)}, std::move(owned));
  }
  engine::SignalLog* log = nullptr;
  if (!options.report_dir.empty()) {
    auto owned = std::make_unique<engine::SignalLog>(sim.bus(), std::vector<std::string>{});
    const auto rate = engine::Rate::hz(options.report_rate_hz);
    owned->reserve(static_cast<std::size_t>(rec.steps / rate.period(rec.h) + 2));
    log = owned.get();
    sim.add_system({"report-signals", engine::Stage::kRecord, rate}, std::move(owned));
  }
  const engine::RunResult r = sim.run_steps(rec.steps);
  fmt::print("hudsim replay: replayed {} ({} control changes, recorded from {}) on the machine '{}' ({}) "
             "for {} steps of h = {:.4g} ms, headless.\n",
             path, changes, rec.source, content.machine.name, sim.plugin().name(), r.steps, rec.h * 1e3);
  fmt::print("{}", r.timing.format());

  DriftResult drift;
  const double rate_hz = 1.0 / (static_cast<double>(every) * rec.h);
  if (!rec.trace.empty()) {
    const UnitOf unit_of = [&](const std::string& name) {
      const dsl::SensorDesc* d = content.machine.sensors.find(name);
      if (d && !d->unit.empty() && d->unit_factor != 0.0) return DisplayUnit{d->unit, d->unit_factor};
      const auto id = sim.bus().find(name);
      return DisplayUnit{id ? sim.bus().info(*id).unit : "1", 1.0};
    };
    drift = trace_drift(rec.trace, trace->trace(), rec.h, unit_of);
    fmt::print("{}", format_drift(drift, rate_hz));
  }
  const bool hash_ok = r.ok && r.state_hash == rec.state_hash;
  const bool same = hash_ok && drift.identical();
  if (!r.ok) fmt::print(stderr, "hudsim replay: the run failed at {}\n", r.message);
  if (same) {
    fmt::print("replay OK: final state hash 0x{:016x} matches the recording (bit-identical)\n", r.state_hash);
  } else if (r.ok) {
    fmt::print("replay MISMATCH: final state hash 0x{:016x}, the recording says 0x{:016x}{}\n", r.state_hash, rec.state_hash,
               notes.empty() ? "" : " (see the differences named above)");
  }

  if (!options.report_dir.empty()) {
    report::RunReport rep = report_from_run(sim, content, r, log, {});
    rep.driver = fmt::format("replay of {}", path);
    rep.outcome = same ? "replay_identical" : "replay_differs";
    rep.replay_notes = notes;
    rep.replay_notes.insert(rep.replay_notes.end(), drift.notes.begin(), drift.notes.end());
    rep.replay_notes.push_back(fmt::format("final state hash 0x{:016x}, recorded 0x{:016x}", r.state_hash, rec.state_hash));
    for (const auto& s : drift.signals)
      if (std::isfinite(s.first_at_s)) rep.drift.push_back(s);
    if (options.fill_report) options.fill_report(sim, content, r, rep);
    const auto files = report::write_report(rep, options.report_dir);  // throws std::runtime_error
    fmt::print("report written to {} ({} files)\n", options.report_dir, files.size());
  }
  return same ? 0 : 1;
}

}  // namespace hudsim::tools
