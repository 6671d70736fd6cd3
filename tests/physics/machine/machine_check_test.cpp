// The build check (check_machine): it refuses what assemble_machine refuses, with the same finding,
// and passes what assembles; an open tree is checked with the kinematics part of the workspace
// only, which gives the same kinematics as the whole one.
#include <gtest/gtest.h>

#include <string>

#include "physics/machine/machine.h"
#include "physics/multibody/mb_examples.h"
#include "physics/multibody/mb_kinematics.h"
#include "physics/multibody/mb_state.h"
#include "physics/physics_build_error.h"
#include "tests/physics/machine/machine_test_support.h"

namespace hudsim::physics {
namespace {

TEST(MachineCheck, PassesWhatAssemblesAndRefusesWhatDoesNot) {
  const dsl::MachineDesc tractor = test::load_machine_file("tractor.machine");
  const dsl::WorldDesc world = test::load_world_file("sand_yard.world");
  EXPECT_NO_THROW(check_machine(tractor, world));
  dsl::MachineDesc broken = tractor;
  ASSERT_FALSE(broken.controls.servos.empty());
  broken.controls.servos[0].joint = "no_such_joint";
  dsl::BuildFinding assembled, checked;
  try {
    assemble_machine(broken, world);
  } catch (const BuildError& e) {
    assembled = e.finding();
  }
  try {
    check_machine(broken, world);
  } catch (const BuildError& e) {
    checked = e.finding();
  }
  EXPECT_EQ(assembled.key, "joint");  // reported at the key that names the joint
  EXPECT_EQ(checked.key, assembled.key);
  EXPECT_EQ(checked.message, assembled.message);
  EXPECT_EQ(checked.where.line, assembled.where.line);
  EXPECT_GT(checked.where.line, 0);
}

TEST(MachineCheck, AnOpenTreeGetsTheKinematicsOfTheWholeWorkspace) {
  const Model chain = examples::chain(50);
  ASSERT_EQ(chain.constraint_count(), 0);
  Workspace full = make_workspace(chain), kinematics = make_kinematics_workspace(chain);
  EXPECT_TRUE(kinematics.IA.empty());  // no articulated-body or integrator parts
  EXPECT_TRUE(kinematics.q_stage.empty());
  State s = make_state(chain);
  for (std::size_t i = 0; i < s.q.size(); ++i) s.q[i] = 0.01 * static_cast<double>(i % 7);
  for (std::size_t i = 0; i < s.v.size(); ++i) s.v[i] = 0.1 - 0.02 * static_cast<double>(i % 5);
  for (Workspace* ws : {&full, &kinematics}) {
    fwd_position_base_to_tip(chain, s.q.data(), *ws);
    fwd_velocity_base_to_tip(chain, s.v.data(), *ws);
  }
  for (std::size_t b = 0; b < full.body.size(); ++b) {
    EXPECT_EQ(full.body[b].p_WBcm, kinematics.body[b].p_WBcm);
    EXPECT_EQ(full.body[b].R_WB, kinematics.body[b].R_WB);
    EXPECT_EQ(full.body[b].w_WB, kinematics.body[b].w_WB);
    EXPECT_EQ(full.D[b], kinematics.D[b]);
  }
  // A model with loops keeps the whole workspace: its assembly closes them with the dense parts.
  const Model loop = examples::four_bar();
  EXPECT_EQ(make_kinematics_workspace(loop).IA.size(), make_workspace(loop).IA.size());
}

}  // namespace
}  // namespace hudsim::physics
