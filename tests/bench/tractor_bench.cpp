// One full physics step of an assembled machine (content/machines/tractor.machine by default; the
// compact tractor too) on flat ground, no sand, and the tractor in the sand yard (idle, digging): the whole step (RK4, four evaluations of the
// equations of motion with every element, the elements' begin/end-of-step work) and, per stage of
// one evaluation, kinematics, mass matrix, closure terms, the penalty solve and each force element
// (hydraulics, tires and driveline, contact broad and narrow phase, the steering servo).
// Prints `us_per_step=<us>` for the tractor on a line of its own (thread CPU time, median of 7
// runs of 2,000 steps), then the stage table, then Google Benchmark's runs of the same stages.
//   build/bin/tractor_bench [--machine FILE] [benchmark flags]
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <memory>
#include <string>
#include <vector>

#include "dsl/dsl.h"
#include "physics/contact/contact_broadphase.h"
#include "physics/machine/machine.h"
#include "physics/multibody/mb_dynamics.h"
#include "physics/multibody/mb_forces.h"
#include "physics/multibody/mb_kinematics.h"
#include "physics/multibody/mb_loop_closure.h"
#include "physics/multibody/mb_mass_matrix.h"
#include "physics/multibody/mb_step.h"

namespace {
using namespace hudsim;
using namespace hudsim::physics;

double thread_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

std::unique_ptr<Machine> load(const std::string& path) {
  dsl::Session s;
  dsl::MachineDesc d;
  if (!dsl::load_machine(s, path, d)) {
    std::fputs(s.diags.render_text().c_str(), stderr);
    std::exit(2);
  }
  auto m = assemble_machine(d, dsl::WorldDesc{});
  ActuatorInputs in;
  in.parking_brake = true;
  in.throttle = 0.3;  // the engine runs, the pump delivers through the open centres
  set_driver_controls(*m, in);
  for (int i = 0; i < 1500; ++i)  // ~2 s: settled on its tires
    if (!step_machine(*m).ok()) {
      std::fprintf(stderr, "%s: the settling run failed\n", path.c_str());
      std::exit(3);
    }
  return m;
}

// Median over reps of the per-call thread CPU time of f, in microseconds.
template <class F>
double median_us(F&& f, int calls, int reps = 7) {
  std::vector<double> t;
  for (int r = 0; r < reps; ++r) {
    const double t0 = thread_seconds();
    for (int i = 0; i < calls; ++i) f();
    t.push_back((thread_seconds() - t0) / calls * 1e6);
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

struct Stages {
  double step, kinematics, mass_matrix, closure, solve, total_eval, signals = 0, sensors = 0, broadphase = 0;
  std::vector<std::pair<std::string, double>> elements;  // evaluate() of each element
  std::vector<std::pair<std::string, double>> hooks;     // begin_step + end_step of each element
};

Stages measure(Machine& m) {
  Stages s{};
  const Model& model = m.model;
  Workspace& ws = m.ws;
  State& st = m.state;
  std::vector<double> a(static_cast<std::size_t>(model.nv));
  s.step = median_us([&] { step_machine(m); }, 2000);
  s.total_eval = median_us([&] { forward_dynamics(model, st.t, st.q.data(), st.v.data(), st.x.data(), a.data(), ws); }, 5000);
  s.kinematics = median_us([&] {
    fwd_position_base_to_tip(model, st.q.data(), ws);
    fwd_velocity_base_to_tip(model, st.v.data(), ws);
  }, 20000);
  evaluate_terms(model, st.t, st.q.data(), st.v.data(), st.x.data(), ws);
  s.mass_matrix = median_us([&] { mass_matrix_tip_to_base(model, ws); }, 20000);
  s.closure = median_us([&] { closure_terms(model, ws, ClosureRows::kDynamic); }, 20000);
  s.solve = median_us([&] {
    evaluate_terms(model, st.t, st.q.data(), st.v.data(), st.x.data(), ws);  // the solve overwrites its inputs
    closed_loop_dynamics(model, a.data(), ws);
  }, 5000) - median_us([&] { evaluate_terms(model, st.t, st.q.data(), st.v.data(), st.x.data(), ws); }, 5000);
  s.signals = median_us([&] { update_signals(m); }, 5000);
  if (m.sensors) s.sensors = median_us([&] { m.sensors->sample(sensor_inputs(m)); }, 5000);
  if (m.contact) {  // the ODE broadphase alone, on the contact element's boxes where they are now
    const auto& boxes = m.contact->model().boxes;
    std::vector<char> is_static_c;
    for (const auto& b : boxes) is_static_c.push_back(b.body == kGround);
    std::unique_ptr<bool[]> is_static(new bool[boxes.size()]);
    for (std::size_t i = 0; i < boxes.size(); ++i) is_static[i] = is_static_c[i] != 0;
    contact::Broadphase bp(std::span<const bool>(is_static.get(), boxes.size()));
    std::vector<contact::ProxyPair> pairs;
    pairs.reserve(64);
    const auto world = m.contact->world_boxes();
    s.broadphase = median_us([&] {
      for (std::size_t i = 0; i < world.size(); ++i) bp.set_aabb(i, world[i].p, world[i].aabb_half());
      bp.collide(pairs);
    }, 5000);
  }
  fwd_position_base_to_tip(model, st.q.data(), ws);
  fwd_velocity_base_to_tip(model, st.v.data(), ws);
  const ElementContext ctx = element_context(model, st.t, st.q.data(), st.v.data(), ws);
  for (std::size_t e = 0; e < model.elements.size(); ++e) {
    ForceElement& el = *model.elements[e];
    const std::size_t n = el.state_count(), x0 = static_cast<std::size_t>(model.element_state_start[e]);
    const std::span<const double> x(st.x.data() + x0, n);
    const std::span<double> xdot(ws.xdot.data() + x0, n);
    s.elements.emplace_back(std::string(el.name()), median_us([&] { el.evaluate(ctx, x, xdot, ws.loads); }, 5000));
    std::vector<double> xs(st.x.begin() + static_cast<long>(x0), st.x.begin() + static_cast<long>(x0 + n));
    s.hooks.emplace_back(std::string(el.name()), median_us([&] {
                           std::copy(st.x.begin() + static_cast<long>(x0), st.x.begin() + static_cast<long>(x0 + n), xs.begin());
                           el.begin_step(ctx, model.h, xs);
                           el.end_step(ctx, model.h, xs);
                         }, 5000));
  }
  return s;
}

void print(const char* title, const Stages& s) {
  std::printf("%s: one step %.2f us (%.0fx faster than the 1.3 ms real-time step)\n", title, s.step, 1300.0 / s.step);
  std::printf("  one evaluation of the equations of motion (RK4 takes 4 per step): %.2f us\n", s.total_eval);
  std::printf("    kinematics (position + velocity)   %8.3f us\n", s.kinematics);
  std::printf("    mass matrix R^T M R and Qz          %8.3f us\n", s.mass_matrix);
  std::printf("    loop-closure terms                  %8.3f us\n", s.closure);
  std::printf("    penalty solve (LDL^T)               %8.3f us\n", s.solve);
  for (const auto& [name, us] : s.elements) {
    std::printf("    element %-27s %8.3f us%s\n", name.c_str(), us,
                name == "vehicle" ? "  (tires and driveline)" : name == "contact" ? "  (broad + narrow phase)" : "");
    if (name == "contact") std::printf("      of which the ODE broadphase     %8.3f us\n", s.broadphase);
  }
  std::printf("  once per step: element signals %.3f us, sensors %.3f us; each element's begin_step + end_step:\n",
              s.signals, s.sensors);
  for (const auto& [name, us] : s.hooks) std::printf("    element %-27s %8.3f us\n", name.c_str(), us);
}

std::string g_machine = HUDSIM_CONTENT_DIR "/machines/tractor.machine";

// The tractor in the sand yard (content/worlds/sand_yard.world): the whole step with the sand
// field, first with the bucket clear of the sand (no particles), then while it digs into the pile
// and curls (particles spawning, in contact, sleeping in the bucket).
void sand_steps(const std::string& machine) {
  dsl::Session s;
  dsl::MachineDesc d;
  dsl::WorldDesc w;
  if (!dsl::load_machine(s, machine, d) || !dsl::load_world(s, HUDSIM_CONTENT_DIR "/worlds/sand_yard.world", w)) {
    std::fputs(s.diags.render_text().c_str(), stderr);
    std::exit(2);
  }
  auto m = assemble_machine(d, w);
  ActuatorInputs in;
  in.parking_brake = true, in.throttle = 1.0, in.loader_lift = -1.0, in.four_wheel_drive = true;
  set_driver_controls(*m, in);
  for (int i = 0; i < 1900; ++i) step_machine(*m);
  const double idle = median_us([&] { step_machine(*m); }, 500);
  in.parking_brake = false, in.loader_lift = -0.3, in.gear = 1, in.throttle = 0.7;
  set_driver_controls(*m, in);
  const auto& t = m->sand->model().tool;
  const Vec3 edge_B(t.inner_max_B.x(), 0.0, t.inner_min_B.z());
  for (int i = 0; i < 20000; ++i) {
    step_machine(*m);
    if (m->ws.body[static_cast<std::size_t>(t.body.value)].point_position(edge_B).x() > 9.8) break;
  }
  const double digging = median_us([&] { step_machine(*m); }, 300, 5);
  const std::size_t n_dig = m->sand->particles().size();
  in.gear = 0, in.brake = 1.0, in.throttle = 1.0, in.loader_lift = 0.0, in.loader_tilt = 1.0;
  set_driver_controls(*m, in);
  const double curling = median_us([&] { step_machine(*m); }, 300, 5);
  std::printf("tractor+sand bucket clear of the sand: us_per_step=%.2f\n", idle);
  std::printf("tractor+sand driving into the pile: us_per_step=%.2f particles=%zu\n", digging, n_dig);
  std::printf("tractor+sand curling the load: us_per_step=%.2f particles=%zu\n", curling, m->sand->particles().size());
}

void BM_TractorStep(benchmark::State& st) {
  static auto m = load(g_machine);
  for (auto _ : st) {
    step_machine(*m);
    benchmark::ClobberMemory();
  }
}
void BM_CompactStep(benchmark::State& st) {
  static auto m = load(HUDSIM_CONTENT_DIR "/machines/compact_tractor.machine");
  for (auto _ : st) {
    step_machine(*m);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_TractorStep)->MeasureProcessCPUTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CompactStep)->MeasureProcessCPUTime()->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
  std::vector<char*> rest;
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--machine") == 0 && i + 1 < argc) {
      g_machine = argv[++i];
      continue;
    }
    rest.push_back(argv[i]);
  }
  int n = static_cast<int>(rest.size());
  auto tractor = load(g_machine);
  const Stages s = measure(*tractor);
  std::printf("us_per_step=%.3f\n", s.step);
  print(g_machine.c_str(), s);
  auto compact = load(HUDSIM_CONTENT_DIR "/machines/compact_tractor.machine");
  const Stages c = measure(*compact);
  print("compact_tractor.machine", c);
  sand_steps(g_machine);
  std::fflush(stdout);
  benchmark::Initialize(&n, rest.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
