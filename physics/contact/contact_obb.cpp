#include "physics/contact/contact_obb.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace hudsim::physics::contact {
namespace {

using Vec2 = Eigen::Vector2d;

Mat3 right_handed(Mat3 R) {
  if (R.determinant() < 0.0) R.col(2) = -R.col(2);
  return R;
}

// Principal axes of the area-weighted surface covariance (or of the vertices without triangles).
Mat3 principal_axes(std::span<const Vec3> points, std::span<const std::array<int, 3>> triangles) {
  Mat3 second = Mat3::Zero();
  Vec3 first = Vec3::Zero();
  double weight = 0.0;
  for (const auto& t : triangles) {
    const Vec3& a = points[static_cast<std::size_t>(t[0])];
    const Vec3& b = points[static_cast<std::size_t>(t[1])];
    const Vec3& c = points[static_cast<std::size_t>(t[2])];
    const double area = 0.5 * (b - a).cross(c - a).norm();
    if (!(area > 0.0)) continue;
    const Vec3 sum = a + b + c;
    // E[x x^T] over a uniform triangle = (a a^T + b b^T + c c^T + sum sum^T) / 12.
    second += area / 12.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + sum * sum.transpose());
    first += area / 3.0 * sum;
    weight += area;
  }
  if (!(weight > 0.0)) {  // a point cloud (or only degenerate triangles): vertex covariance
    second.setZero();
    first.setZero();
    for (const Vec3& p : points) {
      second += p * p.transpose();
      first += p;
    }
    weight = static_cast<double>(points.size());
  }
  const Vec3 mean = first / weight;
  const Mat3 covariance = second / weight - mean * mean.transpose();
  Eigen::SelfAdjointEigenSolver<Mat3> eig(covariance);
  return right_handed(eig.eigenvectors());
}

double cross2(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// Andrew's monotone chain; returns the hull counter-clockwise without repeated first point.
std::vector<Vec2> hull2(std::vector<Vec2> p) {
  std::sort(p.begin(), p.end(), [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  if (p.size() < 3) return p;
  std::vector<Vec2> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross2(h[k - 2], h[k - 1], p[i]) <= 0.0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross2(h[k - 2], h[k - 1], p[i - 1]) <= 0.0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

// Frame with third axis n whose first two axes span the minimal-area rectangle of the projection.
Mat3 face_flush_frame(std::span<const Vec3> points, const Vec3& n) {
  const Vec3 u0 = n.unitOrthogonal();
  const Vec3 v0 = n.cross(u0);
  std::vector<Vec2> proj;
  proj.reserve(points.size());
  for (const Vec3& p : points) proj.emplace_back(p.dot(u0), p.dot(v0));
  const std::vector<Vec2> h = hull2(std::move(proj));
  double best_area = std::numeric_limits<double>::infinity();
  Vec2 best_dir(1.0, 0.0);
  for (std::size_t i = 0; i < h.size(); ++i) {
    Vec2 e = h[(i + 1) % h.size()] - h[i];
    const double len = e.norm();
    if (!(len > 0.0)) continue;
    e /= len;
    const Vec2 f(-e.y(), e.x());
    double emin = std::numeric_limits<double>::infinity(), emax = -emin, fmin = emin, fmax = -emin;
    for (const Vec2& q : h) {
      emin = std::min(emin, q.dot(e));
      emax = std::max(emax, q.dot(e));
      fmin = std::min(fmin, q.dot(f));
      fmax = std::max(fmax, q.dot(f));
    }
    const double area = (emax - emin) * (fmax - fmin);
    if (area < best_area) {
      best_area = area;
      best_dir = e;
    }
  }
  Mat3 R;
  R.col(0) = best_dir.x() * u0 + best_dir.y() * v0;
  R.col(1) = n.cross(R.col(0));
  R.col(2) = n;
  return R;
}

std::vector<Vec3> distinct_face_normals(std::span<const Vec3> points, std::span<const std::array<int, 3>> triangles) {
  std::vector<Vec3> normals;
  normals.reserve(triangles.size());
  for (const auto& t : triangles) {
    const Vec3& a = points[static_cast<std::size_t>(t[0])];
    Vec3 n = (points[static_cast<std::size_t>(t[1])] - a).cross(points[static_cast<std::size_t>(t[2])] - a);
    const double len = n.norm();
    if (!(len > 0.0)) continue;
    n /= len;
    // Canonical sign: n and -n give the same box.
    const int i = n.cwiseAbs().maxCoeff() == std::abs(n.x()) ? 0 : (n.cwiseAbs().maxCoeff() == std::abs(n.y()) ? 1 : 2);
    if (n[i] < 0.0) n = -n;
    normals.push_back(n);
  }
  std::sort(normals.begin(), normals.end(), [](const Vec3& a, const Vec3& b) {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  });
  std::vector<Vec3> out;
  for (const Vec3& n : normals) {
    bool dup = false;
    // Near-duplicates are adjacent after the sort in nearly all cases; a short look-back suffices.
    for (std::size_t k = out.size(), m = 0; k > 0 && m < 8; --k, ++m)
      if (out[k - 1].dot(n) > 1.0 - 1e-10) dup = true;
    if (!dup) out.push_back(n);
  }
  constexpr std::size_t kMaxCandidates = 512;
  if (out.size() > kMaxCandidates) {  // deterministic stride sample
    std::vector<Vec3> sampled;
    for (std::size_t i = 0; i < kMaxCandidates; ++i) sampled.push_back(out[i * out.size() / kMaxCandidates]);
    out = std::move(sampled);
  }
  return out;
}

Mat3 rotation_about(int axis, double angle) {
  return Eigen::AngleAxisd(angle, Vec3::Unit(axis)).toRotationMatrix();
}

}  // namespace

Obb bound_along(std::span<const Vec3> points, const Mat3& R) {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = -lo;
  for (const Vec3& p : points) {
    const Vec3 l = R.transpose() * p;
    lo = lo.cwiseMin(l);
    hi = hi.cwiseMax(l);
  }
  return Obb{R * (0.5 * (lo + hi)), R, 0.5 * (hi - lo)};
}

Obb fit_obb(std::span<const Vec3> points, std::span<const std::array<int, 3>> triangles, ObbFit method) {
  if (points.empty()) throw std::invalid_argument("fit_obb: no points");
  for (const Vec3& p : points)
    if (!p.allFinite()) throw std::invalid_argument("fit_obb: a point is not finite");
  for (const auto& t : triangles)
    for (int i : t)
      if (i < 0 || static_cast<std::size_t>(i) >= points.size()) throw std::invalid_argument("fit_obb: triangle index out of range");

  Obb best = bound_along(points, principal_axes(points, triangles));
  if (method == ObbFit::kPca) return best;

  for (const Vec3& n : distinct_face_normals(points, triangles)) {
    const Obb b = bound_along(points, right_handed(face_flush_frame(points, n)));
    if (b.volume() < best.volume()) best = b;
  }
  // Local minimal-volume search over rotations about the box's own axes.
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  for (double step = 2.0 * kDeg; step >= 1e-4 * kDeg; step *= 0.25) {
    for (int iter = 0; iter < 100; ++iter) {
      bool improved = false;
      for (int axis = 0; axis < 3; ++axis) {
        for (double s : {step, -step}) {
          const Obb b = bound_along(points, best.R * rotation_about(axis, s));
          if (b.volume() < best.volume() * (1.0 - 1e-12)) {
            best = b;
            improved = true;
          }
        }
      }
      if (!improved) break;
    }
  }
  return best;
}

}  // namespace hudsim::physics::contact
