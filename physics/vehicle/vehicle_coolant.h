// Engine coolant temperature from a lumped thermal model (one state T, K), so that a scenario
// can author an overheating breakdown (a blocked radiator, a failed fan, hot weather).
//
//   C dT/dt = Q_in - G(T, omega) (T - T_amb)
//
//   Q_in  = share max(0, mdot_f H_u - T_b omega)   heat into the coolant: the fuel power not turned
//           into brake work (T_b = indicated torque - friction, at the flywheel), times the share
//           that goes to the coolant; the rest leaves with the exhaust (and a little by radiation).
//           A motored engine (no fuel) heats the coolant with share x its friction power.
//   G     = G_hull + scale x(T) G_rad (s_0 + (1 - s_0) max(omega, 0) / omega_fan)
//           G_hull: block and hoses to the ambient air, always; the radiator's conductance G_rad at
//           the fan's reference speed omega_fan, which the engine drives (the conductance grows
//           linearly with the fan speed from the share s_0 of ram and natural convection at rest);
//           scale: 1 clean, 0 blocked (the breakdown).
//   x(T)  = the thermostat opening: x_min (cracked, the bypass) below T_open, rising linearly to 1 at
//           T_full.
//
// Defaults (dsl/desc_vehicle.h CoolingDesc) and their reasoning:
//   H_u = 42.6 MJ/kg, the lower heating value of diesel fuel (EN 590 diesel: 42.6..43.0 MJ/kg).
//   share = 0.3 of the loss. Energy balances of diesel engines at full load give roughly 30-40 %
//     brake work, 25-35 % exhaust and 15-30 % coolant of the fuel energy; with ~35 % brake
//     efficiency, 0.3 of the 65 % loss is ~20 % of the fuel energy into the coolant.
//   C = 180 kJ/K: 25 L of 50 % glycol coolant (~3.6 kJ/(kg K), ~27 kg: ~95 kJ/K) plus ~150 kg of
//     cast iron taking part (~0.5 kJ/(kg K): ~75 kJ/K), rounded.
//   Thermostat 82..95 C with 5 % bypass; G_rad = 1500 W/K at 2200 rpm (rejects ~100 kW at 70 K above
//     ambient, more than the ~55 kW into the coolant at full load of a 100 kW engine, so that the
//     thermostat regulates), s_0 = 0.2, G_hull = 20 W/K.
// The state is slow (G / C ~ 0.01 1/s) and integrated with the other states; no allocation.
#pragma once

#include <string>

#include "dsl/desc_vehicle.h"

namespace hudsim::physics::vehicle {

class Coolant {
 public:
  Coolant() = default;
  // Validates the description; throws std::invalid_argument starting with `where`.
  Coolant(const dsl::CoolingDesc& desc, const std::string& where);

  // Heat flow into the coolant (W) for a fuel mass flow (kg/s) and brake torque T_b at omega.
  double heat_in(double fuel_flow, double brake_torque, double omega) const;
  // Thermostat opening 0..1 at temperature T (K).
  double thermostat(double T) const;
  // Conductance G to the ambient (W/K) at T and engine speed omega.
  double conductance(double T, double omega) const;
  // dT/dt (K/s).
  double rate(double T, double heat_in, double omega) const {
    return (heat_in - conductance(T, omega) * (T - ambient_)) / thermal_mass_;
  }

  double thermal_mass() const { return thermal_mass_; }
  double ambient() const { return ambient_; }
  double initial_temperature() const { return initial_; }
  double radiator_scale() const { return scale_; }
  // Run-time fault: 1 clean radiator, 0 fully blocked (also a failed fan with no ram air).
  void set_radiator_scale(double s) { scale_ = s < 0.0 ? 0.0 : (s > 1.0 ? 1.0 : s); }
  void set_ambient(double T) { ambient_ = T; }

 private:
  double thermal_mass_ = 1.8e5;
  double ambient_ = 293.15, initial_ = 293.15;
  double heating_value_ = 42.6e6, share_ = 0.3;
  double open_ = 355.15, full_ = 368.15, leak_ = 0.05;
  double radiator_ = 1500.0, fan_speed_ = 230.4, ram_share_ = 0.2, hull_ = 20.0;
  double scale_ = 1.0;
};

}  // namespace hudsim::physics::vehicle
