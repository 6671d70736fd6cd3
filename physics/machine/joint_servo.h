// A position servo on a one-coordinate tree joint (the steering: orbital valve + steering
// cylinder seen from the steering wheel). Its command u in [-1, 1] comes from an actuator input
// channel (the machine's control map) and maps piecewise linearly to a target: -1 -> lo, 0 -> 0,
// +1 -> hi. The target moves towards the command at most `rate` per second (updated once per step,
// held within it); the joint gets tau = clamp(K (target - q) - D qdot, -max, max).
// State x = [target] (advanced in begin_step, xdot = 0), so it is part of the state hash.
#pragma once

#include <string>

#include "dsl/desc_controls.h"
#include "physics/physics_element.h"

namespace hudsim::physics {

class JointServo final : public ForceElement {
 public:
  // q_index / v_index: the joint's coordinate in z and zdot; channel: ActuatorInputs::channel.
  JointServo(const dsl::JointServoDesc& desc, int q_index, int v_index, int channel);

  std::string_view name() const override { return name_; }
  std::size_t state_count() const override { return 1; }
  void initial_state(std::span<double> x) const override { x[0] = 0.0; }
  void evaluate(const ElementContext& ctx, std::span<const double> x, std::span<double> xdot, Loads& loads) override;
  void begin_step(const ElementContext& ctx, double h, std::span<double> x) override;
  void describe_signals(std::vector<ElementSignal>& out) const override;
  void write_signals(const ElementContext& ctx, std::span<const double> x, std::span<double> out) const override;

  // The target for a command u (clamped to [-1, 1]).
  double target_of(double u) const;
  double torque(double target, double q, double qdot) const;
  int channel() const { return channel_; }
  const std::string& servo_name() const { return servo_; }  // as in content; name() is "servo.<name>"

 private:
  std::string name_, servo_;
  int q_, v_, channel_;
  double lo_, hi_, rate_, k_, d_, max_;
};

}  // namespace hudsim::physics
