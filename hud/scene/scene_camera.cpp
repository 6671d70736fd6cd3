#include "hud/scene/scene_camera.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace hudsim::scene {

std::optional<CameraKind> parse_camera(std::string_view name) {
  if (name == "cabin") return CameraKind::kCabin;
  if (name == "chase") return CameraKind::kChase;
  if (name == "top") return CameraKind::kTop;
  return std::nullopt;
}

const char* camera_name(CameraKind kind) {
  switch (kind) {
    case CameraKind::kCabin: return "cabin";
    case CameraKind::kChase: return "chase";
    case CameraKind::kTop: return "top";
  }
  return "?";
}

namespace {

Eigen::Vector3d position_of(const BodyPose& p) { return {p.p[0], p.p[1], p.p[2]}; }
Eigen::Matrix3d rotation_of(const BodyPose& p) {
  return Eigen::Quaterniond(p.q[0], p.q[1], p.q[2], p.q[3]).normalized().toRotationMatrix();
}

// One step of a critically damped spring towards `goal` (time constant tau): smooth in position and
// velocity, no overshoot, frame-rate independent.
void follow(Eigen::Vector3d& x, Eigen::Vector3d& rate, const Eigen::Vector3d& goal, double tau, double dt) {
  const double w = 2.0 / tau, k = w * dt;
  const double e = 1.0 / (1.0 + k + 0.48 * k * k + 0.235 * k * k * k);
  const Eigen::Vector3d change = x - goal;
  const Eigen::Vector3d temp = (rate + w * change) * dt;
  rate = (rate - w * temp) * e;
  x = goal + (change + temp) * e;
}

}  // namespace

void SceneCamera::set_map_area(double x0, double y0, double x1, double y1) {
  map_[0] = std::min(x0, x1), map_[1] = std::min(y0, y1), map_[2] = std::max(x0, x1), map_[3] = std::max(y0, y1);
}

void SceneCamera::update(const SceneDesc& desc, const SceneFrame& frame, double dt) {
  auto pose = [&](int body) -> const BodyPose* {
    return body >= 0 && static_cast<std::size_t>(body) < frame.poses.size() ? &frame.poses[static_cast<std::size_t>(body)]
                                                                           : nullptr;
  };
  switch (kind_) {
    case CameraKind::kCabin: {
      const BodyPose* cab = pose(desc.cabin_body >= 0 ? desc.cabin_body : desc.chassis_body);
      fov_y_ = 1.2;  // 69 deg: the roof's edge, the pillars and the bonnet in view
      near_ = 0.1;
      if (!cab) return;
      const Eigen::Matrix3d R = rotation_of(*cab);
      const Eigen::Vector3d eye_B(desc.eye_in_cabin[0], desc.eye_in_cabin[1], desc.eye_in_cabin[2]);
      eye_ = position_of(*cab) + R * eye_B;
      // Looking ahead and 7 degrees down: the bonnet and the ground before the bucket.
      const Eigen::Vector3d look_B(std::cos(0.12), 0.0, -std::sin(0.12));
      target_ = eye_ + R * look_B;
      up_ = R.col(2);
      break;
    }
    case CameraKind::kChase: {
      const BodyPose* body = pose(desc.chassis_body);
      fov_y_ = 0.85;
      near_ = 0.3;
      if (!body) return;
      const Eigen::Matrix3d R = rotation_of(*body);
      // Heading only: the chase camera does not roll or pitch with the tractor.
      Eigen::Vector3d fwd(R(0, 0), R(1, 0), 0.0);
      if (fwd.norm() < 1e-6) fwd = Eigen::Vector3d::UnitX();
      fwd.normalize();
      const Eigen::Vector3d base = position_of(*body);
      const Eigen::Vector3d goal_target = base + 2.0 * fwd + Eigen::Vector3d(0, 0, 0.6);
      const Eigen::Vector3d left(-fwd.y(), fwd.x(), 0.0);
      const Eigen::Vector3d goal_eye = base - 8.5 * fwd + 3.0 * left + Eigen::Vector3d(0, 0, 4.8);
      if (!placed_ || dt <= 0.0) {
        eye_ = goal_eye, target_ = goal_target;
        eye_rate_.setZero(), target_rate_.setZero();
      } else {
        follow(eye_, eye_rate_, goal_eye, 0.6, dt);
        follow(target_, target_rate_, goal_target, 0.3, dt);
      }
      up_ = Eigen::Vector3d::UnitZ();
      break;
    }
    case CameraKind::kTop: {
      const double cx = 0.5 * (map_[0] + map_[2]), cy = 0.5 * (map_[1] + map_[3]);
      eye_ = {cx, cy, 80.0};
      target_ = {cx, cy, 0.0};
      up_ = Eigen::Vector3d::UnitY();
      near_ = 1.0;
      far_ = 200.0;
      break;
    }
  }
  placed_ = true;
}

Eigen::Matrix4d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const Eigen::Vector3d& up) {
  const Eigen::Vector3d f = (target - eye).normalized();
  Eigen::Vector3d s = f.cross(up);
  if (s.norm() < 1e-9) s = f.cross(Eigen::Vector3d::UnitX());
  s.normalize();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye), m(1, 3) = -u.dot(eye), m(2, 3) = f.dot(eye);
  return m;
}

Eigen::Matrix4f SceneCamera::view() const { return look_at(eye_, target_, up_).cast<float>(); }

Eigen::Matrix4f SceneCamera::projection(double aspect) const {
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  if (kind_ == CameraKind::kTop) {
    // Orthographic over the map rectangle with a margin, keeping the aspect.
    double w = (map_[2] - map_[0]) * 1.08, h = (map_[3] - map_[1]) * 1.08;
    if (w / h < aspect) w = h * aspect;
    else h = w / aspect;
    p(0, 0) = 2.0 / w, p(1, 1) = 2.0 / h;
    p(2, 2) = -2.0 / (far_ - near_), p(2, 3) = -(far_ + near_) / (far_ - near_);
    p(3, 3) = 1.0;
    return p.cast<float>();
  }
  const double t = 1.0 / std::tan(0.5 * fov_y_);
  p(0, 0) = t / aspect, p(1, 1) = t;
  p(2, 2) = -(far_ + near_) / (far_ - near_), p(2, 3) = -2.0 * far_ * near_ / (far_ - near_);
  p(3, 2) = -1.0;
  return p.cast<float>();
}

}  // namespace hudsim::scene
