// Every file in content/ loads and checks without a diagnostic, and the default scenario tree
// lowers into the descriptions the engine expects.
#include <gtest/gtest.h>

#include <filesystem>

#include "dsl/dsl.h"

namespace fs = std::filesystem;
using namespace hudsim::dsl;

TEST(Content, EveryFileLoadsWithoutDiagnostics) {
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(HUDSIM_CONTENT_DIR)) {
    auto ext = e.path().extension().string();
    if (ext != ".machine" && ext != ".world" && ext != ".hud" && ext != ".scenario" && ext != ".controls") continue;
    ++files;
    Session session;
    ContentTree tree;
    int index = load_any(session, e.path().string(), tree);
    EXPECT_GE(index, 0) << e.path();
    EXPECT_EQ(session.diags.all().size(), 0u) << e.path() << "\n" << session.diags.render_text();
  }
  EXPECT_GE(files, 4);
}

TEST(Content, DefaultScenarioTree) {
  Session session;
  ContentTree tree;
  ASSERT_TRUE(load_scenario(session, std::string(HUDSIM_CONTENT_DIR) + "/scenarios/default.scenario", tree))
      << session.diags.render_text();
  const ScenarioDesc& s = tree.scenario;
  EXPECT_EQ(s.name, "Move 1.5 t of sand");
  EXPECT_DOUBLE_EQ(s.time_limit, 600.0);
  EXPECT_DOUBLE_EQ(s.fuel_start, 0.25);
  ASSERT_EQ(s.tasks.size(), 5u);
  EXPECT_EQ(s.tasks[1].name, "lower");
  EXPECT_EQ(s.tasks[1].title, "Lower the bucket to the marks");
  EXPECT_EQ(s.tasks[1].show, (std::vector<std::string>{"tach", "lift", "tilt"}));
  EXPECT_FALSE(s.tasks[1].done.empty());
  EXPECT_EQ(s.repeat_from, 0);
  ASSERT_EQ(s.breakdowns.size(), 2u);
  EXPECT_EQ(s.breakdowns[0].message, "OUT OF FUEL");
  EXPECT_TRUE(fs::exists(s.breakdowns[0].image));
  EXPECT_FALSE(s.goal.empty());
  EXPECT_EQ(s.goal.signals, (std::vector<std::string>{"sand.moved"}));
  // The machine's sensor catalogue and the HUD.
  const SensorDesc* speed = tree.machine.sensors.find("engine.speed");
  ASSERT_NE(speed, nullptr);
  EXPECT_EQ(speed->dim, dims::angular_velocity);
  EXPECT_NEAR(speed->hi, 2600 * 2 * 3.14159265358979 / 60, 1e-9);
  EXPECT_NE(tree.hud.find("tach"), nullptr);
  ASSERT_TRUE(tree.world.sand.present);
  EXPECT_DOUBLE_EQ(tree.world.sand.density, 1600.0);
  ASSERT_EQ(tree.world.sand.piles.size(), 1u);
  EXPECT_EQ(tree.world.sand.piles[0].name, "pile");
  EXPECT_EQ(tree.world.sand.delivery, "dump");
  EXPECT_TRUE(tree.machine.bucket.present);
}
