// Test support for assembled machines: loads the shipped machine files and worlds, builds
// variants (a slope, an extra load) and drives a machine with constant controls.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "dsl/dsl.h"
#include "physics/machine/machine.h"
#include "physics/multibody/mb_kinematics.h"

namespace hudsim::test {

inline dsl::MachineDesc load_machine_file(const std::string& name) {
  dsl::Session s;
  dsl::MachineDesc d;
  const bool ok = dsl::load_machine(s, std::string(HUDSIM_CONTENT_DIR) + "/machines/" + name, d);
  EXPECT_TRUE(ok) << s.diags.render_text();
  return d;
}

inline dsl::WorldDesc load_world_file(const std::string& name) {
  dsl::Session s;
  dsl::WorldDesc w;
  const bool ok = dsl::load_world(s, std::string(HUDSIM_CONTENT_DIR) + "/worlds/" + name, w);
  EXPECT_TRUE(ok) << s.diags.render_text();
  return w;
}

// Flat ground, or a plane rising at `angle` towards `heading` (rad; 0 = +x, pi/2 = +y).
inline dsl::WorldDesc slope_world(double angle, double heading) {
  dsl::WorldDesc w;
  w.terrain.kind = angle == 0.0 ? dsl::TerrainDesc::Kind::flat : dsl::TerrainDesc::Kind::slope;
  w.terrain.slope_angle = angle;
  w.terrain.slope_heading = heading;
  return w;
}

// The chassis's floating joint: position q[0..2], Euler parameters q[3..6].
struct ChassisPose {
  Eigen::Vector3d p;
  Eigen::Matrix3d R;
};
inline ChassisPose chassis_pose(const physics::Machine& m) {
  const auto& q = m.state.q;
  Eigen::Quaterniond e(q[3], q[4], q[5], q[6]);
  return {Eigen::Vector3d(q[0], q[1], q[2]), e.normalized().toRotationMatrix()};
}

inline double signal(const physics::Machine& m, const std::string& name) {
  const int i = m.find_signal(name);
  EXPECT_GE(i, 0) << "no signal " << name;
  return i >= 0 ? m.signal_values[static_cast<std::size_t>(i)] : std::nan("");
}

// Steps n times with the given driver controls; fails the test on a failed step.
inline bool run(physics::Machine& m, const physics::ActuatorInputs& in, long n) {
  physics::set_driver_controls(m, in);
  for (long i = 0; i < n; ++i) {
    const physics::Status st = physics::step_machine(m);
    if (!st.ok()) {
      ADD_FAILURE() << "step " << i << ": " << physics::describe_failure(m, st);
      return false;
    }
  }
  physics::update_signals(m);
  return true;
}
inline long steps_for(const physics::Machine& m, double seconds) { return std::lround(seconds / m.model.h); }

}  // namespace hudsim::test
