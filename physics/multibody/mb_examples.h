// Ready-made models (the benchmark four-bar, chains, a 13-body tree with 3 loops) for tests,
// benchmarks and the peer comparison (tests/peers/). Each returns a Model; Simulation bundles
// a model with its assembled state and workspace:
//
//   auto sim = hudsim::physics::examples::Simulation(hudsim::physics::examples::four_bar());
//   for (int i = 0; i < 7693; ++i) if (!sim.step().ok()) break;
//   double E = sim.energy(), err = sim.closure_error();
#pragma once

#include "physics/multibody/mb_model.h"
#include "physics/multibody/mb_state.h"

namespace hudsim::physics::examples {

// The four-bar of issue 3: ground pivots A (0,0,0) and D (1,0,0), crank AB 0.3 m, coupler BC 1.0 m,
// rocker DC 0.8 m, uniform 1 kg slender rods (I = m L^2 / 12 about their centre, 0 along the rod),
// revolutes about z, gravity -9.81 along y, crank at 90 degrees at rest; the coupler-rocker
// revolute at C is the cut joint. Coordinates: crank angle (absolute), coupler angle relative
// to the crank, rocker angle (absolute), all about z.
struct FourBarSpec {
  static constexpr double ground = 1.0, crank = 0.3, coupler = 1.0, rocker = 0.8, mass = 1.0, g = 9.81;
  static constexpr double crank_angle0 = 1.5707963267948966;  // rad
  static constexpr double h = 1.3e-3, duration = 10.0;
};
Model four_bar(Integrator integrator = Integrator::kRk4, LoopMethod loop = LoopMethod::kPenalty, double h = 1.3e-3);

// A chain of n bodies: a floating base (1 kg cube, 0.2 m side, at rest at the origin) plus n - 1
// revolute rods (0.3 m, 1 kg, about z; the first hinged at the base's +x face, each next one at the
// previous rod's tip), every revolute at 0.2 rad and 1 rad/s; gravity -9.81 along y.
struct ChainSpec {
  static constexpr double base_mass = 1.0, base_side = 0.2, rod_length = 0.3, rod_mass = 1.0;
  static constexpr double joint_angle0 = 0.2, joint_rate0 = 1.0, g = 9.81;
};
Model chain(int bodies, Integrator integrator = Integrator::kRk4, double h = 1.3e-3);
// The 13-body chain of issue 3 (18 DOF): chain(13).
Model chain13(Integrator integrator = Integrator::kRk4, double h = 1.3e-3);

// 13 bodies, 3 loops: a 1.2 m base rod hinged at its centre to the ground carries three hanging
// pentagon loops of four 0.3 m rods each (each loop closed by a revolute cut joint on the base);
// 7 degrees of freedom; gravity -9.81 along y; the base starts turning at 0.5 rad/s.
Model tree13_three_loops(Integrator integrator = Integrator::kRk4, LoopMethod loop = LoopMethod::kPenalty,
                         double h = 1.3e-3);

// A model with its assembled, consistent initial state and workspace.
class Simulation {
 public:
  explicit Simulation(Model m);  // throws std::runtime_error when the loops cannot be assembled
  Status step();
  double energy();          // mechanical energy (J)
  double closure_error();   // max |Phi| (m for point equations)
  const Model& model() const { return model_; }
  State& state() { return state_; }
  Workspace& workspace() { return ws_; }

 private:
  Model model_;
  State state_;
  Workspace ws_;
};

}  // namespace hudsim::physics::examples
