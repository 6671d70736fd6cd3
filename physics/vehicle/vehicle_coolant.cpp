#include "physics/vehicle/vehicle_coolant.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hudsim::physics::vehicle {

namespace {
void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}
}  // namespace

Coolant::Coolant(const dsl::CoolingDesc& d, const std::string& where) {
  const std::string w = where + ": cooling: ";
  require(d.thermal_mass > 0.0, w + "thermal mass must be positive");
  require(d.ambient_temperature > 0.0 && d.initial_temperature > 0.0, w + "temperatures must be positive (K)");
  require(d.heating_value > 0.0, w + "heating value must be positive");
  require(d.coolant_share >= 0.0 && d.coolant_share <= 1.0, w + "coolant share must be in 0..1");
  require(d.thermostat_open > 0.0 && d.thermostat_full > d.thermostat_open,
          w + "the thermostat must open fully above the temperature it starts to open at");
  require(d.thermostat_leak >= 0.0 && d.thermostat_leak <= 1.0, w + "thermostat leak must be in 0..1");
  require(d.radiator_conductance >= 0.0 && d.hull_conductance >= 0.0, w + "conductances must not be negative");
  require(d.fan_speed > 0.0, w + "fan reference speed must be positive");
  require(d.ram_share >= 0.0 && d.ram_share <= 1.0, w + "ram-air share must be in 0..1");
  require(d.radiator_scale >= 0.0 && d.radiator_scale <= 1.0, w + "radiator scale must be in 0..1");
  thermal_mass_ = d.thermal_mass;
  ambient_ = d.ambient_temperature;
  initial_ = d.initial_temperature;
  heating_value_ = d.heating_value;
  share_ = d.coolant_share;
  open_ = d.thermostat_open;
  full_ = d.thermostat_full;
  leak_ = d.thermostat_leak;
  radiator_ = d.radiator_conductance;
  fan_speed_ = d.fan_speed;
  ram_share_ = d.ram_share;
  hull_ = d.hull_conductance;
  scale_ = d.radiator_scale;
}

double Coolant::heat_in(double fuel_flow, double brake_torque, double omega) const {
  return share_ * std::max(0.0, fuel_flow * heating_value_ - brake_torque * omega);
}

double Coolant::thermostat(double T) const {
  return leak_ + (1.0 - leak_) * std::clamp((T - open_) / (full_ - open_), 0.0, 1.0);
}

double Coolant::conductance(double T, double omega) const {
  const double fan = ram_share_ + (1.0 - ram_share_) * std::max(omega, 0.0) / fan_speed_;
  return hull_ + scale_ * thermostat(T) * radiator_ * fan;
}

}  // namespace hudsim::physics::vehicle
