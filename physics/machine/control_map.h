// The machine's control map (content: `controls { control <driver control> { servo|valve|vehicle = ... } }`):
// routes each driver control to one actuator input. Built once by the assembly from names; applied
// each step without allocation. Driver controls not routed leave their input at rest (0 / off /
// neutral), so a machine without a `control throttle` route never opens its throttle.
#pragma once

#include <string>
#include <vector>

#include "dsl/desc_controls.h"
#include "physics/physics_element.h"

namespace hudsim::physics {

// The driver controls, in ActuatorInputs' vocabulary (the plugin copies the engine's Controls).
enum class DriverControl : std::uint8_t {
  kSteering, kThrottle, kBrake, kClutch, kLoaderLift, kLoaderTilt, kGear, kParkingBrake, kDiffLock, kFourWheelDrive
};
// Vehicle inputs a route may set (the fields of ActuatorInputs the vehicle element reads).
enum class VehicleInput : std::uint8_t {
  kSteering, kThrottle, kBrake, kClutch, kGear, kParkingBrake, kDiffLock, kFourWheelDrive
};

class ControlMap {
 public:
  struct Route {
    DriverControl control;
    bool to_channel = false;
    int channel = -1;         // to_channel
    VehicleInput input{};     // !to_channel
    double gain = 1.0, dead_zone = 0.0, expo = 0.0;
    std::string describe;     // "loader_lift -> valve lift_valve"
  };

  // Adds a route to a channel (servo, valve) or to a vehicle input. Throws std::invalid_argument for
  // an unknown control or input name.
  void add_channel_route(const dsl::ControlRouteDesc& d, int channel);
  void add_vehicle_route(const dsl::ControlRouteDesc& d);

  // out = the actuator inputs for the driver's controls (out's fields not routed are reset).
  void apply(const ActuatorInputs& driver, ActuatorInputs& out) const;
  const std::vector<Route>& routes() const { return routes_; }
  // The shaped value of a continuous control: gain * curve(dead_zone(u)).
  static double shape(double u, double gain, double dead_zone, double expo);

 private:
  std::vector<Route> routes_;
};

DriverControl driver_control(const std::string& name);  // throws std::invalid_argument

}  // namespace hudsim::physics
