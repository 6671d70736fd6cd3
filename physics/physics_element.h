// The generic force-element interface: hydraulics, tires, powertrain, contact and sand plug into
// the multibody solver through it. See physics/NOTATION.md for the frame-annotated names.
//
// At every evaluation of the equations of motion (every integrator stage) the solver
//   1. fills the kinematics of every body (BodyKinematics, world frame),
//   2. resets the Coupling sums and calls couple() of every element in model order: each publishes
//      what other elements need from it, computed from its own states x and the kinematics only
//      (the powertrain its engine speed, the hydraulic pump adds its load torque),
//   3. calls evaluate() of every element in model order: an element reads kinematics, its own
//      internal states x and the Coupling of this same evaluation, adds loads (forces at points,
//      torques, joint forces) and writes xdot,
//   4. folds the loads into the generalized forces of Eq (9).
// Steps 2-3 make the coupling independent of the model order and free of lag: the engine sees the
// pump torque of the same stage. The solver also runs step 2 before begin_step(), so the discrete
// updates see the coupling of the state at the start of the step.
// Internal states x (bristle deflections, pressures, spool positions, engine speed, fuel, ...) are
// advanced by the integrator together with the multibody states. An element whose states are too
// stiff for the step may instead advance them itself in begin_step()/end_step() (e.g. linearly
// implicit pressures) and report them with state_count() == 0.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace hudsim::physics {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;

// Strong index of a body in the model (0 = ground, bodies numbered parent-before-child).
struct BodyIndex {
  std::int32_t value = -1;
  constexpr bool valid() const { return value >= 0; }
  friend constexpr bool operator==(BodyIndex, BodyIndex) = default;
};
inline constexpr BodyIndex kGround{0};

// Kinematics of body B in the world frame W (Z form of the semi-recursive formulation).
struct BodyKinematics {
  Vec3 p_WBcm = Vec3::Zero();     // position of the centre of mass (body frame origin)
  Mat3 R_WB = Mat3::Identity();   // rotation, body to world
  Vec3 v_WO = Vec3::Zero();       // velocity of the body point that coincides with the world origin
  Vec3 w_WB = Vec3::Zero();       // angular velocity

  Vec3 point_position(const Vec3& p_BcmP_B) const { return p_WBcm + R_WB * p_BcmP_B; }
  Vec3 point_velocity(const Vec3& p_WP) const { return v_WO + w_WB.cross(p_WP); }
};

// The driver's inputs as the physics sees them (copied from engine::Controls by the plugin).
struct ActuatorInputs {
  double steering = 0.0;     // -1 .. 1
  double throttle = 0.0;     // 0 .. 1
  double brake = 0.0;        // 0 .. 1
  double clutch = 0.0;       // 0 engaged .. 1 disengaged
  double loader_lift = 0.0;  // -1 .. 1 spool reference
  double loader_tilt = 0.0;  // -1 .. 1 spool reference
  int gear = 0;              // requested gear: -1 reverse, 0 neutral, 1..n
  bool parking_brake = false;
  bool diff_lock = false;
  bool four_wheel_drive = true;
  // Actuator input channels set by the machine's control map (content: `controls { control ... }`):
  // a servo or a valve declared in content reads the channel the assembly gave it.
  static constexpr int kMaxChannels = 16;
  std::array<double, kMaxChannels> channel{};
};

// Scalars that elements exchange within one evaluation. reset() and the couple() pass fill it before
// any evaluate() (see the top of this file); evaluate() only reads it.
struct Coupling {
  double engine_speed = 0.0;        // rad/s, published by the powertrain
  double engine_load_torque = 0.0;  // N m, the sum over consumers (hydraulic pump), read by the powertrain
  // Start of a coupling pass: the sums are zeroed (published values are overwritten by their owner).
  void reset() { engine_load_torque = 0.0; }
};

// What an element sees during evaluate().
struct ElementContext {
  double t = 0.0;
  std::span<const BodyKinematics> bodies;   // indexed by BodyIndex::value (0 = ground)
  std::span<const double> z;                // tree joint coordinates
  std::span<const double> zdot;             // tree joint velocities
  const ActuatorInputs* inputs = nullptr;
  Coupling* coupling = nullptr;
};

