// Narrow phase: the separating-axis test of two oriented boxes over the 15 potential axes
// (the paper's Eqs 14-16): the three face normals of each box and the nine cross products of
// their edge directions. For a candidate axis L the boxes do not overlap if
//     |T . L| > d_E + d_F,   d_E = sum_k e_k |E_k . L|,   d_F = sum_k f_k |F_k . L|      (14-16)
// with T the vector between the centres, e_k, f_k the half extents and E_k, F_k the unit axes.
// (The paper's Eqs 15-16 write two terms per box, the 2-D case; in 3-D each sum has three terms,
// and the absolute values make the projected radius orientation independent.)
//
// Minimum penetration: for overlapping boxes the overlap along each (normalised) axis is
// o_i = d_E + d_F - |T . L_i|. The minimum over the 15 axes is the exact penetration depth (the
// minimal translation that separates the boxes: the faces of the Minkowski difference of two boxes
// have exactly these normals); its axis, oriented from box A to box B, is the contact normal.
// Edge-edge axes whose edges are parallel (|E_i x F_j| < 1e-6) are skipped: the face axes cover them.
//
// Single collision point: for a face axis the incident face of the other box is clipped against
// the side planes of the reference face (Sutherland-Hodgman), giving N <= 8 points with
// penetrations d_k (positive behind the reference face). The contact point is the mean of the
// clipped points weighted by max(d_k, 0), each moved half its penetration toward the reference
// face (mid-way between the surfaces), and the penalty depth is mean_k max(d_k, 0). A force
// K * penalty_depth at that point equals N springs of K / N at the clipped points: the single-point
// force stays conservative (a box resting on a face: rotational stiffness K h^2, static
// penetration m g / K). Using the SAT depth at the weighted point instead is not conservative and
// makes a resting box flutter (found with the multibody solver, see contact_multibody_test.cpp).
// For an edge-edge axis the point is the midpoint of the closest points of the two supporting
// edges and the penalty depth is the SAT depth.
#pragma once

#include "physics/contact/contact_obb.h"

namespace hudsim::physics::contact {

struct BoxContact {
  bool overlap = false;
  int axis = -1;          // 0..2 face of A, 3..5 face of B, 6 + 3 i + j edge A_i x B_j
  double depth = 0.0;     // overlap >= 0 along n; if separated: minus the largest gap over the axes
  Vec3 n = Vec3::Zero();  // unit contact normal, from A towards B (moving B by depth n separates them)
  Vec3 p = Vec3::Zero();  // contact point, world (mid-way between the surfaces)
  double penalty_depth = 0.0;  // effective depth of the single collision point (see above), <= depth
};

// Overlap verdict only (returns at the first separating axis).
bool sat_overlap(const Obb& a, const Obb& b);

// Verdict, axis of minimum penetration, depth, normal and contact point.
BoxContact sat_collide(const Obb& a, const Obb& b);

}  // namespace hudsim::physics::contact
