// The vehicle as one force element: powertrain (engine, fuel, clutch, gearbox, axle
// differentials, four-wheel drive, brakes; paper Fig. 5b) and lumped LuGre tires (Eqs 20-22)
// touching a Terrain through a series of discs across each tire's width (Fig. 4).
//
// Continuous states x (integrated with the multibody states):
//   [0, S)            shaft speeds s, rad/s: engine, clutch disc/gearbox input, gearbox output, wheels
//   [S, S + 2W)       bristle deflections (z_x, z_y) per wheel, m
//   [S + 2W]          fuel mass in the tank, kg
// Discrete states (begin_step/end_step): engaged gear and shift timer, clutch/brake/engine
// stick-slip, engine running, diff lock, 4WD.
//
// Driveline. The shafts are coupled by linear constraints A s = 0: the engaged gear
// (s_in = i_g s_out), each driven axle's differential (s_out = i_a (s_L + s_R) / 2: an open
// differential splits torque equally), locked differentials (s_L = s_R) and the friction devices
// that stick (clutch s_e = s_in, a braked or resting wheel s_w = 0, a stopped engine s_e = 0).
// With the inverse shaft inertia M = J^-1 the constrained dynamics is sdot = P tau,
//   P = M - M A^T (A M A^T)^+ A M,
// a linear invariant, so the speeds stay on the constraints. A device that slips applies its
// capacity against its relative speed (direction frozen over the step); at the end of a step it
// sticks when its relative speed crosses zero and the constraint torque it would carry,
// lambda = -(A M A^T)^+ A M tau, is within its capacity; a stuck device slips when |lambda|
// exceeds the capacity. Sticking projects the speeds momentum-conservingly (s - M A^T (A M A^T)^+ A s).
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
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross(), used by physics_element.h inline functions too

#include "dsl/desc_vehicle.h"
#include "physics/physics_element.h"
#include "physics/vehicle/vehicle_lugre.h"
#include "physics/vehicle/vehicle_table.h"
#include "physics/vehicle/vehicle_terrain.h"

namespace hudsim::physics::vehicle {

inline constexpr int kMaxWheels = 8;
inline constexpr int kMaxShafts = 3 + kMaxWheels;
inline constexpr int kMaxRows = 2 + 2 * 4 + 2 + kMaxWheels;  // gear, axles, diff locks, clutch, engine, wheels

using ShaftVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxShafts, 1>;
using ShaftMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxShafts, kMaxShafts>;
using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxRows, kMaxShafts>;
using RowVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxRows, 1>;
using RowSq = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxRows, kMaxRows>;

// What one tire sees and produces at one evaluation.
struct TireEval {
  double normal_force = 0.0;      // N
  Vec3 p_WC = Vec3::Zero();       // contact point (normal-force centroid on the ground)
  Vec3 n_W = Vec3::UnitZ();       // ground normal
  Vec3 ex_W = Vec3::UnitX();      // longitudinal (rolling) direction
  Vec3 ey_W = Vec3::UnitY();      // lateral direction
  Vec3 f_W = Vec3::Zero();        // total contact force on the tire
  double fx = 0.0, fy = 0.0;      // tangential force components, N
  double vr_x = 0.0, vr_y = 0.0;  // slip velocities (ground relative to tread), m/s
  double v_x = 0.0;               // contact-point speed of the carrier along ex, m/s
  double radius = 0.0;            // loaded radius, m
  double spin_torque = 0.0;       // torque of the tire force about the spin axis, N m
  double damping = 0.0;           // d(spin torque)/d(omega), N m s (>= 0, for the implicit scaling)
  double zdot_x = 0.0, zdot_y = 0.0;
  double friction = 1.0, rolling_resistance = 1.0;
};

class VehicleElement final : public ForceElement {
 public:
  // resolve maps a body name of the description to its index (throw for an unknown name).
  // Throws std::invalid_argument with a clear message for an inconsistent description.
  VehicleElement(const dsl::VehicleDesc& desc, const Terrain& terrain,
                 const std::function<BodyIndex(const std::string&)>& resolve, std::string name = "vehicle");

  std::string_view name() const override { return name_; }
  std::size_t state_count() const override { return static_cast<std::size_t>(fuel_index() + 1); }
  void initial_state(std::span<double> x) const override;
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
  void request_start() { crank_ = true; }

