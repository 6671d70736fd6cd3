// The vehicle as one force element: it orchestrates the engine (vehicle_engine.h), the driveline
// (vehicle_driveline.h: clutch, gearbox, axle differentials, four-wheel drive, brakes; paper
// Fig. 5b) and the lumped LuGre tires (vehicle_tire.h, vehicle_lugre.h; Eqs 20-22) touching a
// Terrain through a series of discs across each tire's width (Fig. 4).
//
// Continuous states x (integrated with the multibody states):
//   [0, S)            shaft speeds s, rad/s: engine, clutch disc/gearbox input, gearbox output, wheels
//   [S, S + 2W)       bristle deflections (z_x, z_y) per wheel, m
//   [S + 2W]          fuel mass in the tank, kg
//   [S + 2W + 1]      engine coolant temperature, K (vehicle_coolant.h)
// Discrete states (begin_step/end_step): engaged gear and shift timer, clutch/brake/engine
// stick-slip, diff lock, 4WD (the driveline); engine running and cranking (the engine).
//
// One evaluation: shaft torques tau = engine (combustion - friction - the consumers' load of
// Coupling::engine_load_torque + starter), tire spin torques, slipping devices; shaft
// accelerations from the driveline's projector; bristle rates from the tires; fuel flow; the
// coolant's heating by the fuel power not turned into brake work.
//
// Stiffness. The LuGre damping sigma1 F_n acts on the wheel spin with a rate r^2 sigma1 F_n / J up
// to ~1e3 1/s, so the shaft accelerations are taken linearly implicit in it:
// sdot = (I + h P C)^-1 P tau with C the part of the tire damping c per wheel shaft that an
// explicit step cannot take, C = max(0, c - J / h); the bristles use lugre_evaluate()'s implicit
// rate. Both leave steady states unchanged; during transients a stiff wheel (h c > J) responds as
// if its spin inertia were h c (first-order error, zero for the reference tractor's wheels).
//
// Loads. Each tire's contact force acts on its carrier body at the contact point; every shaft's
// housing (a wheel's carrier; the chassis for engine, input and output shafts) takes
// -J_k (sdot_k a_k + s_k w_B x a_k), so the angular momentum of bodies plus shafts is balanced.
// A speed jump of the driveline (sticking) is an angular impulse on the housings, applied as a
// constant torque over the next step.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross(), used by physics_element.h inline functions too

#include "dsl/desc_vehicle.h"
#include "physics/physics_element.h"
#include "physics/vehicle/vehicle_coolant.h"
#include "physics/vehicle/vehicle_driveline.h"
#include "physics/vehicle/vehicle_engine.h"
#include "physics/vehicle/vehicle_lugre.h"
#include "physics/vehicle/vehicle_terrain.h"
#include "physics/vehicle/vehicle_tire.h"

namespace hudsim::physics::vehicle {

class VehicleElement final : public ForceElement {
 public:
  // resolve maps a body name of the description to its index (throw for an unknown name).
  // Throws std::invalid_argument with a clear message for an inconsistent description.
  VehicleElement(const dsl::VehicleDesc& desc, const Terrain& terrain,
                 const std::function<BodyIndex(const std::string&)>& resolve, std::string name = "vehicle");

  std::string_view name() const override { return name_; }
  std::size_t state_count() const override { return static_cast<std::size_t>(coolant_index() + 1); }
  void initial_state(std::span<double> x) const override;
  // Publishes the engine speed (pump drive); evaluate() reads the consumers' engine_load_torque.
  void couple(const ElementContext& ctx, std::span<const double> x) override;
  void evaluate(const ElementContext& ctx, std::span<const double> x, std::span<double> xdot, Loads& loads) override;
  void begin_step(const ElementContext& ctx, double h, std::span<double> x) override;
  void end_step(const ElementContext& ctx, double h, std::span<double> x) override;
  void describe_signals(std::vector<ElementSignal>& out) const override;
  void write_signals(const ElementContext& ctx, std::span<const double> x, std::span<double> out) const override;
  double stored_energy(const ElementContext& ctx, std::span<const double> x) const override;

  // Set-up before initial_state(): rolling at speed v (m/s) along the wheels' heading, engine
  // at idle, neutral, wheels free.
  void set_initial_speed(double v);
  // Cranks a stopped engine (starter torque until start_speed) if there is fuel.
  void request_start() { engine_.request_start(); }

