#include "hud/scene/scene_camera.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "scene/scene_test_context.h"

namespace hudsim::scene {
namespace {

TEST(SceneCamera, ParsesItsNames) {
  EXPECT_EQ(parse_camera("cabin"), CameraKind::kCabin);
  EXPECT_EQ(parse_camera("chase"), CameraKind::kChase);
  EXPECT_EQ(parse_camera("top"), CameraKind::kTop);
  EXPECT_FALSE(parse_camera("Cabin"));
  EXPECT_FALSE(parse_camera(""));
  EXPECT_STREQ(camera_name(CameraKind::kTop), "top");
}

// The cabin camera sits at the eye in the cabin's frame and turns with the cabin.
TEST(SceneCamera, CabinEyeRidesTheCabin) {
  SceneDesc d = testing::small_yard();
  d.eye_in_cabin = {0.0, 0.0, 1.3};
  std::vector<BodyPose> poses(2);
  poses[0].p[0] = 3.0, poses[0].p[1] = 4.0, poses[0].p[2] = 1.5;
  const Eigen::Quaterniond q(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));  // heading +y
  poses[0].q[0] = q.w(), poses[0].q[1] = q.x(), poses[0].q[2] = q.y(), poses[0].q[3] = q.z();
  SceneFrame f;
  f.poses = poses;
  SceneCamera cam(CameraKind::kCabin);
  cam.update(d, f, 0.0);
  EXPECT_NEAR(cam.eye().x(), 3.0, 1e-5);
  EXPECT_NEAR(cam.eye().y(), 4.0, 1e-5);
  EXPECT_NEAR(cam.eye().z(), 2.8, 1e-5);
  // The view's forward axis (-z of the view) points along +y, a little down.
  const Eigen::Matrix4f v = cam.view();
  const Eigen::Vector3f forward = -v.block<1, 3>(2, 0).transpose();
  EXPECT_GT(forward.y(), 0.95f);
  EXPECT_LT(forward.z(), -0.1f);
}

// The chase camera lags a jump of the tractor and converges to it without overshoot.
TEST(SceneCamera, ChaseIsSmoothed) {
  SceneDesc d = testing::small_yard();
  std::vector<BodyPose> poses(2);
  SceneFrame f;
  f.poses = poses;
  SceneCamera cam(CameraKind::kChase);
  cam.update(d, f, 0.0);
  const Eigen::Vector3f start = cam.eye();
  poses[0].p[0] = 10.0;
  cam.update(d, f, 0.1);
  const float moved = cam.eye().x() - start.x();
  EXPECT_GT(moved, 0.0f);
  EXPECT_LT(moved, 5.0f);  // not there yet
  float last = cam.eye().x();
  for (int k = 0; k < 100; ++k) {
    cam.update(d, f, 0.1);
    EXPECT_GE(cam.eye().x(), last - 1e-5f);
    last = cam.eye().x();
  }
  EXPECT_NEAR(cam.eye().x() - start.x(), 10.0f, 1e-2f);
}

}  // namespace
}  // namespace hudsim::scene
