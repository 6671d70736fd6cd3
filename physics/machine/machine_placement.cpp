#include "physics/machine/machine_placement.h"

#include <cmath>

#include <Eigen/Geometry>

namespace hudsim::physics {

namespace {
constexpr double kHalfLength = 1.5;  // m, the fit's arms along x (about half a tractor's wheelbase)
constexpr double kHalfWidth = 1.0;   // m, along y (about half its track)

struct Plane {
  double h = 0.0, gx = 0.0, gy = 0.0;  // height at the point and gradient
};

// Least-squares plane on the cross: the centre and the four arms.
Plane fit_plane(const vehicle::Terrain& t, double x, double y) {
  const double hc = t.height(x, y);
  const double hxp = t.height(x + kHalfLength, y), hxm = t.height(x - kHalfLength, y);
  const double hyp = t.height(x, y + kHalfWidth), hym = t.height(x, y - kHalfWidth);
  return {(hc + hxp + hxm + hyp + hym) / 5.0, (hxp - hxm) / (2.0 * kHalfLength), (hyp - hym) / (2.0 * kHalfWidth)};
}
}  // namespace

bool place_machine(const Model& m, State& s, const dsl::StartDesc& start, const vehicle::Terrain& terrain) {
  const Plane plane = fit_plane(terrain, start.x, start.y);
  const bool moved = start.x != 0.0 || start.y != 0.0 || start.heading != 0.0;
  if (!moved && plane.h == 0.0 && plane.gx == 0.0 && plane.gy == 0.0) return false;
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(start.heading, Vec3::UnitZ()));
  const Eigen::Quaterniond tilt =
      Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), Vec3(-plane.gx, -plane.gy, 1.0).normalized());
  const Eigen::Quaterniond r = tilt * turn;
  bool any = false;
  for (const Joint& j : m.joints) {
    if (j.type != JointType::kFloating || j.parent != 0) continue;
    double* q = s.q.data() + j.q_start;  // x, y, z, e0, e1, e2, e3
    const Vec3 p = Vec3(start.x, start.y, plane.h) + r * Vec3(q[0], q[1], q[2]);
    const Eigen::Quaterniond e = (r * Eigen::Quaterniond(q[3], q[4], q[5], q[6])).normalized();
    q[0] = p.x(), q[1] = p.y(), q[2] = p.z();
    q[3] = e.w(), q[4] = e.x(), q[5] = e.y(), q[6] = e.z();
    any = true;
  }
  return any;
}

}  // namespace hudsim::physics
