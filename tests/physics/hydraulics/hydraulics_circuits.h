// Test circuits built in code (values from /work/shared/reference/tractor.md), shared by the tests
// and tests/bench/hydraulics_bench.cpp.
#pragma once

#include <cmath>
#include <numbers>
#include <string_view>

#include "dsl/desc_hydraulics.h"
#include "hydraulics_harness.h"
#include "physics/hydraulics/hydraulic_circuit.h"

namespace hudsim::test {

inline constexpr double kBar = 1e5;
inline constexpr double kLitre = 1e-3;

// Bodies are named "ground", "b1", "b2", ... = index 0, 1, 2, ...
inline physics::BodyIndex body_by_name(std::string_view name) {
  if (name == "ground") return physics::kGround;
  if (name.size() == 2 && name[0] == 'b' && name[1] >= '1' && name[1] <= '9') return {name[1] - '0'};
  return {};
}

inline dsl::HydraulicVolumeDesc volume(std::string name, double v, double p0 = 0.0) {
  dsl::HydraulicVolumeDesc d;
  d.name = std::move(name);
  d.volume = v;
  d.initial_pressure = p0;
  return d;
}
inline dsl::HydraulicFixedNodeDesc tank(std::string name = "tank") {
  dsl::HydraulicFixedNodeDesc d;
  d.name = std::move(name);
  return d;
}
inline dsl::HydraulicFixedNodeDesc source(std::string name, double p) {
  dsl::HydraulicFixedNodeDesc d;
  d.name = std::move(name);
  d.kind = dsl::HydraulicFixedNodeDesc::Kind::kPressureSource;
  d.pressure = p;
  return d;
}
inline dsl::HydraulicPumpDesc pump(std::string name, std::string in, std::string out, double rpm, bool engine = false) {
  dsl::HydraulicPumpDesc d;
  d.name = std::move(name);
  d.inlet = std::move(in);
  d.outlet = std::move(out);
  d.displacement = 30e-6;  // 30 cm^3/rev
  d.volumetric_efficiency = 0.95;
  d.hydromechanical_efficiency = 0.9;
  d.driven_by_engine = engine;
  d.constant_speed = rpm * 2.0 * std::numbers::pi / 60.0;
  return d;
}
inline dsl::HydraulicReliefValveDesc relief(std::string name, std::string in, std::string out) {
  dsl::HydraulicReliefValveDesc d;
  d.name = std::move(name);
  d.inlet = std::move(in);
  d.outlet = std::move(out);
  d.cracking_pressure = 190 * kBar;
  d.full_flow_pressure = 200 * kBar;
  d.rated_flow = 60 * kLitre / 60.0;
  return d;
}
inline dsl::HydraulicDirectionalValveDesc valve(std::string name, std::string p, std::string t, std::string a,
                                                std::string b) {
  dsl::HydraulicDirectionalValveDesc d;
  d.name = std::move(name);
  d.p = std::move(p);
  d.t = std::move(t);
  d.a = std::move(a);
  d.b = std::move(b);
  d.flow_constant = 5.3e-7;
  d.time_constant = 0.03;
  return d;
}
inline dsl::HydraulicCylinderDesc cylinder(std::string name, double bore, double rod, double stroke) {
  dsl::HydraulicCylinderDesc d;
  d.name = std::move(name);
  d.bore = bore;
  d.rod = rod;
  d.stroke = stroke;
  d.dead_volume_a = 0.05 * kLitre;
  d.dead_volume_b = 0.05 * kLitre;
  d.coulomb_friction = 450;
  d.static_friction = 675;
  d.stribeck_velocity = 0.01;
  d.viscous_friction = 3000;
  return d;
}

// Pin-to-pin length of a cylinder from ground point p_W0 to the body point p_BcmP_B of body b at q.
inline double pin_length(const OneDofBody& b, double q, const Vec3& p_W0, const Vec3& p_BcmP_B) {
  const BodyKinematics k = b.kinematics(q, 0.0);
  return (k.point_position(p_BcmP_B) - p_W0).norm();
}

// The loader as two independent pendulums: b1 the lift boom (loader + payload lumped), b2 the bucket.
// Axis -y, so q > 0 raises the boom (and curls the bucket).
struct LoaderGeometry {
  OneDofBody boom, bucket;
  Vec3 lift_base_W = Vec3(0.5, 0.0, 0.9);     // on the ground (frame)
  Vec3 lift_eye_B = Vec3(-1.2, 0.0, -0.1);    // on the boom, from its centre of mass
  Vec3 tilt_base_W = Vec3(2.0, 0.0, 1.5);
  Vec3 tilt_eye_B = Vec3(-0.4, 0.0, 0.4);
  double lift_closed = 0.0, tilt_closed = 0.0;

