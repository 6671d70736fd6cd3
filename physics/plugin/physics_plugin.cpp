#include "physics/plugin/physics_plugin.h"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

#include "engine/engine_hash.h"

namespace hudsim::physics {

void MechanismPlugin::load(const dsl::MachineDesc& machine, const dsl::WorldDesc& world) {
  const char* pending = !machine.hydraulics.empty() ? "hydraulics"
                        : !machine.vehicle.empty()  ? "vehicle"
                        : !machine.contact.empty()  ? "contact"
                                                    : nullptr;
  if (pending)
    throw std::runtime_error(machine.source_file + ": the physics plugin assembles mechanisms only so far; the '" +
                             pending + "' section is not yet part of a running machine");
  model_ = std::make_unique<Model>(build_model(machine.mechanism));
  state_ = make_state(*model_);
  ws_ = make_workspace(*model_);
  const AssemblyResult assembled = assemble(*model_, state_, ws_);
  if (!assembled.ok) throw std::runtime_error(machine.source_file + ": " + assembled.message);
}

void MechanismPlugin::register_signals(engine::SignalBus& bus) {
  const Model& m = *model_;
  published_.clear();
  for (const Joint& j : m.joints) {
    if (j.nq != 1 || j.nv != 1) continue;
    const bool linear = j.type == JointType::kPrismatic;
    published_.push_back({bus.add({"joint." + j.name + ".position", linear ? "m" : "rad", "joint coordinate"}),
                          j.q_start, false});
    published_.push_back({bus.add({"joint." + j.name + ".velocity", linear ? "m/s" : "rad/s", "joint velocity"}),
                          j.v_start, true});
  }
  energy_ = bus.add({"mechanism.energy", "J", "kinetic + potential energy (gravity, springs, elements)"});
  closure_ = bus.add({"mechanism.closure_error", "m", "norm of the loop-closure equations Phi"});
}

void MechanismPlugin::apply_controls(const engine::Controls& c) {
  ActuatorInputs& in = ws_.inputs;
  in.steering = c.steering;
  in.throttle = c.throttle;
  in.brake = c.brake;
  in.clutch = c.clutch;
  in.loader_lift = c.loader_lift;
  in.loader_tilt = c.loader_tilt;
  if (c.gear_select != engine::Controls::kKeepGear) in.gear = c.gear_select;
  in.parking_brake = c.parking_brake;
  in.diff_lock = c.diff_lock;
  in.four_wheel_drive = c.four_wheel_drive;
}

engine::StepStatus MechanismPlugin::step(double h) {
  // The step size is part of the model (stiffness, penalty and Newton settings are tuned to it).
  if (std::abs(h - model_->h) > 1e-12 * model_->h)
    return {false, "the engine steps at h = " + std::to_string(h) + " s but the mechanism '" + model_->name +
                       "' is built for h = " + std::to_string(model_->h) + " s"};
  const Status status = physics::step(*model_, state_, ws_);
  if (!status.ok()) return {false, describe(*model_, status)};
  return {};
}

void MechanismPlugin::publish_signals(engine::SignalBus& bus) const {
  for (const Published& p : published_) bus.set(p.id, p.velocity ? state_.v[p.index] : state_.q[p.index]);
  bus.set(energy_, mechanical_energy(*model_, state_, ws_));  // leaves the kinematics current
  closure_terms(*model_, ws_);
  bus.set(closure_, closure_norm(*model_, ws_));
}

void MechanismPlugin::poses(std::vector<engine::Pose>& out) const {
  const Model& m = *model_;
  fwd_position_base_to_tip(m, state_.q.data(), ws_);
  out.resize(static_cast<std::size_t>(m.body_count() - 1));
  for (int b = 1; b < m.body_count(); ++b) {
    const BodyKinematics& k = ws_.body[b];
    engine::Pose& p = out[b - 1];
    p.body = static_cast<std::uint32_t>(b);
    // The drawn frame is the author's body frame: its origin is the centre of mass minus the offset.
    const Vec3 p_WBo = k.p_WBcm - k.R_WB * m.bodies[b].p_BoBcm_B;
    const Eigen::Quaterniond q_WB(k.R_WB);
    for (int i = 0; i < 3; ++i) p.position[i] = p_WBo[i];
    p.orientation[0] = q_WB.w(), p.orientation[1] = q_WB.x(), p.orientation[2] = q_WB.y(), p.orientation[3] = q_WB.z();
  }
}

std::uint64_t MechanismPlugin::state_hash() const {
  engine::StateHasher h;
  h.add(state_.t);
  h.add(static_cast<std::int64_t>(state_.steps));
  h.add(std::span<const double>(state_.q));
  h.add(std::span<const double>(state_.v));
  h.add(std::span<const double>(state_.x));
  h.add(std::span<const double>(state_.lambda));
  return h.value();
}

}  // namespace hudsim::physics
