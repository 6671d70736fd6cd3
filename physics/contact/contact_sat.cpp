#include "physics/contact/contact_sat.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace hudsim::physics::contact {
namespace {

constexpr double kParallel2 = 1e-12;  // |E_i x F_j|^2 below which an edge pair counts as parallel

// Axes in A's frame: R = R_A^T R_B (column j = F_j), t = R_A^T (p_B - p_A).
struct Relative {
  Mat3 R;
  Mat3 absR;
  Vec3 t;
};

Relative relative(const Obb& a, const Obb& b) {
  Relative r;
  r.R = a.R.transpose() * b.R;
  r.absR = r.R.cwiseAbs();
  r.t = a.R.transpose() * (b.p - a.p);
  return r;
}

// Edge axis E_i x F_j (A frame), its squared length, and the projected radii and distance.
struct EdgeAxis {
  Vec3 L;
  double len2, rA, rB, dist;
};

EdgeAxis edge_axis(const Obb& a, const Obb& b, const Relative& r, int i, int j) {
  const int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
  EdgeAxis e;
  e.L = Vec3::Unit(i).cross(r.R.col(j));
  e.len2 = e.L.squaredNorm();
  // |L . E_k| for k != i: components of e_i x F_j; |L . F_k| = |e_i . (F_j x F_k)| = |R(i, third)|.
  e.rA = a.h[i1] * r.absR(i2, j) + a.h[i2] * r.absR(i1, j);
  e.rB = b.h[j1] * r.absR(i, j2) + b.h[j2] * r.absR(i, j1);
  e.dist = r.t.dot(e.L);
  return e;
}

// Sutherland-Hodgman clip of a polygon (<= 8 vertices) to {x : s (axis . x) <= limit}.
int clip(const Vec3* in, int n_in, const Vec3& axis, double limit, Vec3* out) {
  int n_out = 0;
  for (int k = 0; k < n_in; ++k) {
    const Vec3& p = in[k];
    const Vec3& q = in[(k + 1) % n_in];
    const double dp = axis.dot(p) - limit, dq = axis.dot(q) - limit;
    if (dp <= 0.0) out[n_out++] = p;
    if ((dp < 0.0 && dq > 0.0) || (dp > 0.0 && dq < 0.0)) out[n_out++] = p + (q - p) * (dp / (dp - dq));
  }
  return n_out;
}

// Contact point for a face axis: reference box ref with face normal n_ref (pointing at inc).
Vec3 face_contact_point(const Obb& ref, int face_axis, const Vec3& n_ref, const Obb& inc, double depth,
                        double& penalty_depth) {
  // Incident face: the face of inc whose outward normal is most anti-parallel to n_ref.
  int k = 0;
  double best = -1.0;
  for (int m = 0; m < 3; ++m) {
    const double c = std::abs(inc.R.col(m).dot(n_ref));
    if (c > best) best = c, k = m;
  }
  const double s = inc.R.col(k).dot(n_ref) > 0.0 ? -1.0 : 1.0;
  const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
  const Vec3 c_inc = inc.p + s * inc.h[k] * inc.R.col(k);
  const Vec3 u = inc.h[k1] * inc.R.col(k1), v = inc.h[k2] * inc.R.col(k2);
  Vec3 buf_a[8] = {c_inc + u + v, c_inc - u + v, c_inc - u - v, c_inc + u - v};
  Vec3 buf_b[8];
  int n = 4;
  Vec3* poly = buf_a;
  Vec3* tmp = buf_b;
  for (int m = 1; m <= 2 && n > 0; ++m) {
    const Vec3 ax = ref.R.col((face_axis + m) % 3);
    const double c = ax.dot(ref.p), h = ref.h[(face_axis + m) % 3];
    n = clip(poly, n, ax, c + h, tmp);
    std::swap(poly, tmp);
    n = clip(poly, n, -ax, -(c - h), tmp);
    std::swap(poly, tmp);
  }
  const double face_offset = n_ref.dot(ref.p) + ref.h[face_axis];  // plane n_ref . x = offset
  Vec3 sum = Vec3::Zero();
  double wsum = 0.0;
  for (int m = 0; m < n; ++m) {
    const double d = face_offset - n_ref.dot(poly[m]);
    if (d > 0.0) {
      sum += d * (poly[m] + 0.5 * d * n_ref);
      wsum += d;
    }
  }
  penalty_depth = n > 0 ? wsum / n : 0.0;
  if (wsum > 0.0) return sum / wsum;
  // Touching (depth 0) or no clipped point behind the face by rounding: the centroid of the
  // clipped polygon, or, if clipping left nothing, inc's centre projected onto the reference face.
  if (n > 0) {
    Vec3 mean = Vec3::Zero();
    for (int m = 0; m < n; ++m) mean += poly[m];
    return mean / n + 0.5 * depth * n_ref;
  }
  Vec3 l = ref.R.transpose() * (inc.p - ref.p);
  l = l.cwiseMax(-ref.h).cwiseMin(ref.h);
  l[face_axis] = (n_ref.dot(ref.R.col(face_axis)) > 0.0 ? 1.0 : -1.0) * (ref.h[face_axis] - 0.5 * depth);
  return ref.p + ref.R * l;
}

Vec3 edge_contact_point(const Obb& a, int i, const Obb& b, int j, const Vec3& n) {
  Vec3 pa = a.p, pb = b.p;
  for (int k = 0; k < 3; ++k) {
    if (k != i) pa += (a.R.col(k).dot(n) > 0.0 ? 1.0 : -1.0) * a.h[k] * a.R.col(k);
    if (k != j) pb -= (b.R.col(k).dot(n) > 0.0 ? 1.0 : -1.0) * b.h[k] * b.R.col(k);
  }
  const Vec3 da = a.R.col(i), db = b.R.col(j), r = pa - pb;
  const double bb = da.dot(db), c = da.dot(r), f = db.dot(r);
  const double denom = std::max(1.0 - bb * bb, 1e-300);
  double s = std::clamp((bb * f - c) / denom, -a.h[i], a.h[i]);
  const double t = std::clamp(bb * s + f, -b.h[j], b.h[j]);
  s = std::clamp(bb * t - c, -a.h[i], a.h[i]);
  return 0.5 * ((pa + s * da) + (pb + t * db));
}

}  // namespace

