// The build check of hudlint (tools/content_check.cpp: physics::assemble_machine of the lowered
// machine) on a chain of 20,000 bodies on revolute joints (issue 19), and its first part alone,
// build_model (the ModelBuilder). The machine is lowered once, outside the timed loop.
//   build/bin/build_check_bench [benchmark flags]
#include <benchmark/benchmark.h>

#include <fmt/format.h>

#include <string>

#include "dsl/dsl.h"
#include "physics/machine/machine.h"
#include "physics/multibody/mb_build.h"

#include "tests/bench/chain_machine.h"

namespace {
using namespace hudsim;

using hudsim::bench::chain_machine;

const dsl::MachineDesc& chain20k() {
  static const dsl::MachineDesc desc = [] {
    dsl::Session session;
    session.set_filesystem(false);
    session.add_virtual_file("chain.machine", chain_machine(20000));
    dsl::MachineDesc m;
    if (!dsl::load_machine(session, "chain.machine", m)) throw std::runtime_error("the chain has errors");
    return m;
  }();
  return desc;
}

void BM_BuildCheckChain20k(benchmark::State& state) {
  const dsl::MachineDesc& desc = chain20k();
  for (auto _ : state) {
    auto m = physics::assemble_machine(desc, dsl::WorldDesc{});
    benchmark::DoNotOptimize(m->model.joints.data());
  }
}
BENCHMARK(BM_BuildCheckChain20k)->Unit(benchmark::kMillisecond);

void BM_BuildModelChain20k(benchmark::State& state) {
  const dsl::MachineDesc& desc = chain20k();
  for (auto _ : state) {
    physics::Model model = physics::build_model(desc.mechanism);
    benchmark::DoNotOptimize(model.joints.data());
  }
}
BENCHMARK(BM_BuildModelChain20k)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
