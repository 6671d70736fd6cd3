// Recursive kinematics in Z form (paper Eqs 1-4; reference/semirecursive.md):
//   fwd_position_base_to_tip:  body poses, joint origins, joint vectors b (position dependent)
//   fwd_velocity_base_to_tip:  Z_j = Z_i + b_j zdot_j and the bias accelerations D_j (zddot = 0)
//   body_accelerations:        Zdot_j = D_j + b_j zddot_j accumulated
// Point queries for any body point follow.
#pragma once

#include "physics/multibody/mb_state.h"

namespace hudsim::physics {

void fwd_position_base_to_tip(const Model& m, const double* q, Workspace& ws);
void fwd_velocity_base_to_tip(const Model& m, const double* v, Workspace& ws);
// Zdot (nbody) from the bias accelerations and joint accelerations a (nv).
void body_accelerations(const Model& m, const double* a, const Workspace& ws, Vec6* Zdot);

// Position coordinate derivative qdot (nq) from v (nv) (Euler parameter rates for rotations).
void position_derivative(const Model& m, const double* q, const double* v, double* qdot);
// q <- q "+" dv: adds a velocity-space increment exactly (finite rotations for Euler parameters).
void advance_positions(const Model& m, double* q, const double* dv);
void normalize_positions(const Model& m, double* q);

// Any point P of body b, given in b's author frame... here in b's centre-of-mass frame.
inline Vec3 point_position(const Workspace& ws, int b, const Vec3& p_BcmP_B) { return ws.body[b].point_position(p_BcmP_B); }
inline Vec3 point_velocity(const Workspace& ws, int b, const Vec3& p_WP) { return ws.body[b].point_velocity(p_WP); }
// Acceleration of the world point p_WP of body b given the body acceleration Zdot_b.
inline Vec3 point_acceleration(const Workspace& ws, int b, const Vec6& Zdot_b, const Vec3& p_WP) {
  const Vec3 w = ws.body[b].w_WB;
  return Zdot_b.head<3>() + Zdot_b.tail<3>().cross(p_WP) + w.cross(ws.body[b].point_velocity(p_WP));
}

}  // namespace hudsim::physics
