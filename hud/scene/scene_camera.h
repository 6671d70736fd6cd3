// The three cameras of the scene view:
//   cabin  the driver's eye in the cabin (frame, pillars and bonnet in view; the HUD on the windshield)
//   chase  behind and above the tractor, following its heading, smoothed (critically damped)
//   top    the instructor's map: straight down over the yard, orthographic, north (+y) up
// A camera is a value: update() moves it to a frame's poses (dt = 0 snaps without smoothing).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>

#include "hud/scene/scene_types.h"

namespace hudsim::scene {

enum class CameraKind { kCabin, kChase, kTop };

// "cabin", "chase", "top"; nullopt for anything else.
std::optional<CameraKind> parse_camera(std::string_view name);
const char* camera_name(CameraKind kind);
inline constexpr const char* kCameraNames = "cabin, chase, top";

// The view matrix of an eye looking at target with `up` as the up direction (right-handed, the
// camera looking down its -z); when up is along the line of sight, x is the up direction instead.
Eigen::Matrix4d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const Eigen::Vector3d& up);

class SceneCamera {
 public:
  explicit SceneCamera(CameraKind kind = CameraKind::kChase) : kind_(kind) {}
  CameraKind kind() const { return kind_; }

  // Moves to the poses of `frame` (desc names the cabin and chassis bodies); `dt` s since the last
  // update smooths the chase camera (0: jump there).
  void update(const SceneDesc& desc, const SceneFrame& frame, double dt);
  // The top camera's map rectangle (world x0, y0, x1, y1), e.g. the yard's working area.
  void set_map_area(double x0, double y0, double x1, double y1);

  // Right-handed view and OpenGL clip-space projection for an image of this aspect (w / h).
  Eigen::Matrix4f view() const;
  Eigen::Matrix4f projection(double aspect) const;
  Eigen::Vector3f eye() const { return eye_.cast<float>(); }
  double far_plane() const { return far_; }

 private:
  CameraKind kind_;
  Eigen::Vector3d eye_{-8.0, 0.0, 5.0}, target_{0.0, 0.0, 1.0}, up_{0.0, 0.0, 1.0};
  Eigen::Vector3d eye_rate_ = Eigen::Vector3d::Zero(), target_rate_ = Eigen::Vector3d::Zero();
  bool placed_ = false;
  double fov_y_ = 0.9;  // rad, vertical
  double near_ = 0.2, far_ = 250.0;
  double map_[4] = {-5.0, -10.0, 20.0, 15.0};
};

}  // namespace hudsim::scene
