#include "physics/vehicle/vehicle_engine.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hudsim::physics::vehicle {

namespace {
void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}
}  // namespace

Engine::Engine(const dsl::EngineDesc& e, const dsl::FuelDesc& f, const std::string& where) {
  full_load_ = Table1(e.full_load_torque, where + ": engine full-load torque");
  if (!e.throttle_map.x.empty()) throttle_map_ = Table1(e.throttle_map, where + ": engine throttle map");
  require(e.inertia > 0.0, where + ": engine inertia must be positive");
  require(e.friction_static >= 0.0 && e.friction_viscous >= 0.0 && e.friction_quadratic >= 0.0,
          where + ": engine friction must not be negative");
  require(e.idle_speed > 0.0 && e.rev_limit > e.idle_speed && e.rev_limit_band > 0.0,
          where + ": engine needs 0 < idle speed < rev limit and a positive rev-limit band");
  require(e.stall_speed >= 0.0 && e.stall_speed < e.idle_speed && e.start_speed >= e.stall_speed,
          where + ": engine needs stall speed <= start speed and stall speed < idle speed");
  inertia_ = e.inertia;
  f0_ = e.friction_static;
  f1_ = e.friction_viscous;
  f2_ = e.friction_quadratic;
  idle_speed_ = e.idle_speed;
  idle_gain_ = e.idle_gain;
  rev_limit_ = e.rev_limit;
  rev_band_ = e.rev_limit_band;
  stall_speed_ = e.stall_speed;
  start_speed_ = e.start_speed;
  starter_torque_ = e.starter_torque;

  require(f.tank_capacity > 0.0 && f.density > 0.0, where + ": fuel tank capacity and density must be positive");
  require(f.initial_level >= 0.0 && f.initial_level <= 1.0, where + ": initial fuel level must be in 0..1");
  require(f.bsfc.x.empty() != f.fuel_rate.x.empty(), where + ": give exactly one of a BSFC map and a fuel-rate map");
  if (!f.bsfc.x.empty()) bsfc_ = Table2(f.bsfc, where + ": BSFC map");
  if (!f.fuel_rate.x.empty()) fuel_map_ = Table2(f.fuel_rate, where + ": fuel-rate map");
  tank_capacity_ = f.tank_capacity;
  fuel_density_ = f.density;
  initial_fuel_ = f.initial_level * f.tank_capacity * f.density;
}

double Engine::fuel_command(double throttle, double omega) const {
  const double pedal = std::clamp(throttle, 0.0, 1.0);
  const double u_pedal = throttle_map_.empty() ? pedal : std::clamp(throttle_map_(pedal), 0.0, 1.0);
  const double u_idle = std::clamp(idle_gain_ * (idle_speed_ - omega), 0.0, 1.0);
  const double limiter = std::clamp((rev_limit_ - omega) / rev_band_, 0.0, 1.0);
  return std::max(u_pedal, u_idle) * limiter;
}

double Engine::friction_torque(double omega) const { return f1_ * omega + f2_ * omega * std::abs(omega); }

double Engine::fuel_rate(double omega, double u, double indicated_torque) const {
  if (!fuel_map_.empty()) return fuel_map_(omega, u);
  const double power = std::max(indicated_torque, 0.0) * std::max(omega, 0.0);
  return bsfc_(omega, indicated_torque) * power;
}

void Engine::end_step(double omega, double& fuel_mass) {
  if (fuel_mass <= 0.0) {
    fuel_mass = 0.0;
    running_ = false;
    cranking_ = false;
  }
  if (running_ && omega < stall_speed_) running_ = false;
  if (!running_ && cranking_ && omega >= start_speed_) {
    running_ = true;
    cranking_ = false;
  }
}

}  // namespace hudsim::physics::vehicle
