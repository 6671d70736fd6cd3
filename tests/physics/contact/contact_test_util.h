// Helpers shared by the contact tests: random boxes and an exact brute-force overlap reference.
#pragma once

#include "physics/contact/contact_obb.h"

#include <Eigen/Geometry>
#include <random>

namespace hudsim::physics::contact::testing {

inline Mat3 random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::Quaterniond q(g(rng), g(rng), g(rng), g(rng));
  q.normalize();
  return q.toRotationMatrix();
}

// Exact segment-box intersection (Liang-Barsky clipping in the box frame).
inline bool segment_hits_box(const Vec3& p0_W, const Vec3& p1_W, const Obb& b) {
  const Vec3 q0 = b.R.transpose() * (p0_W - b.p), q1 = b.R.transpose() * (p1_W - b.p);
  const Vec3 d = q1 - q0;
  double t0 = 0.0, t1 = 1.0;
  for (int k = 0; k < 3; ++k) {
    if (d[k] == 0.0) {
      if (std::abs(q0[k]) > b.h[k]) return false;
      continue;
    }
    double ta = (-b.h[k] - q0[k]) / d[k], tb = (b.h[k] - q0[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

// Two convex boxes intersect iff an edge of one meets the other box: containment puts a whole
// edge inside, and otherwise the boundaries cross, where an edge of one passes through a face of
// the other. 24 exact segment-box clips, no separating axes.
inline bool reference_overlap(const Obb& a, const Obb& b) {
  for (const Obb* x : {&a, &b}) {
    const Obb& other = (x == &a) ? b : a;
    for (int k = 0; k < 8; ++k)
      for (int axis = 0; axis < 3; ++axis)
        if ((k & (1 << axis)) == 0 && segment_hits_box(x->corner(k), x->corner(k | (1 << axis)), other)) return true;
  }
  return false;
}

// Overlap of the projections on an arbitrary unit direction L (negative = a gap).
inline double projected_overlap(const Obb& a, const Obb& b, const Vec3& L) {
  const double ra = (a.R.transpose() * L).cwiseAbs().dot(a.h);
  const double rb = (b.R.transpose() * L).cwiseAbs().dot(b.h);
  return ra + rb - std::abs((b.p - a.p).dot(L));
}

}  // namespace hudsim::physics::contact::testing

namespace hudsim::physics::contact::testing {

// Triangle mesh of a box's surface, each face split into an n x n grid at uneven (random)
// positions, outward winding. n = 1: the plain 8-vertex, 12-triangle box.
struct TriMesh {
  std::vector<Vec3> v;
  std::vector<std::array<int, 3>> t;
};

inline TriMesh box_mesh(const Obb& box, int n = 1, std::uint64_t seed = 1) {
  TriMesh m;
  if (n == 1) {
    for (int k = 0; k < 8; ++k) m.v.push_back(box.corner(k));
    for (int axis = 0; axis < 3; ++axis)
      for (int side = 0; side < 2; ++side) {
        const int u = 1 << ((axis + 1) % 3), w = 1 << ((axis + 2) % 3), base = side ? (1 << axis) : 0;
        const int q[4] = {base, base | u, base | u | w, base | w};
        for (const auto& tri : {std::array<int, 3>{q[0], q[1], q[2]}, std::array<int, 3>{q[0], q[2], q[3]}}) m.t.push_back(tri);
      }
  } else {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> cut(0.05, 0.95);
    for (int axis = 0; axis < 3; ++axis)
      for (int side = 0; side < 2; ++side) {
        const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
        std::vector<double> s1{-1.0, 1.0}, s2{-1.0, 1.0};
        for (int i = 1; i < n; ++i) s1.push_back(2.0 * cut(rng) - 1.0), s2.push_back(2.0 * cut(rng) - 1.0);
        std::sort(s1.begin(), s1.end());
        std::sort(s2.begin(), s2.end());
        const int base = static_cast<int>(m.v.size());
        for (double y : s2)
          for (double x : s1) {
            Vec3 l = Vec3::Zero();
            l[axis] = side ? box.h[axis] : -box.h[axis];
            l[a1] = x * box.h[a1];
            l[a2] = y * box.h[a2];
            m.v.push_back(box.p + box.R * l);
          }
        const int stride = n + 1;
        for (int j = 0; j < n; ++j)
          for (int i = 0; i < n; ++i) {
            const int c = base + j * stride + i;
            m.t.push_back({c, c + 1, c + stride + 1});
            m.t.push_back({c, c + stride + 1, c + stride});
          }
      }
  }
  for (auto& tri : m.t) {  // outward winding
    const Vec3 nrm = (m.v[tri[1]] - m.v[tri[0]]).cross(m.v[tri[2]] - m.v[tri[0]]);
    if (nrm.dot((m.v[tri[0]] + m.v[tri[1]] + m.v[tri[2]]) / 3.0 - box.p) < 0.0) std::swap(tri[1], tri[2]);
  }
  return m;
}

// For every column of R_fit a column of R_true with |dot| >= 1 - tol (same axes up to order/sign).
inline bool same_axes(const Mat3& R_fit, const Mat3& R_true, double tol) {
  for (int i = 0; i < 3; ++i) {
    double best = 0.0;
    for (int j = 0; j < 3; ++j) best = std::max(best, std::abs(R_fit.col(i).dot(R_true.col(j))));
    if (best < 1.0 - tol) return false;
  }
  return true;
}

}  // namespace hudsim::physics::contact::testing
