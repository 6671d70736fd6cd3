#include "engine/engine_test_plugin.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "engine/engine_hash.h"

namespace hudsim::engine {

EngineTestCart::EngineTestCart(CartParams params) : p_(params) {}

void EngineTestCart::load(const dsl::MachineDesc&, const dsl::WorldDesc&) {
  // The test cart has one built-in body; the descriptions are not used.
  x_ = v_ = a_ = odometer_ = 0.0;
  gear_ = 0;
  steps_ = 0;
  t_ = h_ = 0.0;
}

void EngineTestCart::register_signals(SignalBus& bus) {
  sig_x_ = bus.add({"vehicle.position", "m", "test cart: position along the track"});
  sig_v_ = bus.add({"vehicle.speed", "m/s", "test cart: signed speed along the track"});
  sig_a_ = bus.add({"vehicle.acceleration", "m/s^2", "test cart: mean acceleration over the last step"});
  sig_odo_ = bus.add({"vehicle.odometer", "m", "test cart: distance travelled"});
  sig_engine_ = bus.add({"engine.speed", "rad/s", "test cart: engine speed (from speed and gear, or free revving)"});
  sig_gear_ = bus.add({"vehicle.gear", "1", "test cart: engaged gear (-1 reverse, 0 neutral, 1..3)"});
  sig_drive_ = bus.add({"vehicle.drive_force", "N", "test cart: drive force at the wheels"});
}

void EngineTestCart::apply_controls(const Controls& c) {
  throttle_ = std::clamp(c.throttle, 0.0, 1.0);
  brake_ = std::clamp(c.brake, 0.0, 1.0);
  clutch_ = std::clamp(c.clutch, 0.0, 1.0);
  parking_ = c.parking_brake;
  if (c.gear_select != Controls::kKeepGear) gear_ = std::clamp<int>(c.gear_select, CartParams::kMinGear, CartParams::kMaxGear);
  if (c.gear_up) gear_ = std::min(gear_ + 1, CartParams::kMaxGear);
  if (c.gear_down) gear_ = std::max(gear_ - 1, CartParams::kMinGear);
}

double EngineTestCart::drive_force() const {
  const double f = throttle_ * (1.0 - clutch_) * p_.drive_force[gear_ + 1];
  return gear_ < 0 ? 0.0 - f : f;  // 0.0 - f: no -0 in neutral throttle
}

double EngineTestCart::resistance() const {
  return p_.rolling_coeff * p_.mass * p_.gravity + brake_ * p_.brake_force + (parking_ ? p_.brake_force : 0.0);
}

double EngineTestCart::engine_speed() const {
  if (gear_ == 0 || clutch_ >= 0.5)
    return p_.idle_speed + throttle_ * (p_.max_engine_speed - p_.idle_speed);
  return std::clamp(std::abs(v_) * p_.engine_ratio[gear_ + 1], p_.idle_speed, p_.max_engine_speed);
}

StepStatus EngineTestCart::step(double h) {
  if (!(h > 0.0) || !std::isfinite(h)) return {false, "engine-test-cart: the step h must be positive and finite"};
  const double F = drive_force();
  const double R = resistance();
  const double k = p_.damping / p_.mass;  // 1/s
  const double v_start = v_;
  double remaining = h;
  // At most: move to a stop, then start again the other way. Each piece is the closed form.
  for (int piece = 0; piece < 3 && remaining > 0.0; ++piece) {
    double s;  // direction of motion during this piece
    if (v_ > 0.0) s = 1.0;
    else if (v_ < 0.0) s = -1.0;
    else if (std::abs(F) > R) s = F > 0.0 ? 1.0 : -1.0;
    else break;  // static: stays at rest
    const double v_inf = (F - s * R) / p_.damping;
    const double dv = v_ - v_inf;
    double tau = remaining;
    bool stops = false;
    if (s * v_inf < 0.0 && v_ != 0.0) {
      const double t_stop = std::log(dv / -v_inf) / k;  // v(t_stop) = 0
      if (t_stop < remaining) {
        tau = t_stop;
        stops = true;
      }
    }
    const double decay = std::exp(-k * tau);
    const double dx = v_inf * tau + dv * (-std::expm1(-k * tau)) / k;
    x_ += dx;
    odometer_ += std::abs(dx);
    v_ = stops ? 0.0 : v_inf + dv * decay;
    remaining -= tau;
  }
  a_ = (v_ - v_start) / h;
  if (!std::isfinite(x_) || !std::isfinite(v_))
    return {false, fmt::format("engine-test-cart: body 'cart' diverged at step {} (x or v not finite)", steps_)};
  ++steps_;
  if (h_ == 0.0 || h == h_) {
    h_ = h;
    t_ = static_cast<double>(steps_) * h;  // no accumulation of rounding while h is constant
  } else {
    h_ = h;
    t_ += h;
  }
  return {};
}

void EngineTestCart::publish_signals(SignalBus& bus) const {
  bus.set(sig_x_, x_);
  bus.set(sig_v_, v_);
  bus.set(sig_a_, a_);
  bus.set(sig_odo_, odometer_);
  bus.set(sig_engine_, engine_speed());
  bus.set(sig_gear_, static_cast<double>(gear_));
  bus.set(sig_drive_, drive_force());
}

void EngineTestCart::poses(std::vector<Pose>& out) const {
  out.resize(1);
  out[0] = Pose{};
  out[0].body = 0;
  out[0].position[0] = x_;
}

double EngineTestCart::time() const { return t_; }

std::uint64_t EngineTestCart::state_hash() const {
  StateHasher hs;
  hs.add(x_);
  hs.add(v_);
  hs.add(a_);
  hs.add(odometer_);
  hs.add(static_cast<std::int32_t>(gear_));
  hs.add(steps_);
  hs.add(t_);
  hs.add(throttle_);
  hs.add(brake_);
  hs.add(clutch_);
  hs.add(parking_);
  return hs.value();
}

}  // namespace hudsim::engine
