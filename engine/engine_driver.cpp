#include "engine/engine_driver.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hudsim::engine {

std::string ScriptedDriver::describe() const {
  return "the built-in driver (a scripted 20 s programme: drive off, hold 5 m/s with one upshift, brake to a "
         "stop, reverse at 2 m/s, stop)";
}

void ScriptedDriver::bind(const SignalBus& bus) {
  SignalBinder(bus, "built-in driver").bind("vehicle.speed", speed_, "m/s").check();
  previous_t_ = -1.0;
}

void ScriptedDriver::fill(std::int64_t, double t, const SignalBus& bus, Controls& out) {
  if (t < previous_t_) previous_t_ = -1.0;  // a new run
  if (!speed_.valid()) throw std::logic_error("built-in driver: fill() called before bind()");
  const double v = bus.get(speed_);
  const auto crossed = [&](double at) { return previous_t_ < at && t >= at; };
  const auto hold_speed = [&](double target, double speed) {
    return std::clamp(0.3 + 0.5 * (target - speed), 0.0, 1.0);
  };
  out = Controls{};
  out.four_wheel_drive = true;
  if (t < 1.0) {
    out.gear_select = 0;
    out.parking_brake = true;
  } else if (t < 2.0) {
    out.gear_select = 1;
    out.throttle = 0.6 * (t - 1.0);
  } else if (t < 10.0) {
    out.throttle = hold_speed(5.0, v);
    out.gear_up = crossed(4.0);
  } else if (t < 13.0) {
    out.brake = std::abs(v) > 0.05 ? 0.5 : 1.0;
  } else if (t < 14.0) {
    out.brake = 1.0;
    out.gear_select = -1;
  } else if (t < 18.0) {
    out.throttle = hold_speed(2.0, -v);
  } else {
    const bool stopped = std::abs(v) < 0.05;
    out.brake = stopped ? 1.0 : 0.6;
    out.gear_select = stopped ? 0 : Controls::kKeepGear;
    out.parking_brake = stopped;
  }
  previous_t_ = t;
}

}  // namespace hudsim::engine
