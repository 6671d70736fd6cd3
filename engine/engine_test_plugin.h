// The engine's test plugin: a point-mass cart on a straight level track, NOT the tractor.
// It exists so the engine's tests and the main job can run the whole loop (controls -> plugin step ->
// signals -> hash) until the real physics plugin (physics/plugin/) lands. It ignores the machine and
// world descriptions. Its physics is kept deliberately trivial and is integrated exactly:
//
//   m dv/dt = F_drive - c v - sgn(v) R          while moving
//   F_drive = throttle (1 - clutch) F_gear      (negative in reverse, 0 in neutral)
//   R       = c_rr m g + brake F_brake (+ F_brake with the parking brake)   Coulomb resistance
// At rest the cart stays at rest while |F_drive| <= R. With sgn(v) fixed the equation is linear,
// so each step is the closed form v(t) = v_inf + (v0 - v_inf) exp(-c t / m), split where v crosses 0.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "engine/engine_plugin.h"

namespace hudsim::engine {

struct CartParams {
  double mass = 3000.0;            // kg
  double gravity = 9.81;           // m/s^2
  double rolling_coeff = 0.02;     // 1: rolling resistance coefficient c_rr
  double damping = 150.0;          // N s/m: linear drag c
  double brake_force = 30000.0;    // N at full brake
  double drive_force[5] = {9000.0, 0.0, 12000.0, 8000.0, 5000.0};  // N at full throttle; gears -1, 0, 1, 2, 3
  double engine_ratio[5] = {60.0, 0.0, 60.0, 40.0, 27.0};          // rad/s of engine per m/s; gears -1..3
  double idle_speed = 84.0;        // rad/s (about 800 rpm)
  double max_engine_speed = 250.0; // rad/s
  static constexpr int kMinGear = -1;
  static constexpr int kMaxGear = 3;
};

class EngineTestCart final : public PhysicsPlugin {
 public:
  static constexpr std::string_view kName = "engine-test-cart";
  explicit EngineTestCart(CartParams params = {});

  std::string_view name() const override { return kName; }
  void load(const dsl::MachineDesc& machine, const dsl::WorldDesc& world) override;
  void register_signals(SignalBus& bus) override;
  void apply_controls(const Controls& controls) override;
  StepStatus step(double h) override;
  void publish_signals(SignalBus& bus) const override;
  void poses(std::vector<Pose>& out) const override;
  double time() const override;
  std::uint64_t state_hash() const override;

  // State, for tests.
  double position() const { return x_; }
  double speed() const { return v_; }
  int gear() const { return gear_; }
  double drive_force() const;
  double resistance() const;
  double engine_speed() const;
  const CartParams& params() const { return p_; }

 private:
  CartParams p_;
  // State.
  double x_ = 0.0;         // m
  double v_ = 0.0;         // m/s
  double a_ = 0.0;         // m/s^2, mean over the last step
  double odometer_ = 0.0;  // m travelled
  int gear_ = 0;
  std::int64_t steps_ = 0;
  double t_ = 0.0;         // s: steps_ * h while h is constant
  double h_ = 0.0;         // the step size used so far
  // Inputs applied for the next step.
  double throttle_ = 0.0, brake_ = 0.0, clutch_ = 0.0;
  bool parking_ = false;
  // Signal slots.
  SignalId sig_x_, sig_v_, sig_a_, sig_odo_, sig_engine_, sig_gear_, sig_drive_;
};

}  // namespace hudsim::engine
