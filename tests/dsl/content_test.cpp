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
    if (ext != ".machine" && ext != ".world" && ext != ".hud" && ext != ".scenario" && ext != ".batch" &&
        ext != ".controls")
      continue;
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

// The shipped batch: its axes expand to files and its sweep resolves to the scenario's key.
TEST(Content, FuelStartBatch) {
  Session session;
  BatchDesc b;
  ASSERT_TRUE(load_batch(session, std::string(HUDSIM_CONTENT_DIR) + "/batches/fuel_start.batch", b))
      << session.diags.render_text();
  ASSERT_EQ(b.scenarios.size(), 1u);
  EXPECT_NE(b.scenarios[0].find("scenarios/default.scenario"), std::string::npos);
  EXPECT_EQ(b.drivers, std::vector<std::string>{"autopilot"});
  EXPECT_EQ(b.seeds, (std::vector<std::int64_t>{2, 3}));
  ASSERT_EQ(b.sweeps.size(), 1u);
  EXPECT_EQ(b.sweeps[0].target.kind, Kind::Scenario);
  EXPECT_EQ(b.sweeps[0].target.key->name, "fuel.start");
  ASSERT_EQ(b.sweeps[0].values.size(), 3u);
  EXPECT_DOUBLE_EQ(b.sweeps[0].values[1].number, 0.25);
  EXPECT_EQ(value_text(b.sweeps[0].values[1]), "25 %");
  EXPECT_EQ(b.timeout, 300.0);
  EXPECT_EQ(b.slurm.time, 600.0);
  EXPECT_EQ(b.slurm.mem, "1G");
}

// An override changes a value the file wrote (the cabin's mass), one it left at its default (the
// sand's bearing stiffness), and reports a named block the file does not have at the override.
TEST(Content, OverridesChangeTheLoadedValues) {
  Session session;
  for (const char* text : {"machine.mechanism.body.cabin.mass=650 kg", "world.sand.bearing_stiffness=6e6 N/m^3", "scenario.fuel.start=40 %"}) {
    ValueOverride o;
    ASSERT_TRUE(parse_override(session, text, o)) << session.diags.render_text();
    session.overrides.push_back(o);
  }
  ContentTree tree;
  ASSERT_TRUE(load_scenario(session, std::string(HUDSIM_CONTENT_DIR) + "/scenarios/default.scenario", tree))
      << session.diags.render_text();
  double cabin = 0.0;
  for (const auto& body : tree.machine.mechanism.bodies)
    if (body.name == "cabin") cabin = body.mass;
  EXPECT_EQ(cabin, 650.0);
  EXPECT_EQ(tree.world.sand.bearing_stiffness, 6e6);
  EXPECT_DOUBLE_EQ(tree.scenario.fuel_start, 0.4);

  Session bad;
  ValueOverride o;
  ASSERT_TRUE(parse_override(bad, "machine.mechanism.body.cabn.mass=650 kg", o));
  bad.overrides.push_back(o);
  ContentTree t2;
  EXPECT_FALSE(load_scenario(bad, std::string(HUDSIM_CONTENT_DIR) + "/scenarios/default.scenario", t2));
  EXPECT_NE(bad.diags.render_text().find("error[E037]: value path 'machine.mechanism.body.cabn.mass': the machine file"),
            std::string::npos)
      << bad.diags.render_text();
  EXPECT_NE(bad.diags.render_text().find("has no body 'cabn'"), std::string::npos);
}
