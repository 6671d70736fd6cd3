// Test support for the sand field: the tractor in the sand yard driven by scripted controls.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <numbers>

#include "../machine/machine_test_support.h"
#include "physics/sand/sand.h"

namespace hudsim::test {

constexpr double kSandDeg = std::numbers::pi / 180.0;

inline std::unique_ptr<physics::Machine> tractor_in_yard(const dsl::WorldDesc& w = load_world_file("sand_yard.world")) {
  return physics::assemble_machine(load_machine_file("tractor.machine"), w);
}

inline const physics::BodyKinematics& bucket_kinematics(const physics::Machine& m) {
  return m.ws.body[static_cast<std::size_t>(m.sand->model().tool.body.value)];
}
// The cutting edge's centre in the world.
inline Eigen::Vector3d bucket_edge(const physics::Machine& m) {
  const auto& t = m.sand->model().tool;
  return bucket_kinematics(m).point_position(Eigen::Vector3d(t.inner_max_B.x(), 0.5 * (t.inner_min_B.y() + t.inner_max_B.y()), t.inner_min_B.z()));
}
inline double joint_q(const physics::Machine& m, const char* j) {
  return m.state.q[static_cast<std::size_t>(m.model.joints[static_cast<std::size_t>(m.model.find_joint(j))].q_start)];
}
inline double kg(const physics::Machine& m, physics::sand::Quanta q) { return q * m.sand->model().quantum; }

// Runs until `done` or `seconds` pass, with the controls `in`; false on a failed step.
inline bool run_until(physics::Machine& m, const physics::ActuatorInputs& in, double seconds,
                      const std::function<bool(const physics::Machine&)>& done = {}) {
  physics::set_driver_controls(m, in);
  const long n = steps_for(m, seconds);
  for (long i = 0; i < n; ++i) {
    const physics::Status st = physics::step_machine(m);
    if (!st.ok()) {
      ADD_FAILURE() << "t = " << m.state.t << ": " << physics::describe_failure(m, st);
      return false;
    }
    if (!m.sand->totals().balanced() || (m.state.steps % 500 == 0 && !m.sand->recount().balanced())) {
      ADD_FAILURE() << "mass balance open at t = " << m.state.t;
      return false;
    }
    if (done && done(m)) break;
  }
  return true;
}

inline void print_sand(const physics::Machine& m, const char* what) {
  const auto t = m.sand->totals();
  const Eigen::Vector3d e = bucket_edge(m);
  std::printf("%-14s t=%6.2f chassis x=%6.2f y=%6.2f edge=(%5.2f %5.2f %5.2f) bucket %7.1f kg est %7.1f kg, particles %4lld "
              "(flight %6.1f kg) moved %7.1f spilled %6.1f capped %lld\n",
              what, m.state.t, m.state.q[0], m.state.q[1], e.x(), e.y(), e.z(), t.kg(t.in_bucket), m.sand->scale().estimate,
              static_cast<long long>(t.particles), t.kg(t.in_particles), t.kg(t.moved), t.kg(t.spilled),
              static_cast<long long>(t.capped));
}

// The scripted loading cycle: lower the bucket to the ground, drive into the pile until the cutting
// edge is `depth` m past the pile's foot, curl the bucket back and lift it clear.
struct DigScript {
  double depth = 1.2;        // m of cutting-edge travel past the pile's foot (x = 9 m)
  double floor_tilt = 0.0;   // rad, the bucket's floor angle while driving in (0: level)
  double curl_time = 2.0;    // s of full curl
  double lift_time = 1.5;    // s of full lift after the curl
};

inline bool dig(physics::Machine& m, const DigScript& s) {
  physics::ActuatorInputs in;
  in.four_wheel_drive = true;
  in.parking_brake = true;
  in.throttle = 1.0;
  in.loader_lift = -1.0;
  if (!run_until(m, in, 2.5)) return false;  // the bucket on the ground
  print_sand(m, "lowered");
  in.parking_brake = false;
  in.loader_lift = -0.3;  // keep it pressed lightly on the ground
  in.gear = 1;
  in.throttle = 0.7;
  const double foot = 9.0;
  if (!run_until(m, in, 20.0, [&](const physics::Machine& mm) { return bucket_edge(mm).x() > foot + s.depth; })) return false;
  print_sand(m, "in the pile");
  in.gear = 0;
  in.brake = 1.0;
  in.throttle = 1.0;
  in.loader_lift = 0.0;
  in.loader_tilt = 1.0;  // curl
  if (!run_until(m, in, s.curl_time)) return false;
  print_sand(m, "curled");
  in.loader_tilt = 0.0;
  in.loader_lift = 1.0;
  if (!run_until(m, in, s.lift_time)) return false;
  in.loader_lift = 0.0;
  if (!run_until(m, in, 1.5)) return false;
  print_sand(m, "lifted");
  return true;
}

}  // namespace hudsim::test

namespace hudsim::test {

inline double heading(const physics::Machine& m) {
  const auto R = chassis_pose(m).R;
  return std::atan2(R(1, 0), R(0, 0));
}

// The operator's calibration lift of the empty scale (physics/sand/sand_scale.h): lower the empty
// bucket, lift it steadily through the weighing window to 45 deg.
inline bool calibration_lift(physics::Machine& m) {
  physics::ActuatorInputs in;
  in.four_wheel_drive = true;
  in.parking_brake = true;
  in.throttle = 1.0;
  in.loader_lift = -1.0;
  if (!run_until(m, in, 2.5)) return false;
  in.loader_lift = 0.6;
  if (!run_until(m, in, 8.0, [](const physics::Machine& mm) { return joint_q(mm, "boom") > 45 * kSandDeg; })) return false;
  return true;
}

// Carries the load from the pile to the dump zone: back off, turn left, drive to the zone, stop.
inline bool carry_to_dump(physics::Machine& m) {
  physics::ActuatorInputs in;
  in.four_wheel_drive = true;
  in.throttle = 0.6;
  in.gear = -1;
  if (!run_until(m, in, 12.0, [](const physics::Machine& mm) { return mm.state.q[0] < 3.5; })) return false;
  print_sand(m, "backed off");
  in.gear = 1;
  in.steering = -1.0;  // full left
  if (!run_until(m, in, 20.0, [](const physics::Machine& mm) { return heading(mm) > 80 * kSandDeg; })) return false;
  print_sand(m, "turned");
  in.steering = 0.0;
  if (!run_until(m, in, 15.0, [](const physics::Machine& mm) { return bucket_edge(mm).y() > 10.0; })) return false;
  in.gear = 0;
  in.throttle = 1.0;
  in.brake = 1.0;
  in.loader_lift = 1.0;  // high enough to tip it out over the heap
  if (!run_until(m, in, 2.0)) return false;
  in.loader_lift = 0.0;
  if (!run_until(m, in, 1.0)) return false;
  print_sand(m, "at the dump");
  return true;
}

// Dumps the bucket: tilt fully forward, shake it out, lower; wait for the sand to settle.
inline bool dump(physics::Machine& m) {
  physics::ActuatorInputs in;
  in.four_wheel_drive = true;
  in.throttle = 1.0;
  in.brake = 1.0;
  in.loader_tilt = -1.0;
  if (!run_until(m, in, 4.0)) return false;
  print_sand(m, "tilted");
  in.loader_tilt = 0.0;
  if (!run_until(m, in, 6.0)) return false;
  print_sand(m, "dumped");
  return true;
}

}  // namespace hudsim::test
