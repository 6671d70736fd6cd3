#include "physics/machine/control_map.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hudsim::physics {

namespace {
constexpr const char* kControlNames[] = {"steering",    "throttle", "brake",         "clutch",    "loader_lift",
                                         "loader_tilt", "gear",     "parking_brake", "diff_lock", "four_wheel_drive"};
constexpr const char* kInputNames[] = {"steering", "throttle",  "brake",           "clutch",
                                       "gear",     "parking_brake", "diff_lock", "four_wheel_drive"};

double driver_value(const ActuatorInputs& d, DriverControl c) {
  switch (c) {
    case DriverControl::kSteering: return d.steering;
    case DriverControl::kThrottle: return d.throttle;
    case DriverControl::kBrake: return d.brake;
    case DriverControl::kClutch: return d.clutch;
    case DriverControl::kLoaderLift: return d.loader_lift;
    case DriverControl::kLoaderTilt: return d.loader_tilt;
    case DriverControl::kGear: return d.gear;
    case DriverControl::kParkingBrake: return d.parking_brake ? 1.0 : 0.0;
    case DriverControl::kDiffLock: return d.diff_lock ? 1.0 : 0.0;
    case DriverControl::kFourWheelDrive: return d.four_wheel_drive ? 1.0 : 0.0;
  }
  return 0.0;
}
bool is_discrete(DriverControl c) {
  return c == DriverControl::kGear || c == DriverControl::kParkingBrake || c == DriverControl::kDiffLock ||
         c == DriverControl::kFourWheelDrive;
}
}  // namespace

DriverControl driver_control(const std::string& name) {
  for (std::size_t i = 0; i < std::size(kControlNames); ++i)
    if (name == kControlNames[i]) return static_cast<DriverControl>(i);
  throw std::invalid_argument("unknown driver control '" + name + "'");
}

double ControlMap::shape(double u, double gain, double dead_zone, double expo) {
  double a = std::abs(u);
  a = a <= dead_zone ? 0.0 : (a - dead_zone) / (1.0 - dead_zone);
  a = (1.0 - expo) * a + expo * a * a * a;
  return gain * std::copysign(a, u);
}

void ControlMap::add_channel_route(const dsl::ControlRouteDesc& d, int channel) {
  Route r;
  r.control = driver_control(d.control);
  r.to_channel = true;
  r.channel = channel;
  r.gain = d.gain, r.dead_zone = d.dead_zone, r.expo = d.expo;
  r.describe = d.control + (d.target == dsl::ControlRouteDesc::Target::kServo ? " -> servo " : " -> valve ") + d.name;
  routes_.push_back(std::move(r));
}

void ControlMap::add_vehicle_route(const dsl::ControlRouteDesc& d) {
  Route r;
  r.control = driver_control(d.control);
  bool found = false;
  for (std::size_t i = 0; i < std::size(kInputNames); ++i)
    if (d.name == kInputNames[i]) r.input = static_cast<VehicleInput>(i), found = true;
  if (!found) throw std::invalid_argument("unknown vehicle input '" + d.name + "'");
  r.gain = d.gain, r.dead_zone = d.dead_zone, r.expo = d.expo;
  r.describe = d.control + " -> vehicle " + d.name;
  routes_.push_back(std::move(r));
}

void ControlMap::apply(const ActuatorInputs& driver, ActuatorInputs& out) const {
  out = ActuatorInputs{};
  out.four_wheel_drive = false;
  for (const Route& r : routes_) {
    const double raw = driver_value(driver, r.control);
    const double v = is_discrete(r.control) ? raw : shape(raw, r.gain, r.dead_zone, r.expo);
    if (r.to_channel) {
      out.channel[static_cast<std::size_t>(r.channel)] = std::clamp(v, -1.0, 1.0);
      continue;
    }
    switch (r.input) {
      case VehicleInput::kSteering: out.steering = std::clamp(v, -1.0, 1.0); break;
      case VehicleInput::kThrottle: out.throttle = std::clamp(v, 0.0, 1.0); break;
      case VehicleInput::kBrake: out.brake = std::clamp(v, 0.0, 1.0); break;
      case VehicleInput::kClutch: out.clutch = std::clamp(v, 0.0, 1.0); break;
      case VehicleInput::kGear: out.gear = static_cast<int>(raw); break;
      case VehicleInput::kParkingBrake: out.parking_brake = raw != 0.0; break;
      case VehicleInput::kDiffLock: out.diff_lock = raw != 0.0; break;
      case VehicleInput::kFourWheelDrive: out.four_wheel_drive = raw != 0.0; break;
    }
  }
}

}  // namespace hudsim::physics