  // The numerical blow-up seen by the last end_step ("" when none), naming the state; the solver
  // reports it as a failed step (physics_element.h step_failure()). Cleared at begin_step.
  const std::string& last_error() const { return error_; }
  std::string_view step_failure() const override { return error_; }
  // Discrete state, for tests and the plugin.
  int engaged_gear() const { return driveline_.engaged_gear(); }
  bool engine_running() const { return engine_.running(); }
  bool clutch_stuck() const { return driveline_.locked(Driveline::kClutch); }
  bool wheel_stuck(int w) const { return driveline_.locked(Driveline::kFirstWheel + w); }
  int wheel_count() const { return static_cast<int>(tires_.size()); }
  int shaft_count() const { return driveline_.shaft_count(); }
  int wheel_shaft(int w) const { return Driveline::wheel_shaft(w); }
  int bristle_index(int w) const { return shaft_count() + 2 * w; }
  int fuel_index() const { return shaft_count() + 2 * wheel_count(); }
  int coolant_index() const { return fuel_index() + 1; }
  const Coolant& coolant() const { return coolant_; }
  // Run-time cooling fault for scenarios: 1 clean radiator .. 0 blocked.
  void set_radiator_scale(double s) { coolant_.set_radiator_scale(s); }
  double fuel_density() const { return engine_.fuel_density(); }
  double tank_capacity() const { return engine_.tank_capacity(); }
  const LuGreParams& lugre(int w) const { return tires_[static_cast<std::size_t>(w)].lugre; }
  const Engine& engine() const { return engine_; }
  const Driveline& driveline() const { return driveline_; }
  // Engine model pieces (also used by the tests' closed forms).
  double engine_fuel_command(double throttle, double omega_e) const { return engine_.fuel_command(throttle, omega_e); }
  double engine_indicated_torque(double u, double omega_e) const { return engine_.indicated_torque(u, omega_e); }
  double engine_friction_torque(double omega_e) const { return engine_.friction_torque(omega_e); }
  double engine_static_friction() const { return engine_.static_friction(); }
  double fuel_rate(double omega_e, double u, double indicated_torque) const {
    return engine_.fuel_rate(omega_e, u, indicated_torque);
  }
  // Tire evaluation at the given kinematics (no side effects).
  TireEval evaluate_tire(int w, const ElementContext& ctx, double omega, double z_x, double z_y, double h) const;

 private:
  // Angular impulses the housings take for the driveline's speed jumps.
  struct Impulses {
    Vec3 chassis = Vec3::Zero();
    std::array<Vec3, kMaxWheels> wheel{};
    Impulses() { wheel.fill(Vec3::Zero()); }
  };
  class Host;  // the DrivelineHost of one discrete update

  void shaft_torques(const ElementContext& ctx, std::span<const double> x, ShaftVec& tau, ShaftVec& damping,
                     std::array<TireEval, kMaxWheels>* tires) const;
  void housing_impulse(const ElementContext& ctx, const ShaftVec& s, const ShaftVec& sp, Impulses& impulses) const;
  void update_capacities(const ElementContext& ctx, std::span<const double> x);
  bool check_finite(std::span<const double> x);  // false (and error_ set) on a non-finite state
  // Brake torque at the flywheel (combustion - friction incl. its Coulomb part while turning).
  double brake_torque(const ActuatorInputs& in, double omega) const;

  std::string name_;
  std::string error_;
  const Terrain& terrain_;
  BodyIndex chassis_;
  Vec3 crank_axis_B_ = Vec3::UnitX();
  Engine engine_;
  Coolant coolant_;
  std::vector<Tire> tires_;
  std::vector<double> wheel_radius_;  // (wheels) unloaded radius, for the speedometer
  Driveline driveline_;
  double initial_speed_ = 0.0;
  // Workspace (sized at construction).
  double h_ = 0.0;
  ShaftVec tau_last_;
  struct Contact {
    double normal_force = 0.0, radius = 0.0, rolling_resistance = 1.0;
  };
  std::array<Contact, kMaxWheels> contact_last_{};
  std::array<double, kMaxWheels> wheel_resistance_{};
  Impulses impulse_now_, impulse_next_;  // housing impulses applied over this / the next step
  bool have_last_ = false;
};

}  // namespace hudsim::physics::vehicle
