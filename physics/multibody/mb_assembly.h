// Consistent initial assembly of closed loops: a position solve Phi(z) = 0 (damped least-norm
// Gauss-Newton, keeping locked_for_assembly joints at their values), then a velocity projection
// onto Phi_z zdot = 0. And the numerical rank of the constraint Jacobian (degrees of freedom).
#pragma once

#include <string>

#include "physics/multibody/mb_state.h"

namespace hudsim::physics {

struct AssemblyResult {
  bool ok = true;
  double closure_error = 0.0;  // max |Phi| after the solve
  int iterations = 0;
  std::string message;         // why no consistent assembly exists (names the cut joint)
  std::string cut_joint;       // the cut joint whose loop could not be closed (empty when ok)
};

AssemblyResult assemble(const Model& m, State& s, Workspace& ws, double tolerance = 1e-12, int max_iterations = 100);

// Rank of Phi_z at the state's positions (singular values above 1e-9 of the largest).
int constraint_rank(const Model& m, const State& s, Workspace& ws);
// nv - rank(Phi_z).
int degrees_of_freedom(const Model& m, const State& s, Workspace& ws);

}  // namespace hudsim::physics
