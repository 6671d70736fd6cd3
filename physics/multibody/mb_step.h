// The multibody step: one call advances the state by the model's step h with its integrator and
// loop-closure method, calling the force elements' begin_step/end_step, and checks the result
// (non-finite values or divergence stop the run with a Status naming the joint/body/element;
// the state is then left at the last good step). Never throws, never allocates.
#pragma once

#include "physics/multibody/mb_assembly.h"
#include "physics/multibody/mb_state.h"

namespace hudsim::physics {

Status step(const Model& m, State& s, Workspace& ws);
// Steps until s.t >= t_end (within h/2) or a failure.
Status simulate_until(const Model& m, State& s, Workspace& ws, double t_end);
// Checks q, v, x for non-finite values and divergence (names the first bad coordinate's joint).
Status check_state(const Model& m, const State& s);

}  // namespace hudsim::physics
