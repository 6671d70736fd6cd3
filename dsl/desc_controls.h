// Typed description of a machine's actuators that are not part of another section (joint servos)
// and of its control map: which driver control drives which actuator input, with gain, dead zone
// and curve. Plain data in SI units, filled by dsl/schema_controls.cpp. The driver controls are
// the engine's vocabulary (steering, throttle, ...); what they drive is named only in content.
#pragma once

#include <string>
#include <vector>

#include "dsl/desc_mechanism.h"  // SourceRef

namespace hudsim::dsl {

// A position servo on a one-coordinate tree joint: the hydrostatic steering (orbital valve and
// steering cylinder) or any actuator that follows a commanded position. Its command u in [-1, 1]
// maps piecewise linearly to the target: u = -1 -> lo, 0 -> 0, +1 -> hi. The target moves at most
// `rate`; the servo torque K (target - q) - D qdot is clamped to max_torque (the cylinder's force).
struct JointServoDesc {
  std::string name;
  std::string joint;           // tree joint with one coordinate
  double lo = -0.6, hi = 0.6;  // rad or m at u = -1 and u = +1
  double rate = 0.5;           // rad/s or m/s, how fast the target may move
  double stiffness = 2e4;      // N m/rad or N/m
  double damping = 1e3;        // N m s/rad or N s/m
  double max_torque = 5e3;     // N m or N
  SourceRef where;
};

// One driver control routed to one actuator input.
struct ControlRouteDesc {
  enum class Target { kServo, kValve, kVehicle };
  std::string control;  // driver control: steering, throttle, brake, clutch, loader_lift, loader_tilt, gear,
                        // parking_brake, diff_lock, four_wheel_drive
  Target target = Target::kVehicle;
  std::string name;     // servo or valve name; for kVehicle the vehicle's input (throttle, brake, ...)
  double gain = 1.0;    // input = gain * curve(deadzone(control)), clamped to the input's range
  double dead_zone = 0.0;  // |control| below it reads 0; the rest is rescaled to the full range
  double expo = 0.0;       // 0 linear .. 1 cubic: curve(u) = (1 - expo) u + expo u^3
  SourceRef where;
};

struct ControlsDesc {
  std::vector<JointServoDesc> servos;
  std::vector<ControlRouteDesc> routes;
  bool empty() const { return servos.empty() && routes.empty(); }
};

}  // namespace hudsim::dsl
