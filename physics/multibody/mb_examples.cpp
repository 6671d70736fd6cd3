#include "physics/multibody/mb_examples.h"

#include <cmath>
#include <stdexcept>

#include "physics/multibody/mb_dynamics.h"
#include "physics/multibody/mb_kinematics.h"
#include "physics/multibody/mb_loop_closure.h"
#include "physics/multibody/mb_step.h"

namespace hudsim::physics::examples {

namespace {
constexpr double kPi = 3.14159265358979323846;
using Frame = ModelBuilder::Frame;
Frame at(double x, double y = 0.0, double z = 0.0) { return Frame{Vec3(x, y, z), Mat3::Identity()}; }
// Slender rod along its x axis, body origin at one end.
int add_rod(ModelBuilder& b, const std::string& name, double length, double mass) {
  Mat3 I = Mat3::Zero();
  I(1, 1) = I(2, 2) = mass * length * length / 12.0;
  return b.add_body(name, mass, Vec3(0.5 * length, 0, 0), I);
}
}  // namespace

Model four_bar(Integrator integrator, LoopMethod loop, double h) {
  using S = FourBarSpec;
  ModelBuilder b("four_bar");
  const int crank = add_rod(b, "crank", S::crank, S::mass);
  const int coupler = add_rod(b, "coupler", S::coupler, S::mass);
  const int rocker = add_rod(b, "rocker", S::rocker, S::mass);
  // Initial guess near the open assembly; the position solve makes it exact (crank locked).
  b.add_joint("crank_pivot", JointType::kRevolute, 0, at(0), crank, at(0), {S::crank_angle0}, {}, true);
  b.add_joint("crank_coupler", JointType::kRevolute, crank, at(S::crank), coupler, at(0), {29.3 * kPi / 180 - S::crank_angle0});
  b.add_joint("rocker_pivot", JointType::kRevolute, 0, at(S::ground), rocker, at(0), {99.2 * kPi / 180});
  b.add_cut_joint("coupler_rocker", JointType::kRevolute, coupler, at(S::coupler), rocker, at(S::rocker));
  b.set_gravity(Vec3(0, -S::g, 0));
  b.set_integrator(integrator);
  b.set_loop(loop);
  b.set_step(h);
  return b.build();
}

Model chain(int bodies, Integrator integrator, double h) {
  using S = ChainSpec;
  if (bodies < 1) throw std::invalid_argument("chain: at least one body");
  ModelBuilder b("chain" + std::to_string(bodies));
  const double Ib = S::base_mass * S::base_side * S::base_side / 6.0;
  const int base = b.add_body("base", S::base_mass, Vec3::Zero(), Ib * Mat3::Identity());
  b.add_joint("base_free", JointType::kFloating, 0, at(0), base, at(0));
  int parent = base;
  double attach = 0.5 * S::base_side;
  for (int i = 1; i < bodies; ++i) {
    const int rod = add_rod(b, "rod" + std::to_string(i), S::rod_length, S::rod_mass);
    b.add_joint("hinge" + std::to_string(i), JointType::kRevolute, parent, at(attach), rod, at(0), {S::joint_angle0},
                {S::joint_rate0});
    parent = rod;
    attach = S::rod_length;
  }
  b.set_gravity(Vec3(0, -S::g, 0));
  b.set_integrator(integrator);
  b.set_step(h);
  return b.build();
}

Model chain13(Integrator integrator, double h) { return chain(13, integrator, h); }

Model tree13_three_loops(Integrator integrator, LoopMethod loop, double h) {
  ModelBuilder b("tree13_three_loops");
  const double L = 0.3;
  Mat3 Ib = Mat3::Zero();
  Ib(1, 1) = Ib(2, 2) = 1.0 * 1.2 * 1.2 / 12.0;
  const int base = b.add_body("base", 1.0, Vec3::Zero(), Ib);
  b.add_joint("base_pivot", JointType::kRevolute, 0, at(0), base, at(0), {0.0}, {0.5});
  const double rel[4] = {-kPi / 2, kPi / 6, 2 * kPi / 3, kPi / 6};  // pentagon "house" hanging below the base
  const double attach[3] = {-0.55, -0.15, 0.25};
  for (int k = 0; k < 3; ++k) {
    int parent = base;
    Frame F = at(attach[k]);
    for (int i = 0; i < 4; ++i) {
      const std::string n = "loop" + std::to_string(k + 1) + "_link" + std::to_string(i + 1);
      const int rod = add_rod(b, n, L, 1.0);
      b.add_joint(n + "_hinge", JointType::kRevolute, parent, F, rod, at(0), {rel[i]});
      parent = rod;
      F = at(L);
    }
    b.add_cut_joint("loop" + std::to_string(k + 1) + "_close", JointType::kRevolute, parent, at(L), base,
                    at(attach[k] + L));
  }
  b.set_gravity(Vec3(0, -9.81, 0));
  b.set_integrator(integrator);
  b.set_loop(loop);
  b.set_step(h);
  return b.build();
}

Simulation::Simulation(Model m) : model_(std::move(m)), state_(make_state(model_)), ws_(make_workspace(model_)) {
  const AssemblyResult r = assemble(model_, state_, ws_);
  if (!r.ok) throw std::runtime_error(model_.name + ": " + r.message);
}

Status Simulation::step() { return physics::step(model_, state_, ws_); }

double Simulation::energy() { return mechanical_energy(model_, state_, ws_); }

double Simulation::closure_error() {
  if (model_.rows.empty()) return 0.0;
  fwd_position_base_to_tip(model_, state_.q.data(), ws_);
  fwd_velocity_base_to_tip(model_, state_.v.data(), ws_);
  closure_terms(model_, ws_);
  return physics::closure_error(model_, ws_);
}

}  // namespace hudsim::physics::examples
