// Vehicle benchmarks (issue 6): cost of the vehicle force element (powertrain + 4 lumped LuGre
// tires of N discs) per evaluation, and per 1.3 ms step of the multibody solver (RK4: 4
// evaluations) compared with the same floating chassis without the element (the baseline).
// Times are thread CPU time (the machine is shared).
#include <benchmark/benchmark.h>

#include <ctime>
#include <memory>

#include "../physics/vehicle/vehicle_test_rig.h"
#include "physics/multibody/mb_model.h"
#include "physics/multibody/mb_state.h"
#include "physics/multibody/mb_step.h"
#include "physics/vehicle/vehicle_element.h"

namespace {
using namespace hudsim::physics;
using namespace hudsim::physics::vehicle;
namespace dsl = hudsim::dsl;

double cpu_seconds() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct Scene {
  std::unique_ptr<Terrain> terrain;
  std::shared_ptr<VehicleElement> vehicle;
  Model model;
  State state;
  Workspace ws;
  Scene(bool with_vehicle, int discs) {
    dsl::TerrainDesc td;
    td.kind = dsl::TerrainDesc::Kind::undulations;  // a terrain that costs like a real one
    td.amplitude = 0.05;
    terrain = make_terrain(td);
    ModelBuilder b("tractor");
    const auto chassis = test::reference_chassis();
    const int body = b.add_body("chassis", chassis.mass, Vec3::Zero(), chassis.inertia_B);
    b.add_joint("free", JointType::kFloating, 0, {}, body, {}, {0, 0, chassis.p_W.z(), 1, 0, 0, 0});
    if (with_vehicle) {
      dsl::VehicleDesc d = test::reference_tractor();
      for (auto& w : d.wheels) w.discs = discs;
      vehicle = std::make_shared<VehicleElement>(d, *terrain, [&](const std::string&) { return BodyIndex{body}; });
      b.add_element(vehicle);
    }
    model = b.build();
    state = make_state(model);
    ws = make_workspace(model);
    ws.inputs.gear = 2;
    ws.inputs.throttle = 0.6;
    ws.inputs.four_wheel_drive = true;
  }
};

// One multibody step with and without the vehicle element; the state is restored every 770
// steps (1 s of driving off a standing start).
void step_bench(benchmark::State& bs, bool with_vehicle, int discs) {
  Scene s(with_vehicle, discs);
  for (int i = 0; i < 770; ++i) step(s.model, s.state, s.ws);  // warm up: settle, engage the gear
  const State s0 = s.state;
  double seconds = 0.0;
  long total = 0;
  for (auto _ : bs) {
    s.state = s0;
    const double t0 = cpu_seconds();
    for (int i = 0; i < 770; ++i) step(s.model, s.state, s.ws);
    seconds += cpu_seconds() - t0;
    total += 770;
    benchmark::DoNotOptimize(s.state.q.data());
  }
  bs.counters["us_per_step"] = 1e6 * seconds / static_cast<double>(total);
}
void BM_FloatingChassis_NoVehicle(benchmark::State& s) { step_bench(s, false, 5); }
void BM_FloatingChassis_Vehicle_Discs(benchmark::State& s) { step_bench(s, true, static_cast<int>(s.range(0))); }
BENCHMARK(BM_FloatingChassis_NoVehicle)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FloatingChassis_Vehicle_Discs)->Arg(1)->Arg(5)->Arg(10)->Unit(benchmark::kMicrosecond);

// One evaluate() of the element at a driving state (4 tires, 5 discs): the per-stage cost.
void BM_VehicleEvaluate(benchmark::State& bs) {
  Scene s(true, 5);
  for (int i = 0; i < 770; ++i) step(s.model, s.state, s.ws);
  const ElementContext ctx = [&] {
    ElementContext c;
    c.bodies = s.ws.body;
    c.inputs = &s.ws.inputs;
    c.coupling = &s.ws.coupling;
    return c;
  }();
  std::vector<double> xdot(s.state.x.size());
  Loads loads;
  loads.resize(s.ws.body.size(), 0);
  const double t0 = cpu_seconds();
  long n = 0;
  for (auto _ : bs) {
    loads.clear();
    s.vehicle->evaluate(ctx, s.state.x, xdot, loads);
    benchmark::DoNotOptimize(xdot.data());
    ++n;
  }
  bs.counters["ns_per_eval"] = 1e9 * (cpu_seconds() - t0) / static_cast<double>(n);
}
BENCHMARK(BM_VehicleEvaluate);

// One lumped LuGre evaluation (Eqs 20-22), the innermost piece.
void BM_LuGre(benchmark::State& bs) {
  const LuGreParams p;
  double z = 0.001;
  for (auto _ : bs) {
    const LuGreOutput o = lugre_evaluate(p, {0.3, 0.05, 5.0, 1.0}, z, 0.0, 1.3e-3);
    z += 1e-9 * o.zdot_x;
    benchmark::DoNotOptimize(o);
  }
}
BENCHMARK(BM_LuGre);

}  // namespace

BENCHMARK_MAIN();
