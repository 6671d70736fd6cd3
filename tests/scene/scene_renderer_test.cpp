// The renderer on the headless context: deterministic frames of a small yard from each camera
// (snapshots, tests/snapshots/scene), the sand surface re-uploaded only where it changed, no
// z-fighting between bare sand and the ground.
#include "hud/scene/scene_renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "hud/hud_snapshot.h"
#include "scene/scene_test_context.h"

namespace hudsim::scene {
namespace {

using testing::cone_surface;
using testing::small_yard;
using testing::test_context;

struct Yard {
  SceneDesc desc = small_yard();
  std::vector<BodyPose> poses = std::vector<BodyPose>(2);
  std::vector<float> sand, particles;
  Yard() {
    poses[0].p[0] = 0.0, poses[0].p[2] = 0.0;
    poses[1].p[0] = 2.2, poses[1].p[2] = 0.3;
    sand = cone_surface(desc, 7.5, -1.0, 1.5, 0.9);
    for (int k = 0; k < 12; ++k) particles.insert(particles.end(), {2.4f + 0.1f * (k % 4), -0.3f + 0.15f * (k / 4), 0.9f});
  }
  SceneFrame frame() const {
    SceneFrame f;
    f.poses = poses;
    f.sand_height = sand;
    f.particles = particles;
    return f;
  }
};

cv::Mat render_yard(CameraKind kind, cv::Size size = {320, 240}) {
  Yard y;
  SceneRenderer r(y.desc, size);
  SceneCamera cam(kind);
  cam.set_map_area(y.desc.map_area[0], y.desc.map_area[1], y.desc.map_area[2], y.desc.map_area[3]);
  const SceneFrame f = y.frame();
  cam.update(y.desc, f, 0.0);
  r.trace_path(f);
  return r.render(f, cam).clone();
}

// One test for the three cameras: each GL test program pays for its context and shaders once.
TEST(SceneRenderer, SnapshotsFromEachCamera) {
  ASSERT_TRUE(test_context());
  EXPECT_TRUE(hud::testing::matches_snapshot("yard_chase", render_yard(CameraKind::kChase), "scene"));
  EXPECT_TRUE(hud::testing::matches_snapshot("yard_cabin", render_yard(CameraKind::kCabin), "scene"));
  EXPECT_TRUE(hud::testing::matches_snapshot("yard_top", render_yard(CameraKind::kTop), "scene"));
}

// Bit for bit: a second renderer of the same inputs draws the same pixels.
TEST(SceneRenderer, SameInputsSamePixels) {
  ASSERT_TRUE(test_context());
  const cv::Mat a = render_yard(CameraKind::kChase), b = render_yard(CameraKind::kChase);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
}

// Digging a hole in a few rows of the sand re-uploads those rows and their neighbours only.
TEST(SceneRenderer, UploadsOnlyTheChangedSandRows) {
  ASSERT_TRUE(test_context());
  Yard y;
  SceneRenderer r(y.desc, {64, 48});
  SceneCamera cam(CameraKind::kChase);
  cam.update(y.desc, y.frame(), 0.0);
  r.render(y.frame(), cam);
  EXPECT_GT(r.timings().sand_rows_uploaded, 0);  // the pile, first time
  r.render(y.frame(), cam);
  EXPECT_EQ(r.timings().sand_rows_uploaded, 0);  // nothing changed
  // Rows 40..43 of the source grid are drawn rows 20 and 21 (stride 2): rows 19..22 go up.
  for (int j = 40; j <= 43; ++j) y.sand[static_cast<std::size_t>(j) * y.desc.sand_base.nx + 100] -= 0.1f;
  r.render(y.frame(), cam);
  EXPECT_EQ(r.timings().sand_rows_uploaded, 4);
}

// Where the sand's surface lies exactly on the ground (here 5 cm of sand over a base 5 cm below the
// ground, so that the two surfaces coincide and differ in colour), the sand must win everywhere,
// seen at a grazing angle from 25 m away: the ground is pushed back by a polygon offset. The
// reference is the same scene with the ground 5 cm lower, where the sand wins by geometry; without
// the offset, dozens of the field's pixels (75 of 160x120) turn to soil.
TEST(SceneRenderer, BareSandDoesNotZFightWithTheGround) {
  ASSERT_TRUE(test_context());
  Yard y;
  y.desc.marks.clear();
  y.desc.meshes.clear();
  std::fill(y.desc.sand_base.height.begin(), y.desc.sand_base.height.end(), -0.05f);
  std::fill(y.sand.begin(), y.sand.end(), 0.0f);
  SceneCamera cam(CameraKind::kChase);
  BodyPose far;
  far.p[0] = -25.0;
  std::vector<BodyPose> poses = {far, far};
  SceneFrame f;
  f.poses = poses;
  f.sand_height = y.sand;
  cam.update(y.desc, f, 0.0);
  SceneRenderer coincident(y.desc, {160, 120});
  const cv::Mat a = coincident.render(f, cam).clone();
  SceneDesc lowered = y.desc;
  for (float& h : lowered.ground.height) h -= 0.05f;
  SceneRenderer reference(lowered, {160, 120});
  const cv::Mat b = reference.render(f, cam).clone();
  cv::Mat diff, grey;
  cv::absdiff(a, b, diff);
  cv::cvtColor(diff, grey, cv::COLOR_BGR2GRAY);
  EXPECT_LT(cv::countNonZero(grey > 24), 20);
}

// The sand field draws only the quads with sand on a corner (the ground draws the bare ones).
TEST(SceneRenderer, DrawsOnlyTheSandyQuads) {
  ASSERT_TRUE(test_context());
  Yard y;
  SceneRenderer r(y.desc, {64, 48});
  EXPECT_EQ(r.triangle_count(), 24u + 3200u);  // 2 boxes + the ground's 40 x 40 x 2; the field is bare
  SceneCamera cam(CameraKind::kChase);
  cam.update(y.desc, y.frame(), 0.0);
  r.render(y.frame(), cam);
  // The cone of radius 1.5 m on a 10 cm grid: about pi 1.5^2 / 0.01 quads, 2 triangles each.
  const double sandy = static_cast<double>(r.triangle_count() - 3224u);
  EXPECT_GT(sandy, 0.9 * 2 * M_PI * 1.5 * 1.5 / 0.01);
  EXPECT_LT(sandy, 1.2 * 2 * M_PI * 1.5 * 1.5 / 0.01);
}

}  // namespace
}  // namespace hudsim::scene

