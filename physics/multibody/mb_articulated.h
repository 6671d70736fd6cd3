// O(n) articulated-body forward dynamics in Z form, for trees without loop-closure rows (the RK4
// path of open mechanisms). Every 6-vector and 6x6 inertia is about the world origin, so nothing
// is transformed between bodies. With Y_j = Zdot_j - D_j (D from fwd_velocity_base_to_tip),
//   Y_child = Y_parent + B_j zddot_j                                         (no bias term)
// and each body's Newton-Euler equations read Mbar_j Y_j = Q~_j + f_j - sum_children f_c, with
// Q~_j the residual wrench of mass_matrix_tip_to_base (applied + gravity - inertial terms with
// Zdot = D) and f_j the wrench passed through joint j, B_j^T f_j = tau_j. Tip to base, with
// f_j = IA_j Y_j - P_j:
//   IA_j = Mbar_j + sum_c Ia_c,   P_j = Q~_j + sum_c Pa_c,
//   U = IA B,  D = B^T U,  u = tau + B^T P,  w = D^-1 u,
//   Ia = IA - U D^-1 U^T,  Pa = P - U w;
// base to tip: zddot_j = w - (U D^-1)^T Y_parent,  Y_j = Y_parent + B_j zddot_j.
// Gives the same zddot as Mz zddot = Qz (tested), with no nv x nv matrix.
#pragma once

#include "physics/multibody/mb_state.h"

namespace hudsim::physics {

// Children lists for the backward pass (make_workspace calls it).
void articulated_workspace(const Model& m, Workspace& ws);

// After fwd_position/velocity and applied_loads: zddot into a (nv). Returns false with ws.status
// (kSingular) when a joint's D is not positive definite.
bool articulated_dynamics(const Model& m, double* a, Workspace& ws);

}  // namespace hudsim::physics
