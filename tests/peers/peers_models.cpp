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
  Eigen::Vector3d p_WJ(kChainJoint1, 0.0, 0.0), v_WJ = zero;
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

double lagrangian_reference_crank_deg_1s() {
  // Coordinates y = (t1, t2, t3, w1, w2, w3): absolute angles of crank, coupler, rocker and their rates.
  // T = 1/2 M11 w1^2 + c cos(t1 - t2) w1 w2 + 1/2 M22 w2^2 + 1/2 M33 w3^2 with the crank and rocker
  // pinned at their ends and the coupler's centre at B + L2/2 e2; closure Phi = B + L2 e2 - D - L3 e3.
  using Vec6 = Eigen::Matrix<double, 6, 1>;
  const double m = kRodMass, g = kGravity, L1 = kCrank, L2 = kCoupler, L3 = kRocker;
  const double M11 = m * L1 * L1 / 3 + m * L1 * L1, M22 = m * L2 * L2 / 3, M33 = m * L3 * L3 / 3;
  const double c = m * L1 * L2 / 2;
  const double baumgarte = 100.0;  // 1/s; keeps round-off from drifting off the constraint
  auto rates = [&](const Vec6& y) {
    const double s1 = std::sin(y[0]), c1 = std::cos(y[0]), s2 = std::sin(y[1]), c2 = std::cos(y[1]);
    const double s3 = std::sin(y[2]), c3 = std::cos(y[2]), sd = std::sin(y[0] - y[1]), cd = std::cos(y[0] - y[1]);
    Eigen::Matrix<double, 5, 5> A = Eigen::Matrix<double, 5, 5>::Zero();
    A(0, 0) = M11, A(0, 1) = A(1, 0) = c * cd, A(1, 1) = M22, A(2, 2) = M33;
    Eigen::Matrix<double, 2, 3> Phi_q;
    Phi_q << -L1 * s1, -L2 * s2, L3 * s3, L1 * c1, L2 * c2, -L3 * c3;
    A.block<2, 3>(3, 0) = Phi_q;
    A.block<3, 2>(0, 3) = Phi_q.transpose();
    const Eigen::Vector2d phi(L1 * c1 + L2 * c2 - kGround - L3 * c3, L1 * s1 + L2 * s2 - L3 * s3);
    const Eigen::Vector2d phi_dot = Phi_q * y.tail<3>();
    const double w1 = y[3], w2 = y[4], w3 = y[5];
    Eigen::Matrix<double, 5, 1> b;
    b << -m * g * 1.5 * L1 * c1 - c * sd * w2 * w2, -m * g * 0.5 * L2 * c2 + c * sd * w1 * w1, -m * g * 0.5 * L3 * c3,
        L1 * c1 * w1 * w1 + L2 * c2 * w2 * w2 - L3 * c3 * w3 * w3 - 2 * baumgarte * phi_dot[0] -
            baumgarte * baumgarte * phi[0],
        L1 * s1 * w1 * w1 + L2 * s2 * w2 * w2 - L3 * s3 * w3 * w3 - 2 * baumgarte * phi_dot[1] -
            baumgarte * baumgarte * phi[1];
    const Eigen::Matrix<double, 5, 1> x = A.partialPivLu().solve(b);
    Vec6 r;
    r << w1, w2, w3, x[0], x[1], x[2];
    return r;
  };
  const FourBarPose pose = four_bar_initial_pose();
  Vec6 y;
  y << pose.crank, pose.coupler, pose.rocker, 0, 0, 0;
  const int n = 100000;
  const double h = 1.0 / n;
  for (int i = 0; i < n; ++i) {
    const Vec6 k1 = rates(y), k2 = rates(y + 0.5 * h * k1), k3 = rates(y + 0.5 * h * k2), k4 = rates(y + h * k3);
    y += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return y[0] * 180.0 / 3.14159265358979323846;
}

}  // namespace hudsim::peers