namespace hudsim::scene {
namespace {

// The instructor's map: the chassis' path so far, a magenta ribbon under the machine.
TEST(SceneRenderer, TopCameraDrawsThePathSoFar) {
  ASSERT_TRUE(testing::test_context());
  Yard y;
  SceneRenderer r(y.desc, {160, 120});
  SceneCamera cam(CameraKind::kTop);
  cam.set_map_area(y.desc.map_area[0], y.desc.map_area[1], y.desc.map_area[2], y.desc.map_area[3]);
  auto magenta = [](const cv::Mat& m) {
    cv::Mat mask;
    cv::inRange(m, cv::Scalar(110, 0, 180), cv::Scalar(170, 60, 255), mask);
    return cv::countNonZero(mask);
  };
  SceneFrame f = y.frame();
  cam.update(y.desc, f, 0.0);
  EXPECT_EQ(magenta(r.render(f, cam)), 0);
  for (int k = 0; k <= 20; ++k) {  // drives 5 m along y = -2.5 m (beside the machine's final place)
    y.poses[0].p[0] = -2.0 + 0.25 * k;
    y.poses[0].p[1] = -2.5;
    r.trace_path(y.frame());
  }
  EXPECT_GT(magenta(r.render(y.frame(), cam)), 40);
}

}  // namespace
}  // namespace hudsim::scene
