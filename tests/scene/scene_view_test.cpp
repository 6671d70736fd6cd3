// The scene of the default scenario (tools/scene_view.h): the tractor at rest in the sand yard,
// from the three cameras (snapshots), and clear messages for a bad camera name.
#include "tools/scene_view.h"

#include <gtest/gtest.h>

#include "hud/hud_snapshot.h"
#include "scene/scene_test_context.h"

namespace hudsim::tools {
namespace {

struct DefaultYard {
  JobContent content = load_job_content(kDefaultScenario);
  physics::MachinePlugin plugin;
  DefaultYard() { plugin.load(content.machine, content.world); }
};

cv::Mat frame_from(const std::string& camera) {
  static DefaultYard yard;
  SceneOutputOptions o;
  o.camera = camera;
  o.size = {320, 240};
  SceneRecorder rec(yard.content, yard.plugin, o);
  rec.capture(0.0, 0.0, cv::Mat());
  return rec.last_frame().clone();
}

TEST(SceneView, DefaultScenarioFromEachCamera) {
  ASSERT_TRUE(scene::testing::test_context());
  EXPECT_TRUE(hud::testing::matches_snapshot("default_chase", frame_from("chase"), "scene"));
  EXPECT_TRUE(hud::testing::matches_snapshot("default_cabin", frame_from("cabin"), "scene"));
  EXPECT_TRUE(hud::testing::matches_snapshot("default_top", frame_from("top"), "scene"));
}

TEST(SceneView, DescribesTheMachineAndTheYard) {
  DefaultYard yard;
  const scene::SceneDesc d = make_scene_desc(yard.content, yard.plugin);
  EXPECT_EQ(d.meshes.size(), 13u);
  EXPECT_GE(d.cabin_body, 0);
  EXPECT_FALSE(d.sand_base.empty());
  ASSERT_EQ(d.marks.size(), 2u);  // the dump zone and the pile
  EXPECT_EQ(d.marks[0].kind, scene::GroundMark::Kind::kZone);
  EXPECT_DOUBLE_EQ(d.marks[0].x0, 4.0);
  EXPECT_EQ(d.marks[1].kind, scene::GroundMark::Kind::kPile);
}

TEST(SceneView, UnknownCameraIsAClearError) {
  try {
    camera_from_name("driver");
    FAIL() << "no error";
  } catch (const SceneUnavailable& e) {
    EXPECT_STREQ(e.what(), "--camera: unknown camera 'driver' (the cameras: cabin, chase, top)");
  }
}

}  // namespace
}  // namespace hudsim::tools
