// Oriented bounding boxes (the paper's "object-oriented bounding box", Sect. II-C, Fig. 3) and
// their fit to a mesh.
//
// Fit methods (ObbFit):
//  - kPca: axes = eigenvectors of the covariance of the mesh SURFACE (each triangle's exact
//    second moment, weighted by its area; Gottschalk, Lin & Manocha 1996, "OBBTree"). For planar
//    faces this is independent of the tessellation; for a point cloud without triangles the vertex
//    covariance is used. Extents = the tight bounds of the vertices along those axes.
//  - kMinVolume: candidates are the PCA frame and, for every distinct face normal, the frame whose
//    third axis is that normal and whose first two axes are the minimal-area rectangle of the
//    vertices projected onto the face plane (rotating calipers on the 2-D hull); the smallest box
//    is then refined by a local pattern search over small rotations about its axes (step 2 deg
//    down to 1e-4 deg) accepting only volume decreases. Exact for boxes and prisms (a face of the
//    optimal box is flush with a mesh face), never worse than PCA.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <span>

namespace hudsim::physics::contact {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// A box: centre p, rotation R (columns = box axes, box frame to the frame it is expressed in),
// half extents h (along the columns of R).
struct Obb {
  Vec3 p = Vec3::Zero();
  Mat3 R = Mat3::Identity();
  Vec3 h = Vec3::Constant(0.5);

  double volume() const { return 8.0 * h.x() * h.y() * h.z(); }
  // Corner k (bit i of k selects the sign along axis i).
  Vec3 corner(int k) const {
    return p + R * Vec3((k & 1) ? h.x() : -h.x(), (k & 2) ? h.y() : -h.y(), (k & 4) ? h.z() : -h.z());
  }
  // Half extents of the axis-aligned box that bounds this box.
  Vec3 aabb_half() const { return R.cwiseAbs() * h; }
  bool contains(const Vec3& q, double tol = 0.0) const {
    const Vec3 l = R.transpose() * (q - p);
    return (l.cwiseAbs() - h).maxCoeff() <= tol;
  }
};

// The box expressed in frame W given the pose (p_WB, R_WB) of the frame B it is expressed in.
inline Obb transform(const Obb& b_B, const Vec3& p_WB, const Mat3& R_WB) {
  return Obb{p_WB + R_WB * b_B.p, R_WB * b_B.R, b_B.h};
}

enum class ObbFit { kPca, kMinVolume };

// Fits a box to the points (and optional triangles, indices into points). Throws
// std::invalid_argument if there are no points or any point is not finite.
Obb fit_obb(std::span<const Vec3> points, std::span<const std::array<int, 3>> triangles, ObbFit method);

// The tight box of the points along the axes R (columns, right-handed).
Obb bound_along(std::span<const Vec3> points, const Mat3& R);

}  // namespace hudsim::physics::contact