bool sat_overlap(const Obb& a, const Obb& b) {
  const Relative r = relative(a, b);
  for (int i = 0; i < 3; ++i)
    if (std::abs(r.t[i]) > a.h[i] + b.h.dot(r.absR.row(i))) return false;
  for (int j = 0; j < 3; ++j)
    if (std::abs(r.t.dot(r.R.col(j))) > a.h.dot(r.absR.col(j)) + b.h[j]) return false;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const EdgeAxis e = edge_axis(a, b, r, i, j);
      if (e.len2 >= kParallel2 && std::abs(e.dist) > e.rA + e.rB) return false;
    }
  return true;
}

BoxContact sat_collide(const Obb& a, const Obb& b) {
  const Relative r = relative(a, b);
  BoxContact c;
  double best = std::numeric_limits<double>::infinity();
  Vec3 n_A = Vec3::UnitX();  // normal in A's frame
  // Face axes of A: L = E_i.
  for (int i = 0; i < 3; ++i) {
    const double o = a.h[i] + b.h.dot(r.absR.row(i)) - std::abs(r.t[i]);
    if (o < best) best = o, c.axis = i, n_A = (r.t[i] >= 0.0 ? 1.0 : -1.0) * Vec3::Unit(i);
  }
  // Face axes of B: L = F_j.
  for (int j = 0; j < 3; ++j) {
    const double dist = r.t.dot(r.R.col(j));
    const double o = a.h.dot(r.absR.col(j)) + b.h[j] - std::abs(dist);
    if (o < best) best = o, c.axis = 3 + j, n_A = (dist >= 0.0 ? 1.0 : -1.0) * r.R.col(j);
  }
  // Edge-edge axes. An edge axis along a face normal (perpendicular edges of aligned boxes) is that
  // face axis and is skipped; otherwise it must be smaller than the best face axis by more than
  // rounding (1e-9 relative, 1e-12 of the boxes' size absolute): at a tie between a face and an edge
  // axis the face axis gives the contact point, rounding must not hand it to an edge far away.
  const double face_best = best;
  const double tie = 1e-9 * std::abs(face_best) + 1e-12 * (a.h.sum() + b.h.sum());
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const EdgeAxis e = edge_axis(a, b, r, i, j);
      if (e.len2 < kParallel2) continue;
      const double len = std::sqrt(e.len2);
      const Vec3 u = e.L / len;  // A frame
      if (u.cwiseAbs().maxCoeff() > 1.0 - 1e-12 || (r.R.transpose() * u).cwiseAbs().maxCoeff() > 1.0 - 1e-12) continue;
      const double o = (e.rA + e.rB - std::abs(e.dist)) / len;
      if (o < best && o < face_best - tie) best = o, c.axis = 6 + 3 * i + j, n_A = (e.dist >= 0.0 ? 1.0 : -1.0) * u;
    }
  c.depth = best;
  c.n = a.R * n_A;
  c.overlap = best >= 0.0;
  if (!c.overlap) return c;
  if (c.axis < 3) {
    c.p = face_contact_point(a, c.axis, c.n, b, best, c.penalty_depth);
  } else if (c.axis < 6) {
    c.p = face_contact_point(b, c.axis - 3, -c.n, a, best, c.penalty_depth);
  } else {
    const int i = (c.axis - 6) / 3, j = (c.axis - 6) % 3;
    c.p = edge_contact_point(a, i, b, j, c.n);
    c.penalty_depth = best;
  }
  return c;
}

}  // namespace hudsim::physics::contact
