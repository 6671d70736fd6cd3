// hudsim simulate MACHINE --duration T [--world FILE] [--step H] [--integrator rk4|trapezoidal]
//                 [--loop penalty|ali3p|lagrange] [--csv FILE] [--every N]
// Simulates the whole machine (mechanism, hydraulics, vehicle, contact, servos: the plugin's
// assembly) with the driver's controls at rest, to exactly --duration (whole steps of h, then one
// shorter step for the remainder), and writes a CSV: t, every joint coordinate (by joint name;
// name.0, name.1, ... for multi-coordinate joints), energy, closure_error (norm of Phi).
// Exit 0 on success, 2 on bad input, 3 on a numerical failure.
#include <cmath>
#include <cstdio>
#include <memory>

#include "tools/cmd_mechanism.h"
#include "tools/hudsim_commands.h"

namespace hudsim::tools {
namespace {

struct Options {
  std::string model, world, csv, integrator, loop;
  double duration = 0.0, step = 0.0;
  int every = 1;
};

// Steps of one simulate run: more would run for days (and overflow the count for a tiny step).
constexpr double kMaxSteps = 1e9;

int run_simulate(const Options& o) {
  auto input = load_machine_input(o.model, o.world, "hudsim simulate");
  if (!input) return 2;
  dsl::MechanismDesc& d = input->machine().mechanism;
  if (o.step > 0) d.step = o.step;
  if (o.integrator == "rk4") d.integrator = dsl::IntegratorType::kRk4;
  if (o.integrator == "trapezoidal") d.integrator = dsl::IntegratorType::kTrapezoidal;
  if (o.loop == "penalty") d.loop_method = dsl::LoopMethod::kPenalty;
  if (o.loop == "ali3p") d.loop_method = dsl::LoopMethod::kAli3p;
  if (o.loop == "lagrange") d.loop_method = dsl::LoopMethod::kLagrange;
  if (d.loop_method == dsl::LoopMethod::kAli3p && d.integrator != dsl::IntegratorType::kTrapezoidal &&
      (!o.loop.empty() || !o.integrator.empty())) {
    // the command line made the combination: name the option, and where the file sets the other
    auto at = [](const dsl::SourceRef& w) { return w.file + ":" + std::to_string(w.line) + ":" + std::to_string(w.column); };
    const std::string loop = o.loop.empty() ? "loop_closure = ali3p (" + at(d.loop_closure_where) + ")" : "--loop ali3p";
    const std::string integ = o.integrator.empty() ? "integrator = rk4 (" + at(d.integrator_where) + ")" : "--integrator rk4";
    std::fprintf(stderr,
                 "hudsim simulate: error: %s needs the trapezoidal integrator, not %s: add --integrator trapezoidal, "
                 "or close the loops with --loop lagrange or --loop penalty under rk4\n",
                 loop.c_str(), integ.c_str());
    return 2;
  }
  auto machine = assemble(*input, input->machine(), input->world(), "hudsim simulate");
  if (!machine) return 2;
  const physics::Model& m = machine->model;
  physics::State& s = machine->state;
  physics::Workspace& ws = machine->ws;
  std::FILE* out = stdout;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(nullptr, &std::fclose);
  if (!o.csv.empty()) {
    file.reset(std::fopen(o.csv.c_str(), "w"));
    if (!file) {
      std::fprintf(stderr, "hudsim simulate: error: cannot write '%s'\n", o.csv.c_str());
      return 2;
    }
    out = file.get();
  }
  std::fputs("t", out);
  for (const auto& n : m.coordinate_names()) std::fprintf(out, ",%s", n.c_str());
  std::fputs(",energy,closure_error\n", out);
  // A row is written only for a state the step's own check passes (physics::check_state) and
  // whose energy and closure error are finite: a blow-up is a numerical failure (exit 3), never an
  // inf or NaN in the CSV.
  auto row = [&]() -> physics::Status {
    physics::Status st = physics::check_state(m, s);
    if (!st.ok()) return st;
    const double E = physics::mechanical_energy(m, s, ws);
    double err = 0.0;
    if (!m.rows.empty()) {
      physics::closure_terms(m, ws);  // kinematics are current after mechanical_energy
      err = physics::closure_norm(m, ws);
    }
    if (!std::isfinite(E) || !std::isfinite(err)) {
      st.code = physics::Status::kNonFinite;
      st.t = s.t;
      return st;
    }
    std::fprintf(out, "%.9g", s.t);
    for (double q : s.q) std::fprintf(out, ",%.12g", q);
    std::fprintf(out, ",%.12g,%.6g\n", E, err);
    return st;
  };
  // Whole steps of h, then one shorter step to land on the duration exactly (a remainder below
  // 1e-9 h is round-off of duration / h and is not stepped).
  const double ratio = o.duration / m.h;
  if (!(ratio <= kMaxSteps)) {
    std::fprintf(stderr, "hudsim simulate: error: --duration %g s at a step of %g s is %.3g steps; at most %.0g are allowed: "
                 "give a larger --step or a shorter --duration\n", o.duration, m.h, ratio, kMaxSteps);
    return 2;
  }
  const long steps = static_cast<long>(std::floor(ratio + 1e-9));
  const double rest = o.duration - static_cast<double>(steps) * m.h;
  const bool short_step = rest > 1e-9 * m.h;
  auto fail = [&](const physics::Status& st) {
    std::fflush(out);
    std::fprintf(stderr, "%s: numerical failure: %s\n", o.model.c_str(), physics::describe_failure(*machine, st).c_str());
    return 3;
  };
  if (const physics::Status st = row(); !st.ok()) return fail(st);
  for (long i = 1; i <= steps; ++i) {
    const physics::Status st = physics::step_machine(*machine);
    if (!st.ok()) return fail(st);
    if (i % o.every == 0 || (i == steps && !short_step))
      if (const physics::Status bad = row(); !bad.ok()) return fail(bad);
  }
  if (short_step) {
    // The same model with the last step's size; ALI3-P keeps h^2/4 alpha (its conditioning).
    physics::Model last = m;
    last.h = rest;
    if (last.loop.method == physics::LoopMethod::kAli3p) last.loop.alpha *= (m.h / rest) * (m.h / rest);
    const physics::Status st = physics::step(last, s, ws);
    if (!st.ok()) return fail(st);
    s.t = o.duration;  // the sum of the steps, up to round-off
    if (const physics::Status bad = row(); !bad.ok()) return fail(bad);
  }
  return 0;
}

const bool registered = register_command([](CLI::App& app) {
  auto* sub = app.add_subcommand("simulate", "Simulate a machine file (all its sections) and write a CSV of its coordinates");
  auto opts = std::make_shared<Options>();
  sub->add_option("MODEL", opts->model, "machine file with a mechanism")->required();
  sub->add_option("--world", opts->world, "world file (default: flat rigid ground at z = 0)")->check(CLI::ExistingFile);
  sub->add_option("--duration", opts->duration, "simulated time (s)")->required()->check(number_in(0.0, 1e7));
  sub->add_option("--step", opts->step, "integration step (s), default from the file")->check(number_in(1e-7, 1.0));
  sub->add_option("--integrator", opts->integrator, "rk4 or trapezoidal")->check(CLI::IsMember({"rk4", "trapezoidal"}));
  sub->add_option("--loop", opts->loop, "penalty, ali3p or lagrange")
      ->check(CLI::IsMember({"penalty", "ali3p", "lagrange"}));
  sub->add_option("--csv", opts->csv, "output CSV file (default: standard output)");
  sub->add_option("--every", opts->every, "write every N-th step")->check(number_in(1, 1e9));
  return [sub, opts]() -> std::optional<int> {
    if (!sub->parsed()) return std::nullopt;
    return run_simulate(*opts);
  };
});

}  // namespace
}  // namespace hudsim::tools
