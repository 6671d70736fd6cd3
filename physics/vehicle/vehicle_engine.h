// The diesel engine as the driveline sees it: a torque source on the crankshaft shaft.
//
//   indicated torque   T_i = u T_full(omega)          (u: governed fuel command 0..1)
//   fuel command       u = max(u_pedal, u_idle) * limiter
//                      u_pedal = throttle map(pedal) (identity when no map is given)
//                      u_idle  = clamp(k_idle (omega_idle - omega), 0, 1)  (proportional idle governor)
//                      limiter = clamp((omega_limit - omega) / band, 0, 1)  (rev limiter)
//   friction           f1 omega + f2 omega |omega| here; the Coulomb part f0 is a friction device
//                      of the driveline (it also holds a stopped engine, vehicle_driveline.h)
//   fuel mass flow     a fuel-rate map (omega, u), or BSFC(omega, T_i) times the indicated power
//
// Discrete state: running (combustion on) and cranking (starter on). At the end of a step an
// empty tank or a speed below the stall speed stops the engine; a cranked engine fires at the
// start speed. Everything here is allocation-free after construction.
#pragma once

#include <string>

#include "dsl/desc_vehicle.h"
#include "physics/vehicle/vehicle_table.h"

namespace hudsim::physics::vehicle {

class Engine {
 public:
  Engine() = default;
  // Validates the engine and fuel descriptions; throws std::invalid_argument starting with `where`.
  Engine(const dsl::EngineDesc& engine, const dsl::FuelDesc& fuel, const std::string& where);

  // The torque model (also used by the tests' closed forms).
  double fuel_command(double throttle, double omega) const;
  double indicated_torque(double u, double omega) const { return u * full_load_(omega); }
  double friction_torque(double omega) const;  // viscous + quadratic part (the Coulomb part is a device)
  double static_friction() const { return f0_; }
  double fuel_rate(double omega, double u, double indicated_torque) const;

  // Indicated torque minus the viscous/quadratic friction at the pedal and speed (0 fuel when stopped).
  double combustion_torque(double throttle, double omega) const {
    const double u = running_ ? fuel_command(throttle, omega) : 0.0;
    return indicated_torque(u, omega) - friction_torque(omega);
  }
  // Starter torque while cranking a stopped engine, else 0.
  double starter_torque() const { return cranking_ && !running_ ? starter_torque_ : 0.0; }
  // Fuel mass flow drawn from the tank (kg/s): 0 when stopped or the tank is empty.
  double fuel_flow(double throttle, double omega, double fuel_mass) const {
    if (!running_ || !(fuel_mass > 0.0)) return 0.0;
    const double u = fuel_command(throttle, omega);
    return fuel_rate(omega, u, indicated_torque(u, omega));
  }

  // Events at the end of a step: empty tank (fuel clamped to 0) or stall stop it, cranking starts it.
  void end_step(double omega, double& fuel_mass);
  void request_start() { cranking_ = true; }
  bool running() const { return running_; }

  double idle_speed() const { return idle_speed_; }
  double inertia() const { return inertia_; }
  double tank_capacity() const { return tank_capacity_; }  // m^3
  double fuel_density() const { return fuel_density_; }    // kg/m^3
  double initial_fuel() const { return initial_fuel_; }    // kg

 private:
  Table1 full_load_, throttle_map_;
  Table2 bsfc_, fuel_map_;
  double inertia_ = 1.0;
  double f0_ = 0.0, f1_ = 0.0, f2_ = 0.0;
  double idle_speed_ = 0.0, idle_gain_ = 0.0, rev_limit_ = 0.0, rev_band_ = 1.0;
  double stall_speed_ = 0.0, start_speed_ = 0.0, starter_torque_ = 0.0;
  double tank_capacity_ = 0.0, fuel_density_ = 0.0, initial_fuel_ = 0.0;
  bool running_ = true, cranking_ = false;
};

}  // namespace hudsim::physics::vehicle
