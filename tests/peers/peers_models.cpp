// The shared data of the two peer-benchmark models (see peers.h).
#include "peers.h"

#include <cmath>

namespace hudsim::peers {

const char* model_name(ModelKind kind) {
  return kind == ModelKind::four_bar ? "four-bar" : "13-body chain";
}

FourBarPose four_bar_initial_pose() {
  FourBarPose pose{};
  pose.crank = kCrankAngle0;
  pose.p_WB = {kCrank * std::cos(pose.crank), kCrank * std::sin(pose.crank), 0.0};
  const Eigen::Vector3d p_WD(kGround, 0.0, 0.0);
  // C is the intersection of the circle |C - B| = coupler and the circle |C - D| = rocker; take the
  // solution above the line B -> D.
  const Eigen::Vector3d d_BD = p_WD - pose.p_WB;
  const double l = d_BD.norm();
  const double a = (kCoupler * kCoupler - kRocker * kRocker + l * l) / (2.0 * l);
  const double h = std::sqrt(kCoupler * kCoupler - a * a);
  const Eigen::Vector3d e = d_BD / l;
  const Eigen::Vector3d n(-e.y(), e.x(), 0.0);  // e rotated +90 deg about z
  const Eigen::Vector3d c1 = pose.p_WB + a * e + h * n, c2 = pose.p_WB + a * e - h * n;
  pose.p_WC = c1.y() > c2.y() ? c1 : c2;
  pose.coupler = std::atan2(pose.p_WC.y() - pose.p_WB.y(), pose.p_WC.x() - pose.p_WB.x());
  pose.rocker = std::atan2(pose.p_WC.y() - p_WD.y(), pose.p_WC.x() - p_WD.x());
  return pose;
}

namespace {
Eigen::Matrix3d rot_z(double angle) {
  return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}
BodySample rod_sample(double length, const Eigen::Vector3d& p_WJ, const Eigen::Vector3d& v_WJ, double angle,
                      double rate) {
  BodySample rod;
  rod.mass = kRodMass;
  rod.I_Bcm_B = rod_inertia(length);
  rod.R_WB = rot_z(angle);
  const Eigen::Vector3d p_JBcm_W = rod.R_WB * Eigen::Vector3d(0.5 * length, 0.0, 0.0);
  rod.p_WBcm = p_WJ + p_JBcm_W;
  rod.w_WB = Eigen::Vector3d(0.0, 0.0, rate);
  rod.v_WBcm = v_WJ + rod.w_WB.cross(p_JBcm_W);
  return rod;
}
}  // namespace

std::vector<BodySample> initial_bodies(ModelKind kind) {
  std::vector<BodySample> bodies;
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  if (kind == ModelKind::four_bar) {
    const FourBarPose pose = four_bar_initial_pose();
    bodies.push_back(rod_sample(kCrank, zero, zero, pose.crank, 0.0));
    bodies.push_back(rod_sample(kCoupler, pose.p_WB, zero, pose.coupler, 0.0));
    bodies.push_back(rod_sample(kRocker, Eigen::Vector3d(kGround, 0, 0), zero, pose.rocker, 0.0));
    return bodies;
  }
  BodySample base;
  base.mass = kBaseMass;
  base.I_Bcm_B = base_inertia();
  bodies.push_back(base);
  Eigen::Vector3d p_WJ = zero, v_WJ = zero;
  double angle = 0.0, rate = 0.0;
  for (int k = 0; k < kChainRods; ++k) {
    angle += kChainQ0;
    rate += kChainQd0;
    bodies.push_back(rod_sample(kChainRod, p_WJ, v_WJ, angle, rate));
    const Eigen::Vector3d p_JK_W = rot_z(angle) * Eigen::Vector3d(kChainRod, 0.0, 0.0);
    v_WJ += Eigen::Vector3d(0.0, 0.0, rate).cross(p_JK_W);
    p_WJ += p_JK_W;
  }
  return bodies;
}

double energy_of(const std::vector<BodySample>& bodies) {
  double energy = 0.0;
  for (const BodySample& b : bodies) {
    const Eigen::Vector3d w_B = b.R_WB.transpose() * b.w_WB;
    energy += 0.5 * b.mass * b.v_WBcm.squaredNorm() + 0.5 * w_B.dot(b.I_Bcm_B.cwiseProduct(w_B)) +
              b.mass * kGravity * b.p_WBcm.y();
  }
  return energy;
}

}  // namespace hudsim::peers
