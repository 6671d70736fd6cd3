// Loop-closure equations Phi(z) = 0 of the cut joints, their Jacobian Phi_z (nc x nv), Phidot and
// the bias Phidot_z zdot (relative accelerations with zddot = 0). Requires fwd_position and
// fwd_velocity of the same state.
#pragma once

#include "physics/multibody/mb_state.h"

namespace hudsim::physics {

enum class ClosureRows { kAll, kDynamic };
// kAll: every row of m.rows, in order (assembly, reporting). kDynamic: m.dynamic_rows, into the
// first dynamic_row_count() entries of phi, phidot, bias and Phi_z (the equations of motion).
void closure_terms(const Model& m, Workspace& ws, ClosureRows which = ClosureRows::kAll);
// Fills m.dynamic_rows from m.rows: drops the rows whose value the joints keep constant. Bodies
// reached from the ground only through revolutes about one world direction n (and prismatics
// perpendicular to it, fixed and planar joints normal to it) move in planes normal to n; a cut
// between two such bodies keeps its point row along n (when n is a world axis), its axis rows
// with one vector along n and the other normal to it, and its line rows normal to n constant.
void select_dynamic_rows(Model& m);
// The model's mass scale for loop closure: the smallest effective mass of a dynamic closure row
// at q0, 1 / sum_i Phi_z(r,i)^2 / Mz(i,i) (the diagonal estimate of 1 / (Phi_z Mz^-1 Phi_z^T)_rr;
// kg for point and line rows, kg m^2 for axis rows). 0 without dynamic rows. Allocates (build time).
double loop_mass_scale(const Model& m);
// Largest |Phi| component (after closure_terms).
double closure_error(const Model& m, const Workspace& ws);
// Norm of Phi (after closure_terms).
double closure_norm(const Model& m, const Workspace& ws);

}  // namespace hudsim::physics