// Loads accumulated by the elements: per body the wrench about the world origin [f; n_O]
// (what the Z-form equations need: a force f at point P adds [f; P x f]) and generalized forces
// on tree joint coordinates.
class Loads {
 public:
  void resize(std::size_t bodies, std::size_t coordinates) {
    wrench_.assign(bodies, Vec6::Zero());
    joint_.assign(coordinates, 0.0);
  }
  void clear() {
    for (auto& w : wrench_) w.setZero();
    for (auto& q : joint_) q = 0.0;
  }
  // A force f_W (world) applied at the world point p_WP of body b.
  void add_force_at(BodyIndex b, const Vec3& f_W, const Vec3& p_WP) {
    Vec6& w = wrench_[static_cast<std::size_t>(b.value)];
    w.head<3>() += f_W;
    w.tail<3>() += p_WP.cross(f_W);
  }
  // A pure torque t_W (world) on body b.
  void add_torque(BodyIndex b, const Vec3& t_W) { wrench_[static_cast<std::size_t>(b.value)].tail<3>() += t_W; }
  // Equal and opposite force between two body points (action on a at p_WA, reaction on b at p_WB).
  void add_force_between(BodyIndex a, const Vec3& p_WA, BodyIndex b, const Vec3& p_WB, const Vec3& f_on_a_W) {
    add_force_at(a, f_on_a_W, p_WA);
    add_force_at(b, -f_on_a_W, p_WB);
  }
  // A generalized force on tree joint coordinate i (a motor torque on a revolute, a force on a prismatic).
  void add_joint_force(std::size_t i, double f) { joint_[i] += f; }

  std::span<const Vec6> wrenches() const { return wrench_; }
  std::span<const double> joint_forces() const { return joint_; }

 private:
  std::vector<Vec6> wrench_;
  std::vector<double> joint_;
};

struct ElementSignal {
  std::string name;  // e.g. "hydraulics.lift.pressure_a"
  std::string unit;  // SI unit of the value ("Pa", "m", "m^3/s", "rad/s", "1")
  std::string doc;
};

class ForceElement {
 public:
  virtual ~ForceElement() = default;
  virtual std::string_view name() const = 0;

  // Internal continuous states advanced by the integrator with the multibody states.
  virtual std::size_t state_count() const { return 0; }
  virtual void initial_state(std::span<double> x) const {}

  // The coupling pass (see the top of this file): publishes into ctx.coupling what other elements
  // read, from this element's states x and the kinematics of ctx; consumers add to the sums.
  // Called before every evaluation and before begin_step(); must not allocate. Default: nothing.
  virtual void couple(const ElementContext& ctx, std::span<const double> x) {}

  // Adds this element's loads and writes the derivatives of its states. Called at every stage;
  // must not allocate. May be called several times with different states within one step.
  virtual void evaluate(const ElementContext& ctx, std::span<const double> x, std::span<double> xdot,
                        Loads& loads) = 0;

  // Once per step, before and after the integration of the step (discrete updates, gear shifts,
  // sub-stepped or linearly implicit stiff states, sand cutting). Default: nothing.
  virtual void begin_step(const ElementContext& ctx, double h, std::span<double> x) {}
  virtual void end_step(const ElementContext& ctx, double h, std::span<double> x) {}

  // A failure the element detected in begin_step() or end_step() (an implicit solve that did not
  // converge, a numerical blow-up), as a message naming the element and what failed; empty when
  // none. physics::step checks it after the hooks and fails the step with Status::kElementFailed
  // naming the element, and describe() prints the message. The element clears it at its next
  // begin_step(). Must not allocate while empty.
  virtual std::string_view step_failure() const { return {}; }

  // Published values (described once at load, written after each step).
  virtual void describe_signals(std::vector<ElementSignal>& out) const {}
  virtual void write_signals(const ElementContext& ctx, std::span<const double> x, std::span<double> out) const {}

  // Energy stored in the element (springs, compressed oil), for energy-balance checks. Default 0.
  virtual double stored_energy(const ElementContext& ctx, std::span<const double> x) const { return 0.0; }
};

}  // namespace hudsim::physics
