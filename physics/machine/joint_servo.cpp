#include "physics/machine/joint_servo.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hudsim::physics {

JointServo::JointServo(const dsl::JointServoDesc& d, int q_index, int v_index, int channel)
    : name_("servo." + d.name), servo_(d.name), q_(q_index), v_(v_index), channel_(channel), lo_(d.lo), hi_(d.hi), rate_(d.rate),
      k_(d.stiffness), d_(d.damping), max_(d.max_torque) {
  if (!(lo_ <= 0.0 && hi_ >= 0.0 && hi_ > lo_)) throw std::invalid_argument("servo '" + name_ + "': range must contain 0");
  if (!(rate_ > 0.0) || !(k_ >= 0.0) || !(d_ >= 0.0) || !(max_ >= 0.0))
    throw std::invalid_argument("servo '" + name_ + "': rate must be positive, stiffness, damping, max_torque >= 0");
  if (channel_ >= ActuatorInputs::kMaxChannels) throw std::invalid_argument("servo '" + name_ + "': bad input channel");
}

double JointServo::target_of(double u) const {
  u = std::clamp(u, -1.0, 1.0);
  return u >= 0.0 ? u * hi_ : -u * lo_;
}

double JointServo::torque(double target, double q, double qdot) const {
  return std::clamp(k_ * (target - q) - d_ * qdot, -max_, max_);
}

void JointServo::begin_step(const ElementContext& ctx, double h, std::span<double> x) {
  const double u = (ctx.inputs && channel_ >= 0) ? ctx.inputs->channel[static_cast<std::size_t>(channel_)] : 0.0;
  const double goal = target_of(u);
  const double step = rate_ * h;
  x[0] += std::clamp(goal - x[0], -step, step);
}

void JointServo::evaluate(const ElementContext& ctx, std::span<const double> x, std::span<double> xdot, Loads& loads) {
  xdot[0] = 0.0;
  loads.add_joint_force(static_cast<std::size_t>(v_), torque(x[0], ctx.z[static_cast<std::size_t>(q_)],
                                                             ctx.zdot[static_cast<std::size_t>(v_)]));
}

void JointServo::describe_signals(std::vector<ElementSignal>& out) const {
  out.push_back({"target", "rad", "servo target angle"});
  out.push_back({"torque", "N m", "servo torque on the joint"});
}

void JointServo::write_signals(const ElementContext& ctx, std::span<const double> x, std::span<double> out) const {
  out[0] = x[0];
  out[1] = torque(x[0], ctx.z[static_cast<std::size_t>(q_)], ctx.zdot[static_cast<std::size_t>(v_)]);
}

}  // namespace hudsim::physics
