// The hydraulic circuit as a force element of the semi-recursive multibody solver: a boom on a
// revolute joint lifted by one cylinder reaches the analytic static pressure, and agrees with the
// one-DOF harness run of the same circuit.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "hydraulics_circuits.h"
#include "hydraulics_harness.h"
#include "physics/hydraulics/hydraulic_circuit.h"
#include "physics/multibody/mb_examples.h"
#include "physics/multibody/mb_model.h"

namespace hudsim::test {
namespace {

using physics::hydraulics::compile_hydraulics;
using physics::hydraulics::HydraulicCircuit;

constexpr double kH = 1.3e-3;
constexpr double kAreaA = std::numbers::pi / 4 * 0.07 * 0.07;


TEST(HydraulicMultibody, BoomOnRevoluteJointReachesAnalyticStaticPressure) {
  LoaderGeometry g;
  // The boom's body frame: origin at the pivot, world axes at q = 0; the joint axis (F's z) is -y.
  const Vec3 p_BoBcm_B = g.boom.p_JBcm_0;
  const Vec3 p_BoEye_B = p_BoBcm_B + g.lift_eye_B;
  auto circuit = std::make_shared<HydraulicCircuit>(compile_hydraulics(
      boom_circuit(g, p_BoEye_B, 2.0e4), body_by_name,
      [&](physics::BodyIndex b) { return b.value == 1 ? p_BoBcm_B : Vec3::Zero(); }));
  physics::ModelBuilder b("boom");
  physics::Mat3 inertia = physics::Mat3::Zero();
  inertia(0, 0) = 10.0;
  inertia(1, 1) = inertia(2, 2) = g.boom.inertia_cm;
  const int boom = b.add_body("boom", g.boom.mass, p_BoBcm_B, inertia);
  ASSERT_EQ(boom, 1);
  physics::ModelBuilder::Frame F;
  F.p = g.boom.origin;
  F.R << 1, 0, 0, 0, 0, -1, 0, 1, 0;  // columns x = (1,0,0), y = (0,0,1), z = (0,-1,0)
  physics::ModelBuilder::Frame M;
  M.R = F.R;
  b.add_joint("pivot", physics::JointType::kRevolute, 0, F, boom, M, {0.0});
  b.add_element(circuit);
  b.set_step(kH);
  physics::examples::Simulation sim(b.build());

  auto& ws = sim.workspace();
  ws.inputs.loader_lift = 1.0;
  for (int n = 0; n < 1150; ++n) ASSERT_TRUE(sim.step().ok()) << n;
  ws.inputs.loader_lift = 0.0;
  for (int n = 0; n < 8000; ++n) ASSERT_TRUE(sim.step().ok()) << n;
  const auto& s = sim.state();
  const double q = s.q[0];
  EXPECT_GT(q, 0.2);
  EXPECT_NEAR(s.v[0], 0.0, 1e-6);
  const std::size_t x0 = sim.model().element_state_start[0];
  const double p_a = s.x[x0 + 1], p_b = s.x[x0 + 2];
  EXPECT_NEAR(p_b, 0.0, 1.0);
  // Analytic: p_A A_A ((p_eye - J) x e) . a = -tau_gravity at the final angle.
  const physics::BodyKinematics k = g.boom.kinematics(q, 0.0);
  const Vec3 p_W_eye = k.point_position(g.lift_eye_B);
  const Vec3 e = (p_W_eye - g.lift_base_W).normalized();
  const double arm = (p_W_eye - g.boom.origin).cross(e).dot(g.boom.axis);
  const double p_static = -g.boom.gravity_force(Vec3(0, 0, -9.81), q) / arm / kAreaA;
  EXPECT_NEAR(p_a, p_static, 1e-4 * p_static);

  // The same circuit on the one-DOF harness: same angle and pressure to RK4 round-off.
  HydraulicCircuit c2(compile_hydraulics(boom_circuit(g, p_BoEye_B, 2.0e4), body_by_name,
                                         [&](physics::BodyIndex bi) { return bi.value == 1 ? p_BoBcm_B : Vec3::Zero(); }));
  Harness hs({g.boom}, c2);
  hs.inputs.loader_lift = 1.0;
  for (int n = 0; n < 1150; ++n) hs.step(kH);
  hs.inputs.loader_lift = 0.0;
  for (int n = 0; n < 8000; ++n) hs.step(kH);
  EXPECT_NEAR(hs.bodies()[0].q, q, 1e-6);
  EXPECT_NEAR(hs.x()[1], p_a, 1e-4 * p_static);
}

// A circuit without a solution in floating point: a check valve that opens fully within less than
// one unit of round-off at its cracking pressure, fed by a pump whose flow it would pass only part
// open. Newton cycles between "closed" and "open"; after the damped retry the step fails with a
// status naming the circuit instead of accepting an unconverged pressure.
TEST(HydraulicMultibody, UnconvergedPressureSolveFailsTheStepNamingTheCircuit) {
  dsl::HydraulicsDesc d;
  d.volumes = {volume("line", 0.2 * kLitre, 99 * kBar)};
  d.fixed_nodes = {tank()};
  d.pumps = {pump("pump", "tank", "line", 1500.0)};
  dsl::HydraulicCheckValveDesc cv;
  cv.name = "snap";
  cv.inlet = "line";
  cv.outlet = "tank";
  cv.flow_constant = 1e-6;       // fully open: 3.2 L/s at 100 bar, 4.5 x the pump's 0.71 L/s
  cv.cracking_pressure = 100 * kBar;
  cv.opening_pressure = 1e-30;   // Pa: a jump at double precision
  d.check_valves = {cv};
  auto circuit = std::make_shared<HydraulicCircuit>(compile_hydraulics(d, body_by_name), "boom_hydraulics");
  physics::ModelBuilder b("stand");
  const int body = b.add_body("stand", 1.0, Vec3::Zero(), physics::Mat3::Identity());
  b.add_joint("pin", physics::JointType::kRevolute, 0, {}, body, {}, {0.0});
  b.add_element(circuit);
  b.set_step(kH);
  physics::examples::Simulation sim(b.build());
  physics::Status st;
  int n = 0;
  for (; n < 100 && st.ok(); ++n) st = sim.step();
  ASSERT_FALSE(st.ok()) << "converged at p = " << sim.state().x[0];
  EXPECT_EQ(st.code, physics::Status::kElementFailed);
  EXPECT_EQ(st.element, 0);
  const std::string message = physics::describe(sim.model(), st);
  EXPECT_NE(message.find("in element 'boom_hydraulics': hydraulics 'boom_hydraulics': the pressure solve did not "
                         "converge"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("volume 'line'"), std::string::npos) << message;
  EXPECT_EQ(circuit->last_newton_iterations(), 60);
}

}  // namespace
}  // namespace hudsim::test
