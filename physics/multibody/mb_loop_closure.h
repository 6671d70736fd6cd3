// Loop-closure equations Phi(z) = 0 of the cut joints, their Jacobian Phi_z (nc x nv), Phidot and
// the bias Phidot_z zdot (relative accelerations with zddot = 0). Requires fwd_position and
// fwd_velocity of the same state.
#pragma once

#include "physics/multibody/mb_state.h"

namespace hudsim::physics {

void closure_terms(const Model& m, Workspace& ws);
// Largest |Phi| component (after closure_terms).
double closure_error(const Model& m, const Workspace& ws);
// Norm of Phi (after closure_terms).
double closure_norm(const Model& m, const Workspace& ws);

}  // namespace hudsim::physics
