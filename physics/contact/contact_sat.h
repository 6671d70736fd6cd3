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
// the side planes of the reference face (Sutherland-Hodgman); the contact point is the
// penetration-weighted mean of the clipped points that lie behind the reference face, each moved
// half its penetration toward the reference face (mid-way between the surfaces). For an edge-edge
// axis it is the midpoint of the closest points of the two supporting edges.
#pragma once

#include "physics/contact/contact_obb.h"

namespace hudsim::physics::contact {

struct BoxContact {
  bool overlap = false;
  int axis = -1;          // 0..2 face of A, 3..5 face of B, 6 + 3 i + j edge A_i x B_j
  double depth = 0.0;     // overlap >= 0 along n; if separated: minus the largest gap over the axes
  Vec3 n = Vec3::Zero();  // unit contact normal, from A towards B (moving B by depth n separates them)
  Vec3 p = Vec3::Zero();  // contact point, world (mid-way between the surfaces)
};

// Overlap verdict only (returns at the first separating axis).
bool sat_overlap(const Obb& a, const Obb& b);

// Verdict, axis of minimum penetration, depth, normal and contact point.
BoxContact sat_collide(const Obb& a, const Obb& b);

}  // namespace hudsim::physics::contact
