// Typed description of engine, fuel, clutch, gearbox, differential, brakes, tires.
// Plain data in SI units, filled by the vehicle schema loader in dsl/.
// The power transmission follows the paper's Fig. 5b: engine -> clutch -> gearbox -> (transfer)
// -> axle differentials -> wheels; the hydraulic pump is driven by the engine.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "dsl/desc_mechanism.h"  // SourceRef

namespace hudsim::dsl {

// y(x), piecewise linear, x strictly increasing, clamped outside the range.
struct Table1Desc {
  std::vector<double> x;
  std::vector<double> y;
};

// v(x, y) on a grid, bilinear, both axes strictly increasing, clamped outside; v is row-major
// (v[i * y.size() + j] belongs to x[i], y[j]).
struct Table2Desc {
  std::vector<double> x;
  std::vector<double> y;
  std::vector<double> v;
};

struct EngineDesc {
  Table1Desc full_load_torque;       // N m vs engine speed (rad/s)
  Table1Desc throttle_map;           // fuel command (0..1) vs pedal (0..1); empty = identity
  double inertia = 1.5;              // kg m^2 (crank, flywheel, clutch pressure plate)
  double friction_static = 20.0;     // N m, Coulomb part of the motoring friction (also the stiction of a stopped engine)
  double friction_viscous = 0.12;    // N m s/rad
  double friction_quadratic = 0.0;   // N m s^2/rad^2
  double idle_speed = 83.78;         // rad/s (800 rpm): the idle governor holds it
  double idle_gain = 0.2;            // fuel command per rad/s below idle (proportional governor)
  double rev_limit = 246.1;          // rad/s (2350 rpm): fuel is cut to 0 at this speed
  double rev_limit_band = 5.24;      // rad/s: the cut ramps linearly over this band below rev_limit
  double stall_speed = 31.4;         // rad/s (300 rpm): a running engine below it stops
  double start_speed = 41.9;         // rad/s (400 rpm): a cranked engine fires above it
  double starter_torque = 150.0;     // N m while cranking
};

// Lumped coolant thermal model (physics/vehicle/vehicle_coolant.h, where the defaults are reasoned).
struct CoolingDesc {
  double thermal_mass = 1.8e5;          // J/K: coolant (~25 L) plus the engine block taking part (~150 kg iron)
  double ambient_temperature = 293.15;  // K (20 C)
  double initial_temperature = 293.15;  // K: coolant at the start (a cold engine)
  double heating_value = 42.6e6;        // J/kg: lower heating value of the fuel (diesel)
  double coolant_share = 0.3;           // share of the loss (fuel power - brake power) into the coolant
  double thermostat_open = 355.15;      // K (82 C): the thermostat starts to open
  double thermostat_full = 368.15;      // K (95 C): fully open
  double thermostat_leak = 0.05;        // opening below thermostat_open (bypass), 0..1
  double radiator_conductance = 1500.0; // W/K: radiator, thermostat fully open, fan at fan_speed
  double fan_speed = 230.4;             // rad/s (2200 rpm): engine speed of radiator_conductance
  double ram_share = 0.2;               // share of the radiator conductance with the fan at rest
  double hull_conductance = 20.0;       // W/K: block and hoses to the ambient air
  double radiator_scale = 1.0;          // 1 clean radiator .. 0 blocked (a breakdown)
};

struct FuelDesc {
  double tank_capacity = 0.180;      // m^3
  double density = 835.0;            // kg/m^3
  double initial_level = 1.0;        // fraction of the capacity at the start
  // Exactly one of the two maps: brake-specific consumption (kg/J) vs (speed rad/s, torque N m)
  // applied to the indicated torque, or a fuel mass rate (kg/s) vs (speed rad/s, fuel command 0..1).
  Table2Desc bsfc;                   // kg/J  (1 g/kWh = 2.7778e-10 kg/J)
  Table2Desc fuel_rate;              // kg/s
};

struct ClutchDesc {
  double capacity = 1000.0;          // N m friction torque with the pedal released
  double input_inertia = 0.08;       // kg m^2: clutch disc and gearbox input shaft
};

struct GearDesc {
  std::string name;                  // "R", "N", "1", ...
  int number = 0;                    // -1 reverse, 0 neutral, 1..n forward
  double ratio = 0.0;                // input speed / output speed (negative for reverse, 0 for neutral)
};

struct GearboxDesc {
  std::vector<GearDesc> gears;       // must hold a neutral (ratio 0)
  double shift_time = 0.25;          // s of torque interruption per shift
  double output_inertia = 0.5;       // kg m^2: output shaft, transfer and propeller shafts
};

struct WheelDesc {
  std::string name;                  // "front_left", ...
  std::string body;                  // the body that carries the wheel (axle, steering pivot)
  std::array<double, 3> center{0, 0, 0};  // wheel centre in the carrier's body frame, m (VehicleElement takes it
                                          // from the centre of mass: physics/machine converts)
  std::array<double, 3> axis{0, 1, 0};    // spin axis in the carrier's body frame (points to the left)
  double radius = 0.8;               // m
  double width = 0.5;                // m
  int discs = 5;                     // discs across the width (the paper's Fig. 4)
  double inertia = 60.0;             // kg m^2 about the spin axis
  double vertical_stiffness = 4.0e5; // N/m of the whole tire (shared by its discs)
  double vertical_damping = 8.0e3;   // N s/m of the whole tire
  double rolling_resistance = 0.03;  // coefficient: rolling-resistance torque = f Fn r
  double brake_torque = 12000.0;     // N m service brake at full pedal
  double parking_torque = 0.0;       // N m parking brake
  // Lumped LuGre (paper Eqs 20-22; normalised parameters of Canudas-de-Wit & Tsiotras 1999).
  double sigma0 = 40.0;              // 1/m
  double sigma1 = 4.9487;            // s/m
  double sigma2 = 0.0018;            // s/m
  double mu_c = 0.5;
  double mu_s = 0.9;
  double v_s = 12.5;                 // m/s Stribeck velocity
  double contact_length = 0.25;      // m
  double kappa = -1.0;               // 1/m, patch term kappa R |omega| z; < 0: 2 / contact_length
  double lateral_stiffness_scale = 1.0;  // sigma0 lateral = scale * sigma0
  SourceRef where;                   // the wheel entry (its `body` is checked by the machine's assembly)
};

struct AxleDesc {
  std::string name;
  std::string left;                  // wheel names
  std::string right;
  enum class Drive { always, four_wheel_drive, never } drive = Drive::always;
  double final_drive = 10.0;         // transmission output speed / axle (carrier) speed
  bool lockable = true;              // the driver's diff lock acts on it
};

struct VehicleDesc {
  std::string chassis;               // body holding engine and gearbox housings (their reactions)
  SourceRef where;                   // the vehicle block (its `chassis` is checked by the machine's assembly)
  std::array<double, 3> crank_axis{1, 0, 0};  // engine and gearbox shaft axis in the chassis frame
  EngineDesc engine;
  FuelDesc fuel;
  CoolingDesc cooling;
  ClutchDesc clutch;
  GearboxDesc gearbox;
  std::vector<WheelDesc> wheels;
  std::vector<AxleDesc> axles;
  double shaft_speed_epsilon = 1e-3; // rad/s: below it a friction device may stick
  bool empty() const { return wheels.empty(); }
};

}  // namespace hudsim::dsl
