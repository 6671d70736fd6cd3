// The tractor's loader circuit authored in the machine language gives the same simulation as the
// circuit built in C++ (every field of the schema reaches the physics). Unit conversions round
// differently (30 mL = 30 * 1e-6, 2000 rpm = 2000 * 2 pi / 60), hence a 1e-9 relative tolerance.
#include <gtest/gtest.h>

#include <cmath>

#include <fmt/format.h>

#include "dsl/dsl.h"
#include "hydraulics_circuits.h"
#include "hydraulics_harness.h"
#include "physics/hydraulics/hydraulic_circuit.h"

namespace hudsim::test {
namespace {

using physics::hydraulics::compile_hydraulics;
using physics::hydraulics::HydraulicCircuit;

std::string v3(const Vec3& v) { return fmt::format("({:.17g}, {:.17g}, {:.17g}) m", v.x(), v.y(), v.z()); }

std::string loader_text(const LoaderGeometry& g) {
  std::string cyl;
  for (const char* side : {"left", "right"}) {
    cyl += fmt::format(R"(
    cylinder lift_{0} {{
      base = ground  base_at = {1}  eye = b1  eye_at = {2}  port_a = lift_a  port_b = lift_b
      bore = 70 mm  rod = 40 mm  stroke = 650 mm  closed_length = {3:.17g} m
      coulomb_friction = 450 N  static_friction = 675 N  stribeck_velocity = 10 mm/s  viscous_friction = 3000 N s/m
    }}
    cylinder tilt_{0} {{
      base = ground  base_at = {4}  eye = b2  eye_at = {5}  port_a = tilt_a  port_b = tilt_b
      bore = 63 mm  rod = 35 mm  stroke = 550 mm  closed_length = {6:.17g} m
      coulomb_friction = 450 N  static_friction = 675 N  stribeck_velocity = 10 mm/s  viscous_friction = 3000 N s/m
    }})",
                       side, v3(g.lift_base_W), v3(g.lift_eye_B), g.lift_closed, v3(g.tilt_base_W), v3(g.tilt_eye_B),
                       g.tilt_closed);
  }
  std::string shocks;
  for (const char* port : {"lift_a", "lift_b", "tilt_a", "tilt_b"})
    shocks += fmt::format(
        "    relief {0}_shock {{ inlet = {0}  outlet = tank  cracking = 210 bar  full_flow_pressure = 220 bar  "
        "rated_flow = 20 L/min }}\n",
        port);
  return fmt::format(R"(hudsim 1 machine
machine "loader" {{
  hydraulics {{
    tank tank
    volume pump_line {{ volume = 0.3 L }}
    volume tilt_supply {{ volume = 0.2 L }}
    volume lift_a {{ volume = 0.4 L }}
    volume lift_b {{ volume = 0.4 L }}
    volume tilt_a {{ volume = 0.2 L }}
    volume tilt_b {{ volume = 0.2 L }}
    pump pump {{ inlet = tank  outlet = pump_line  displacement = 30 mL  drive = constant  speed = 2000 rpm }}
    relief relief {{ inlet = pump_line  outlet = tank  cracking = 190 bar  full_flow_pressure = 200 bar  rated_flow = 60 L/min }}
{0}    valve lift_valve {{
      P = pump_line  T = tank  A = lift_a  B = lift_b  rated_flow = 60 L/min  rated_drop = 35 bar
      centre = open  bypass = tilt_supply  centre_rated_flow = 60 L/min  centre_rated_drop = 5 bar  input = loader_lift
    }}
    valve tilt_valve {{
      P = tilt_supply  T = tank  A = tilt_a  B = tilt_b  rated_flow = 60 L/min  rated_drop = 35 bar
      centre = open  centre_rated_flow = 60 L/min  centre_rated_drop = 5 bar  input = loader_tilt
    }}{1}
  }}
}}
)",
                     shocks, cyl);
}

TEST(HydraulicsDsl, AuthoredLoaderCircuitMatchesTheCppOne) {
  LoaderGeometry g;
  dsl::Session session;
  session.set_filesystem(false);
  session.add_virtual_file("loader.machine", loader_text(g));
  dsl::MachineDesc machine;
  ASSERT_TRUE(dsl::load_machine(session, "loader.machine", machine)) << session.diags.render_text();

  // The C++ circuit with the catalogue-derived flow constants of the text.
  dsl::HydraulicsDesc ref = tractor_loader_desc(g);
  for (auto& v : ref.directional_valves) {
    v.flow_constant = 1e-3 / std::sqrt(35e5);
    v.open_centre_flow_constant = 1e-3 / std::sqrt(5e5);
  }
  // The C++ helper orders the cylinders lift_left, tilt_left, lift_right, tilt_right like the text.
  HydraulicCircuit a(compile_hydraulics(machine.hydraulics, body_by_name));
  HydraulicCircuit b(compile_hydraulics(ref, body_by_name));
  ASSERT_EQ(a.model().branch.size(), b.model().branch.size());
  Harness ha({g.boom, g.bucket}, a), hb({g.boom, g.bucket}, b);
  for (int n = 0; n < 1500; ++n) {
    for (Harness* h : {&ha, &hb}) {
      h->inputs.loader_lift = n > 100 && n < 1200 ? 1.0 : 0.0;
      h->inputs.loader_tilt = n > 700 ? -0.6 : 0.0;
      h->step(1.3e-3);
    }
  }
  ASSERT_EQ(ha.x().size(), hb.x().size());
  for (std::size_t i = 0; i < ha.x().size(); ++i)
    EXPECT_NEAR(ha.x()[i], hb.x()[i], 1e-9 * std::max(1.0, std::abs(hb.x()[i]))) << "state " << i;
  EXPECT_NEAR(ha.bodies()[0].q, hb.bodies()[0].q, 1e-12);
  EXPECT_NEAR(ha.bodies()[1].q, hb.bodies()[1].q, 1e-12);
  EXPECT_GT(ha.bodies()[0].q, 0.1);  // it lifted
}

}  // namespace
}  // namespace hudsim::test
