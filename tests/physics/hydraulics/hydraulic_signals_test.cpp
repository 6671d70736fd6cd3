// Signals of the circuit, and no heap allocation inside a step.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <set>

#include "../alloc_counter.h"
#include "hydraulics_circuits.h"
#include "hydraulics_harness.h"
#include "physics/hydraulics/hydraulic_circuit.h"


namespace hudsim::test {
namespace {

using physics::hydraulics::compile_hydraulics;
using physics::hydraulics::HydraulicCircuit;

TEST(HydraulicSignals, NamesAreUniqueAndTheWriteFillsExactlyTheDescribedCount) {
  LoaderGeometry g;
  HydraulicCircuit c(compile_hydraulics(tractor_loader_desc(g), body_by_name));
  Harness hs({g.boom, g.bucket}, c);
  hs.inputs.loader_lift = 1.0;
  for (int n = 0; n < 300; ++n) hs.step(1.3e-3);
  std::vector<physics::ElementSignal> desc;
  c.describe_signals(desc);
  std::set<std::string> names;
  for (const auto& s : desc) {
    EXPECT_TRUE(names.insert(s.name).second) << "duplicate " << s.name;
    EXPECT_FALSE(s.unit.empty()) << s.name;
  }
  // 6 volume pressures, 2 spools, 1+4 reliefs, 2x5 valve edges, pump flow + pressure, 4 x 6 cylinder values.
  EXPECT_EQ(desc.size(), 6u + 2u + 5u + 10u + 2u + 24u);
  std::vector<double> out(desc.size() + 1, -12345.0);
  c.write_signals(hs.context(), hs.x(), std::span<double>(out.data(), desc.size()));
  EXPECT_EQ(out.back(), -12345.0);
  for (std::size_t i = 0; i < desc.size(); ++i) EXPECT_TRUE(std::isfinite(out[i])) << desc[i].name;
  for (const char* n : {"hydraulics.lift_valve.spool", "hydraulics.lift_left.stroke", "hydraulics.lift_left.velocity",
                        "hydraulics.lift_left.force", "hydraulics.tilt_right.pressure_b", "hydraulics.relief.flow",
                        "hydraulics.lift_valve.p_to_a.flow", "hydraulics.pump_line.pressure"})
    EXPECT_TRUE(names.count(n)) << n;
  // The lift spool is open and the lift cylinders extend.
  std::size_t spool = 0, vel = 0;
  for (std::size_t i = 0; i < desc.size(); ++i) {
    if (desc[i].name == "hydraulics.lift_valve.spool") spool = i;
    if (desc[i].name == "hydraulics.lift_left.velocity") vel = i;
  }
  EXPECT_NEAR(out[spool], 1.0, 1e-5);  // 13 time constants
  EXPECT_GT(out[vel], 0.05);
}

TEST(HydraulicSignals, StepDoesNotAllocate) {
  LoaderGeometry g;
  HydraulicCircuit c(compile_hydraulics(tractor_loader_desc(g), body_by_name));
  Harness hs({g.boom, g.bucket}, c);
  hs.inputs.loader_lift = 1.0;
  hs.inputs.loader_tilt = -0.5;
  hs.step(1.3e-3);  // the harness sizes its own buffers on the first step
  const long before = hudsim::test::allocation_count();
  for (int n = 0; n < 500; ++n) {
    hs.inputs.loader_lift = n < 250 ? 1.0 : -1.0;
    hs.step(1.3e-3);
  }
  EXPECT_EQ(hudsim::test::allocation_count(), before);
}

}  // namespace
}  // namespace hudsim::test
