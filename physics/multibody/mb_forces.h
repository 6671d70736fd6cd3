// Applied loads: springs-dampers, point forces/torques, joint forces (constant motor torques) and
// the generic force elements (physics/physics_element.h). Gravity is applied per body in
// mass_matrix_tip_to_base. Requires fwd_position/velocity at (q, v).
#pragma once

#include "physics/multibody/mb_state.h"

namespace hudsim::physics {

// Fills ws.loads (wrenches about the world origin per body), ws.Qjoint and the element state
// derivatives ws.xdot. Returns false with ws.status set when an element wrote a non-finite value.
bool applied_loads(const Model& m, double t, const double* q, const double* v, const double* x, Workspace& ws);

// The coupling pass (physics_element.h): resets ws.coupling and calls couple() of every element.
void couple_elements(const Model& m, const ElementContext& ctx, const double* x, Workspace& ws);

// Element context for the current kinematics of ws.
ElementContext element_context(const Model& m, double t, const double* q, const double* v, Workspace& ws);

}  // namespace hudsim::physics
