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

TEST(MachinePlugin, StepsTheFourBarExactlyAsTheSolver) {
  const dsl::MachineDesc desc = load("four_bar.machine");
  MachinePlugin plugin;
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

TEST(MachinePlugin, RepeatedRunsGiveTheSameStateHash) {
  const dsl::MachineDesc desc = load("double_pendulum.machine");
  auto run = [&] {
    MachinePlugin plugin;
    plugin.load(desc, dsl::WorldDesc{});
    engine::SignalBus bus;
    plugin.register_signals(bus);
    for (int n = 0; n < 2000; ++n) EXPECT_TRUE(plugin.step(plugin.model().h).ok);
    return plugin.state_hash();
  };
  const std::uint64_t a = run();
  EXPECT_EQ(a, run());
  MachinePlugin fresh;
  fresh.load(desc, dsl::WorldDesc{});
  EXPECT_NE(a, fresh.state_hash());
}

TEST(MachinePlugin, RefusesAForeignStepSize) {
  MachinePlugin plugin;
  plugin.load(load("pendulum.machine"), dsl::WorldDesc{});
  const engine::StepStatus st = plugin.step(plugin.model().h * 2);
  EXPECT_FALSE(st.ok);
  EXPECT_NE(st.message.find("is built for h ="), std::string::npos) << st.message;
}

// The box of box_on_ground.machine (10 kg, K = 1e5 N/m per corner, 4 corners on the floor box's top
// face... the floor is a static box: one contact point, K = 1e5 N/m) settles at the static
// penetration m g / K = 0.981 mm: its centre at z = 0.1 m - 0.981 mm. Before the assembly ran
// contact, the plugin refused the file (and `simulate` dropped the section: the box fell to -19.5 m).
TEST(MachinePlugin, BoxRestsOnItsFloor) {
  dsl::MachineDesc desc = load("box_on_ground.machine");
  ASSERT_FALSE(desc.contact.empty());
  MachinePlugin plugin;
  plugin.load(desc, dsl::WorldDesc{});
  for (int i = 0; i < 20000; ++i) ASSERT_TRUE(plugin.step(plugin.model().h).ok) << i;  // 2 s
  const double z = plugin.state().q[2];
  EXPECT_NEAR(z, 0.1 - 10.0 * 9.81 / 1e5, 1e-5) << z;
  EXPECT_NEAR(plugin.state().v[2], 0.0, 1e-4);
}

}  // namespace
}  // namespace hudsim::physics

namespace hudsim::physics {
namespace {
// The tractor through the plugin: every joint signal on the bus is the state's coordinate.
TEST(MachinePlugin, PublishesTheTractorsJointCoordinates) {
  dsl::Session s;
  dsl::MachineDesc desc;
  ASSERT_TRUE(dsl::load_machine(s, std::string(HUDSIM_CONTENT_DIR) + "/machines/tractor.machine", desc));
  MachinePlugin plugin;
  plugin.load(desc, dsl::WorldDesc{});
  engine::SignalBus bus;
  plugin.register_signals(bus);
  for (int i = 0; i < 50; ++i) ASSERT_TRUE(plugin.step(plugin.model().h).ok);
  plugin.publish_signals(bus);
  for (const Joint& j : plugin.model().joints) {
    if (j.nq != 1) continue;
    const auto id = bus.find("joint." + j.name + ".position");
    ASSERT_TRUE(id.has_value()) << j.name;
    EXPECT_EQ(bus.get(*id), plugin.state().q[static_cast<std::size_t>(j.q_start)]) << j.name;
  }
  const auto steer = bus.find("joint.steer_left.position");
  EXPECT_LT(std::abs(bus.get(*steer)), 0.01);
}
}  // namespace
}  // namespace hudsim::physics