  LoaderGeometry() {
    boom.kind = OneDofBody::Kind::kRevolute;
    boom.mass = 1500.0;
    boom.axis = -Vec3::UnitY();
    boom.origin = Vec3(0.0, 0.0, 2.0);
    boom.p_JBcm_0 = Vec3(2.0, 0.0, 0.0);
    boom.inertia_cm = 1500.0 * 2.5 * 2.5 / 12.0;
    bucket.kind = OneDofBody::Kind::kRevolute;
    bucket.mass = 300.0;
    bucket.axis = -Vec3::UnitY();
    bucket.origin = Vec3(3.0, 0.0, 1.0);
    bucket.p_JBcm_0 = Vec3(0.4, 0.0, 0.0);
    bucket.inertia_cm = 30.0;
    // Stroke 0.15 m (lift) and 0.30 m (tilt) at q = 0.
    lift_closed = pin_length(boom, 0.0, lift_base_W, lift_eye_B) - 0.15;
    tilt_closed = pin_length(bucket, 0.0, tilt_base_W, tilt_eye_B) - 0.30;
  }
};

// One lift cylinder on the boom (body "b1", eye at p_BEye_B), a closed-centre valve, the rod
// side vented to tank (laminar) so that its static pressure is zero; lift_a starts at p_a0.
inline dsl::HydraulicsDesc boom_circuit(const LoaderGeometry& g, const Vec3& p_BEye_B, double viscous,
                                        double p_a0 = 0.0) {
  dsl::HydraulicsDesc d;
  d.volumes = {volume("pump_line", 0.3 * kLitre), volume("lift_a", 0.4 * kLitre, p_a0),
               volume("lift_b", 0.4 * kLitre)};
  d.fixed_nodes = {tank()};
  d.pumps = {pump("pump", "tank", "pump_line", 2000.0)};
  d.relief_valves = {relief("relief", "pump_line", "tank")};
  auto v = valve("lift_valve", "pump_line", "tank", "lift_a", "lift_b");
  v.input = dsl::HydraulicDirectionalValveDesc::Input::kLoaderLift;
  d.directional_valves = {v};
  dsl::HydraulicOrificeDesc vent;
  vent.name = "vent";
  vent.a = "lift_b";
  vent.b = "tank";
  vent.laminar_conductance = 1e-11;
  d.orifices = {vent};
  auto c = cylinder("lift", 0.070, 0.040, 0.65);
  c.body_a = "ground";
  c.body_b = "b1";
  c.point_a = {g.lift_base_W.x(), g.lift_base_W.y(), g.lift_base_W.z()};
  c.point_b = {p_BEye_B.x(), p_BEye_B.y(), p_BEye_B.z()};
  c.closed_length = g.lift_closed;
  c.port_a = "lift_a";
  c.port_b = "lift_b";
  c.coulomb_friction = 0.0;
  c.static_friction = 0.0;
  c.viscous_friction = viscous;
  d.cylinders = {c};
  return d;
}

// The tractor's loader circuit: pump (30 cm^3/rev) -> pump line with the relief valve (190/200 bar)
// -> lift valve (open centre, bypass feeding the tilt valve) and tilt valve (open centre to tank);
// port reliefs (210/220 bar) on the four cylinder lines;
// two lift cylinders 70/40x650 on b1, two tilt cylinders 63/35x550 on b2; 0.2-0.4 L hoses.
inline dsl::HydraulicsDesc tractor_loader_desc(const LoaderGeometry& g, double rpm = 2000.0) {
  dsl::HydraulicsDesc d;
  d.volumes = {volume("pump_line", 0.3 * kLitre), volume("tilt_supply", 0.2 * kLitre),
               volume("lift_a", 0.4 * kLitre), volume("lift_b", 0.4 * kLitre),
               volume("tilt_a", 0.2 * kLitre), volume("tilt_b", 0.2 * kLitre)};
  d.fixed_nodes = {tank()};
  d.pumps = {pump("pump", "tank", "pump_line", rpm)};
  d.relief_valves = {relief("relief", "pump_line", "tank")};
  // Port (shock) reliefs on the cylinder lines: 210 bar cracking, 220 bar at 20 L/min.
  for (const char* port : {"lift_a", "lift_b", "tilt_a", "tilt_b"}) {
    auto r = relief(std::string(port) + "_shock", port, "tank");
    r.cracking_pressure = 210 * kBar;
    r.full_flow_pressure = 220 * kBar;
    r.rated_flow = 20 * kLitre / 60.0;
    d.relief_valves.push_back(r);
  }
  auto lift = valve("lift_valve", "pump_line", "tank", "lift_a", "lift_b");
  lift.open_centre = true;
  lift.bypass = "tilt_supply";
  lift.open_centre_flow_constant = 1.4e-6;
  lift.input = dsl::HydraulicDirectionalValveDesc::Input::kLoaderLift;
  auto tilt = valve("tilt_valve", "tilt_supply", "tank", "tilt_a", "tilt_b");
  tilt.open_centre = true;
  tilt.open_centre_flow_constant = 1.4e-6;
  tilt.input = dsl::HydraulicDirectionalValveDesc::Input::kLoaderTilt;
  d.directional_valves = {lift, tilt};
  for (const char* side : {"left", "right"}) {
    auto c = cylinder(std::string("lift_") + side, 0.070, 0.040, 0.65);
    c.body_a = "ground";
    c.body_b = "b1";
    c.point_a = {g.lift_base_W.x(), g.lift_base_W.y(), g.lift_base_W.z()};
    c.point_b = {g.lift_eye_B.x(), g.lift_eye_B.y(), g.lift_eye_B.z()};
    c.closed_length = g.lift_closed;
    c.port_a = "lift_a";
    c.port_b = "lift_b";
    d.cylinders.push_back(c);
    auto t = cylinder(std::string("tilt_") + side, 0.063, 0.035, 0.55);
    t.body_a = "ground";
    t.body_b = "b2";
    t.point_a = {g.tilt_base_W.x(), g.tilt_base_W.y(), g.tilt_base_W.z()};
    t.point_b = {g.tilt_eye_B.x(), g.tilt_eye_B.y(), g.tilt_eye_B.z()};
    t.closed_length = g.tilt_closed;
    t.port_a = "tilt_a";
    t.port_b = "tilt_b";
    d.cylinders.push_back(t);
  }
  return d;
}

}  // namespace hudsim::test