  // The first numerical blow-up seen by end_step ("" when none), naming the state.
  const std::string& last_error() const { return error_; }
  // Discrete state, for tests and the plugin.
  int engaged_gear() const { return gear_engaged_ < 0 ? 0 : gears_[static_cast<std::size_t>(gear_engaged_)].number; }
  bool engine_running() const { return running_; }
  bool clutch_stuck() const { return devices_[kClutch].locked; }
  bool wheel_stuck(int w) const { return devices_[kFirstWheel + w].locked; }
  int wheel_count() const { return static_cast<int>(wheels_.size()); }
  int shaft_count() const { return shafts_; }
  int wheel_shaft(int w) const { return 3 + w; }
  int bristle_index(int w) const { return shafts_ + 2 * w; }
  int fuel_index() const { return shafts_ + 2 * static_cast<int>(wheels_.size()); }
  double fuel_density() const { return fuel_density_; }
  double tank_capacity() const { return tank_capacity_; }
  const LuGreParams& lugre(int w) const { return wheels_[static_cast<std::size_t>(w)].lugre; }
  // Engine model pieces (also used by the tests' closed forms).
  double engine_fuel_command(double throttle, double omega_e) const;
  double engine_indicated_torque(double u, double omega_e) const { return u * full_load_(omega_e); }
  double engine_friction_torque(double omega_e) const;  // viscous + quadratic part (Coulomb part is a device)
  double engine_static_friction() const { return engine_f0_; }
  double fuel_rate(double omega_e, double u, double indicated_torque) const;
  // Tire evaluation at the given kinematics (no side effects).
  TireEval evaluate_tire(int w, const ElementContext& ctx, double omega, double z_x, double z_y, double h) const;

 private:
  struct Wheel {
    std::string name;
    BodyIndex body;
    Vec3 p_BC_B;                  // centre in carrier frame (from the carrier's centre of mass)
    Vec3 a_B;                     // spin axis, unit
    double radius, width, inertia;
    int discs;
    double k_disc, c_disc;        // per-disc penalty stiffness and damping
    double rolling_resistance, brake_torque, parking_torque;
    LuGreParams lugre;
  };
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
  // Friction devices: index 0 clutch, 1 engine (rest), 2.. wheels.
  static constexpr int kClutch = 0, kEngine = 1, kFirstWheel = 2;
  struct Device {
    bool locked = false;
    double dir = 0.0;             // slipping direction, frozen over a step
    double capacity = 0.0;        // N m, set at begin_step
  };

  void device_row(int d, RowMat& A, int r) const;  // writes device d's stick constraint into row r
  void build_rows(RowMat& A) const;       // the active constraint rows
  void rebuild_projection();              // P from the active rows
  struct Impulses {
    Vec3 chassis = Vec3::Zero();
    std::array<Vec3, kMaxWheels> wheel{};
    Impulses() { wheel.fill(Vec3::Zero()); }
  };
  // Momentum-conserving projection of the shaft speeds onto the active constraints; the angular
  // impulse the housings must take is added to `impulses`.
  void project_speeds(const ElementContext& ctx, std::span<double> x, Impulses& impulses) const;
  // Constraint torques of the active rows for the shaft torques tau.
  void constraint_torques(const RowMat& A, const ShaftVec& tau, RowVec& lambda) const;
  void shaft_torques(const ElementContext& ctx, std::span<const double> x, ShaftVec& tau, ShaftVec& damping,
                     std::array<TireEval, kMaxWheels>* tires) const;
  double relative_speed(int d, std::span<const double> x) const;
  void update_capacities(const ElementContext& ctx, std::span<const double> x);
  bool check_finite(std::span<const double> x);  // false (and error_ set) on a non-finite state

  std::string name_;
  std::string error_;
  const Terrain& terrain_;
  std::vector<Wheel> wheels_;
  std::vector<Axle> axles_;
  std::vector<Gear> gears_;         // index 0.. ; one of them is neutral
  int neutral_index_ = 0;
  BodyIndex chassis_;
  Vec3 crank_axis_B_ = Vec3::UnitX();
  int shafts_ = 3;
  ShaftVec inv_inertia_;
  ShaftVec inertia_;
  // Engine and fuel.
  Table1 full_load_, throttle_map_;
  Table2 bsfc_, fuel_map_;
  double engine_f0_, engine_f1_, engine_f2_;
  double idle_speed_, idle_gain_, rev_limit_, rev_band_, stall_speed_, start_speed_, starter_torque_;
  double clutch_capacity_;
  double shift_time_;
  double tank_capacity_, fuel_density_, initial_fuel_;
  double eps_;
  double initial_speed_ = 0.0;
  // Discrete state.
  int gear_engaged_ = 0;            // index into gears_ (neutral while shifting)
  int gear_target_ = 0;
  double shift_timer_ = 0.0;
  bool running_ = true, crank_ = false;
  bool diff_lock_ = false, four_wd_ = false;
  std::vector<Device> devices_;
  // Workspace (sized at construction).
  double h_ = 0.0;
  ShaftMat P_;
  RowMat rows_;
  ShaftVec tau_last_;
  struct Contact {
    double normal_force = 0.0, radius = 0.0, rolling_resistance = 1.0;
  };
  std::array<Contact, kMaxWheels> contact_last_{};
  Impulses impulse_now_, impulse_next_;  // housing impulses applied over this / the next step
  bool have_last_ = false;
};

}  // namespace hudsim::physics::vehicle
