// The driveline (paper Fig. 5b): shafts, clutch, gearbox, axle differentials, four-wheel drive and
// the wheel brakes, as rigid shafts coupled by linear constraints, with friction devices that
// stick or slip.
//
// Shafts s (rad/s): 0 engine, 1 clutch disc / gearbox input, 2 gearbox output, 3 + w wheel w.
//
// Constraints A s = 0: the engaged gear (s_in = i_g s_out), each driven axle's differential
// (s_out = i_a (s_L + s_R) / 2: an open differential splits torque equally), locked differentials
// (s_L = s_R) and the friction devices that stick (clutch s_e = s_in, a braked or resting wheel
// s_w = 0, a stopped engine s_e = 0). With the inverse shaft inertia M = J^-1 the constrained
// dynamics is sdot = P tau,
//   P = M - M A^T (A M A^T)^+ A M,
// a linear invariant, so the speeds stay on the constraints.
//
// Friction devices (index 0 clutch, 1 engine at rest, 2 + w wheel w). A device that slips applies
// its capacity against its relative speed (direction frozen over the step); at the end of a step it
// sticks when its relative speed crosses zero and the constraint torque it would carry,
// lambda = -(A M A^T)^+ A M tau, is within its capacity; a stuck device slips when |lambda| exceeds
// the capacity. Sticking projects the speeds momentum-conservingly (s+ = s - M A^T (A M A^T)^+ A s);
// the owner is told the jump so that the housings can take the angular impulse.
//
// Stiffness. sdot = (I + h P C)^-1 P tau with C the tire damping per shaft that an explicit step
// cannot take (vehicle_element.h). No allocation after construction.
#pragma once

#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "dsl/desc_vehicle.h"
#include "physics/physics_element.h"

namespace hudsim::physics::vehicle {

inline constexpr int kMaxWheels = 8;
inline constexpr int kMaxShafts = 3 + kMaxWheels;
inline constexpr int kMaxRows = 2 + 2 * 4 + 2 + kMaxWheels;  // gear, axles, diff locks, clutch, engine, wheels

using ShaftVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxShafts, 1>;
using ShaftMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxShafts, kMaxShafts>;
using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxRows, kMaxShafts>;
using RowVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxRows, 1>;
using RowSq = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxRows, kMaxRows>;

// What the driveline needs from its owner during the discrete updates.
class DrivelineHost {
 public:
  // Shaft torques at the current state (engine, tires, slipping devices).
  virtual void shaft_torques(ShaftVec& tau) const = 0;
  // The speeds jumped from s_before to s_after (a projection); the housings take the impulse.
  virtual void speeds_jumped(const ShaftVec& s_before, const ShaftVec& s_after) = 0;

 protected:
  ~DrivelineHost() = default;
};

class Driveline {
 public:
  static constexpr int kClutch = 0, kEngine = 1, kFirstWheel = 2;

  Driveline() = default;
  // Validates clutch, gearbox and axles (std::invalid_argument starting with `where`); the wheels
  // (inertia, brakes) are taken as validated by make_tire().
  Driveline(const dsl::VehicleDesc& desc, double engine_inertia, const std::string& where);

  int shaft_count() const { return shafts_; }
  static int wheel_shaft(int w) { return 3 + w; }
  double inertia(int i) const { return inertia_(i); }
  double epsilon() const { return eps_; }

  // Discrete state, for signals and tests.
  int engaged_gear() const { return gears_[static_cast<std::size_t>(gear_engaged_)].number; }
  int selected_gear() const { return gears_[static_cast<std::size_t>(gear_target_)].number; }
  bool locked(int device) const { return devices_[static_cast<std::size_t>(device)].locked; }
  // Speedometer: the mean of the first always-driven axle's wheel speeds times their radii.
  double ground_speed(std::span<const double> s, std::span<const double> wheel_radius) const;

  // Initial speeds: engine and clutch disc at `engine_speed` (neutral), gearbox output from the
  // wheels' speeds (already in s) through the always-driven axle.
  void initial_speeds(std::span<double> s, double engine_speed) const;
  // Locks (v == 0) or frees all wheel devices before the start.
  void set_wheels_resting(bool resting);

  // begin_step, in order: select() the gear and drive modes from the driver's inputs (true when the
  // constraints changed), set_capacities(), then begin_step_devices().
  bool select(const ActuatorInputs& in, double h);
  // Device capacities: clutch from the pedal, engine rest friction, and per wheel the brake plus
  // the rolling-resistance torque wheel_resistance[w] (N m). A running engine cannot be held.
  void set_capacities(const ActuatorInputs& in, bool engine_running, double engine_static_friction,
                      std::span<const double> wheel_resistance);
  // Releases devices that cannot hold; projects if the constraints changed; resting devices try to
  // stick; slipping ones freeze their direction.
  void begin_step_devices(bool changed, bool engine_running, std::span<double> s, DrivelineHost& host);
  // end_step after set_capacities(): overloaded stuck devices slip (worst first), slipping devices
  // whose relative speed crossed zero stick if they can hold, the speeds are projected onto the
  // constraints. tau: the shaft torques of the last evaluation.
  void end_step_devices(const ShaftVec& tau, bool engine_running, std::span<double> s, DrivelineHost& host);

  // The slipping devices' torques (capacity against the frozen slip direction), added to tau.
  void add_slip_torques(ShaftVec& tau) const;
  // Shaft accelerations, linearly implicit in the per-shaft damping: (I + h P C) sdot = P tau.
  void accelerations(const ShaftVec& tau, const ShaftVec& damping, double h, ShaftVec& sdot) const;

 private:
  struct Axle {
    int left, right;              // wheel indices
    dsl::AxleDesc::Drive drive;
    double final_drive;
    bool lockable;
  };
  struct Gear {
    int number;
    double ratio;
  };
  struct Device {
    bool locked = false;
    double dir = 0.0;             // slipping direction, frozen over a step
    double capacity = 0.0;        // N m, set by set_capacities()
  };

  void device_row(int d, RowMat& A, int r) const;  // writes device d's stick constraint into row r
  void build_rows(RowMat& A) const;                 // the active constraint rows
  void rebuild_projection();                        // P from the active rows
  void project(std::span<double> s, DrivelineHost& host) const;
  void constraint_torques(const RowMat& A, const ShaftVec& tau, RowVec& lambda) const;
  double relative_speed(int d, std::span<const double> s) const;
  int locked_count() const;
  void try_stick(int d, const ShaftVec& tau, std::span<double> x, DrivelineHost& host);

  int shafts_ = 3;
  ShaftVec inertia_, inv_inertia_;
  std::vector<Axle> axles_;
  std::vector<Gear> gears_;         // one of them is neutral
  int neutral_index_ = 0;
  double clutch_capacity_ = 0.0;
  double shift_time_ = 0.0;
  double eps_ = 1e-3;
  std::vector<double> brake_torque_, parking_torque_;  // (wheels) N m
  // Discrete state.
  int gear_engaged_ = 0;            // index into gears_ (neutral while shifting)
  int gear_target_ = 0;
  double shift_timer_ = 0.0;
  bool diff_lock_ = false, four_wd_ = false;
  std::vector<Device> devices_;
  // The projector of the active constraints.
  ShaftMat P_;
  RowMat rows_;
};

}  // namespace hudsim::physics::vehicle
