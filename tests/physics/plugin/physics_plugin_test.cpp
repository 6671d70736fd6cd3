// The engine's plugin over the solver: a mechanism file steps through the plugin exactly as
// through the solver directly, publishes its signals with units, refuses a foreign step size and
// sections it cannot assemble yet, and is deterministic.
#include "physics/plugin/physics_plugin.h"

#include <gtest/gtest.h>

#include <cmath>

#include "dsl/dsl.h"
#include "engine/engine.h"

namespace hudsim::physics {
namespace {

dsl::MachineDesc load(const std::string& file) {
  dsl::Session session;
  dsl::MachineDesc desc;
  EXPECT_TRUE(dsl::load_machine(session, std::string(HUDSIM_CONTENT_DIR) + "/mechanisms/" + file, desc));
  return desc;
}

TEST(MechanismPlugin, StepsTheFourBarExactlyAsTheSolver) {
  const dsl::MachineDesc desc = load("four_bar.machine");
  MechanismPlugin plugin;
  plugin.load(desc, dsl::WorldDesc{});
  engine::SignalBus bus;
  plugin.register_signals(bus);
  bus.freeze();
  const auto crank = bus.find("joint.crank_pivot.position");
  ASSERT_TRUE(crank);
  EXPECT_EQ(bus.info(*crank).unit, "rad");
  const auto energy = bus.find("mechanism.energy");
  ASSERT_TRUE(energy);

  // The same model stepped directly by the solver.
  const Model m = build_model(desc.mechanism);
  State s = make_state(m);
  Workspace ws = make_workspace(m);
  ASSERT_TRUE(assemble(m, s, ws).ok);

  plugin.publish_signals(bus);
  const double e0 = bus.get(*energy);
  for (int n = 0; n < 769; ++n) {
    ASSERT_TRUE(plugin.step(1.3e-3).ok);
    ASSERT_TRUE(physics::step(m, s, ws).ok());
  }
  plugin.publish_signals(bus);
  EXPECT_EQ(bus.get(*crank), s.q[0]);  // bit-identical
  // The crank angle after 769 steps of the reference in shared/reference/semirecursive.md: 379.142 deg.
  EXPECT_NEAR(bus.get(*crank) * 180.0 / M_PI, 379.142, 1e-3);
  EXPECT_NEAR(bus.get(*energy), e0, 1e-5);
  EXPECT_LT(bus.get(*bus.find("mechanism.closure_error")), 1e-7);

  std::vector<engine::Pose> poses;
  plugin.poses(poses);
  ASSERT_EQ(poses.size(), 3u);
  for (const auto& p : poses) {
    const double n2 = p.orientation[0] * p.orientation[0] + p.orientation[1] * p.orientation[1] +
                      p.orientation[2] * p.orientation[2] + p.orientation[3] * p.orientation[3];
    EXPECT_NEAR(n2, 1.0, 1e-12);
  }
}

TEST(MechanismPlugin, RepeatedRunsGiveTheSameStateHash) {
  const dsl::MachineDesc desc = load("double_pendulum.machine");
  auto run = [&] {
    MechanismPlugin plugin;
    plugin.load(desc, dsl::WorldDesc{});
    engine::SignalBus bus;
    plugin.register_signals(bus);
    for (int n = 0; n < 2000; ++n) EXPECT_TRUE(plugin.step(plugin.model().h).ok);
    return plugin.state_hash();
  };
  const std::uint64_t a = run();
  EXPECT_EQ(a, run());
  MechanismPlugin fresh;
  fresh.load(desc, dsl::WorldDesc{});
  EXPECT_NE(a, fresh.state_hash());
}

TEST(MechanismPlugin, RefusesAForeignStepSize) {
  MechanismPlugin plugin;
  plugin.load(load("pendulum.machine"), dsl::WorldDesc{});
  const engine::StepStatus st = plugin.step(plugin.model().h * 2);
  EXPECT_FALSE(st.ok);
  EXPECT_NE(st.message.find("is built for h ="), std::string::npos) << st.message;
}

TEST(MechanismPlugin, RefusesSectionsItCannotAssembleYet) {
  dsl::MachineDesc desc = load("box_on_ground.machine");
  ASSERT_FALSE(desc.contact.empty());
  MechanismPlugin plugin;
  try {
    plugin.load(desc, dsl::WorldDesc{});
    FAIL() << "expected a refusal";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("the 'contact' section is not yet part of a running machine"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace hudsim::physics
