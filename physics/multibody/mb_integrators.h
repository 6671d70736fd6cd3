// Time integrators (chosen per model, Model::integrator):
//   integrate_rk4:          explicit RK4 with penalty loop closure
//   integrate_trapezoidal:  implicit trapezoidal rule, Newton iterations on zddot_{n+1}; loop
//                           closure by penalty or by the index-3 augmented Lagrangian with
//                           mass-orthogonal projections of velocities and accelerations (ALI3-P)
// Both leave the step's result in s; step() (mb_step.h) wraps them with checks.
#pragma once

#include "physics/multibody/mb_state.h"

namespace hudsim::physics {

bool integrate_rk4(const Model& m, State& s, Workspace& ws, double h);
bool integrate_trapezoidal(const Model& m, State& s, Workspace& ws, double h);

// Derivatives at the current state (a, element rates) for the implicit integrators.
bool refresh_derivatives(const Model& m, State& s, Workspace& ws);

}  // namespace hudsim::physics
