// The machine schema's `hydraulics` section: lowering into HydraulicsDesc (SI) and its checks.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "dsl/dsl.h"

namespace hudsim::dsl {
namespace {

const char* kCircuit = R"(hudsim 1 machine
machine "loader" {
  hydraulics {
    fluid { bulk_modulus = 1.5e9 Pa  air = 0.5 % }
    tank tank
    volume pump_line { volume = 0.3 L }
    volume lift_a { volume = 0.4 L  pressure = 20 bar }
    volume lift_b { volume = 0.4 L }
    pump main { inlet = tank  outlet = pump_line  displacement = 30 mL  drive = engine }
    relief main_relief { inlet = pump_line  outlet = tank  cracking = 190 bar  full_flow_pressure = 200 bar  rated_flow = 60 L/min }
    valve lift {
      P = pump_line  T = tank  A = lift_a  B = lift_b
      rated_flow = 60 L/min  rated_drop = 35 bar  time_constant = 30 ms
      centre = open  centre_rated_flow = 60 L/min  centre_rated_drop = 5 bar  input = loader_lift
    }
    cylinder lift_left {
      base = frame  base_at = (0.5, 0.4, 0.9) m  eye = link3  eye_at = (0.2, 0, -0.1) m
      port_a = lift_a  port_b = lift_b
      bore = 70 mm  rod = 40 mm  stroke = 650 mm  closed_length = 1.05 m
      coulomb_friction = 450 N  static_friction = 675 N  viscous_friction = 3000 N s/m
    }
  }
}
)";

struct Loaded {
  bool ok = false;
  MachineDesc machine;
  std::string diagnostics;
};

Loaded load(const std::string& text) {
  Session session;
  session.set_filesystem(false);
  session.add_virtual_file("loader.machine", text);
  Loaded out;
  out.ok = load_machine(session, "loader.machine", out.machine);
  out.diagnostics = session.diags.render_text();
  return out;
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// The first line of the diagnostics (file:line:col: error[code]: message).
std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

TEST(SchemaHydraulics, LowersTheCircuitInSI) {
  const Loaded l = load(kCircuit);
  ASSERT_TRUE(l.ok) << l.diagnostics;
  const HydraulicsDesc& h = l.machine.hydraulics;
  EXPECT_DOUBLE_EQ(h.fluid.bulk_modulus, 1.5e9);
  EXPECT_DOUBLE_EQ(h.fluid.air_fraction, 0.005);
  ASSERT_EQ(h.volumes.size(), 3u);
  EXPECT_DOUBLE_EQ(h.volumes[0].volume, 0.3e-3);
  EXPECT_DOUBLE_EQ(h.volumes[1].initial_pressure, 20e5);
  ASSERT_EQ(h.fixed_nodes.size(), 1u);
  EXPECT_EQ(h.fixed_nodes[0].kind, HydraulicFixedNodeDesc::Kind::kTank);
  ASSERT_EQ(h.pumps.size(), 1u);
  EXPECT_DOUBLE_EQ(h.pumps[0].displacement, 30e-6);
  EXPECT_TRUE(h.pumps[0].driven_by_engine);
  ASSERT_EQ(h.relief_valves.size(), 1u);
  EXPECT_DOUBLE_EQ(h.relief_valves[0].rated_flow, 1e-3);
  ASSERT_EQ(h.directional_valves.size(), 1u);
  const auto& v = h.directional_valves[0];
  EXPECT_NEAR(v.flow_constant, 1e-3 / std::sqrt(35e5), 1e-15);  // Cv = Q_N / sqrt(dp_N) = 5.35e-7
  EXPECT_NEAR(v.open_centre_flow_constant, 1e-3 / std::sqrt(5e5), 1e-15);
  EXPECT_TRUE(v.open_centre);
  EXPECT_EQ(v.input, HydraulicDirectionalValveDesc::Input::kLoaderLift);
  EXPECT_DOUBLE_EQ(v.time_constant, 0.03);
  ASSERT_EQ(h.cylinders.size(), 1u);
  const auto& c = h.cylinders[0];
  EXPECT_EQ(c.body_a, "frame");
  EXPECT_EQ(c.body_b, "link3");
  EXPECT_DOUBLE_EQ(c.point_a[2], 0.9);
  EXPECT_DOUBLE_EQ(c.bore, 0.07);
  EXPECT_DOUBLE_EQ(c.rod, 0.04);
  EXPECT_DOUBLE_EQ(c.stroke, 0.65);
  EXPECT_DOUBLE_EQ(c.viscous_friction, 3000.0);
  EXPECT_EQ(c.where.file, "loader.machine");
  EXPECT_EQ(c.where.line, 16);
}

TEST(SchemaHydraulics, UnconnectedPort) {
  const Loaded l = load(replace(kCircuit, "port_b = lift_b", ""));
  EXPECT_FALSE(l.ok);
  EXPECT_NE(l.diagnostics.find("error[E013]"), std::string::npos) << l.diagnostics;
  EXPECT_NE(l.diagnostics.find("port_b"), std::string::npos) << l.diagnostics;
}

TEST(SchemaHydraulics, PortIntoUnknownNode) {
  const Loaded l = load(replace(kCircuit, "port_b = lift_b", "port_b = lift_bb"));
  EXPECT_FALSE(l.ok);
  EXPECT_EQ(first_line(l.diagnostics),
            "loader.machine:18:24: error[E029]: cylinder 'lift_left': port port_b opens into unknown node 'lift_bb'")
      << l.diagnostics;
  EXPECT_NE(l.diagnostics.find("known nodes: lift_a, lift_b, pump_line, tank"), std::string::npos) << l.diagnostics;
}

TEST(SchemaHydraulics, VolumeWithNoComponent) {
  const Loaded l = load(replace(kCircuit, "    tank tank\n", "    tank tank\n    volume spare { volume = 1 L }\n"));
  EXPECT_FALSE(l.ok);
  EXPECT_EQ(first_line(l.diagnostics),
            "loader.machine:6:12: error[E029]: volume 'spare' has no component opening into it")
      << l.diagnostics;
}

TEST(SchemaHydraulics, NonPositiveVolumesAndAreas) {
  Loaded l = load(replace(kCircuit, "volume lift_b { volume = 0.4 L }", "volume lift_b { volume = -0.4 L }"));
  EXPECT_FALSE(l.ok);
  EXPECT_NE(l.diagnostics.find("volume 'lift_b': volume must not be negative"), std::string::npos) << l.diagnostics;
  l = load(replace(kCircuit, "bore = 70 mm", "bore = 0 mm"));
  EXPECT_FALSE(l.ok);
  EXPECT_NE(l.diagnostics.find("cylinder 'lift_left': bore must be positive"), std::string::npos) << l.diagnostics;
  // A volume of zero with no dead volume behind it.
  l = load(replace(replace(kCircuit, "volume lift_b { volume = 0.4 L }", "volume lift_b { volume = 0 L }"),
                   "closed_length = 1.05 m", "closed_length = 1.05 m  dead_volume_b = 0 L"));
  EXPECT_FALSE(l.ok);
  EXPECT_NE(l.diagnostics.find("volume 'lift_b': its smallest volume (hose plus dead volumes) must be positive"),
            std::string::npos)
      << l.diagnostics;
}

TEST(SchemaHydraulics, RodNotSmallerThanBore) {
  const Loaded l = load(replace(kCircuit, "rod = 40 mm", "rod = 70 mm"));
  EXPECT_FALSE(l.ok);
  EXPECT_EQ(first_line(l.diagnostics),
            "loader.machine:19:21: error[E025]: cylinder 'lift_left': rod diameter 70 mm is not smaller than the bore "
            "70 mm")
      << l.diagnostics;
}

TEST(SchemaHydraulics, WrongDimensionIsReported) {
  const Loaded l = load(replace(kCircuit, "rated_flow = 60 L/min  rated_drop", "rated_flow = 60 L  rated_drop"));
  EXPECT_FALSE(l.ok);
  EXPECT_NE(l.diagnostics.find("error[E011]"), std::string::npos) << l.diagnostics;
}

}  // namespace
}  // namespace hudsim::dsl
