#include "physics/plugin/physics_plugin.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/engine_hash.h"

namespace hudsim::physics {

void MachinePlugin::load(const dsl::MachineDesc& desc, const dsl::WorldDesc& world) {
  try {
    machine_ = assemble_machine(desc, world);
  } catch (const MachineError& e) {
    throw std::runtime_error(e.what());
  }
  gear_min_ = gear_max_ = 0;
  for (const auto& g : desc.vehicle.gearbox.gears) gear_min_ = std::min(gear_min_, g.number), gear_max_ = std::max(gear_max_, g.number);
}

void MachinePlugin::register_signals(engine::SignalBus& bus) {
  const Machine& mc = *machine_;
  const Model& m = mc.model;
  published_.clear();
  for (const Joint& j : m.joints) {
    if (j.nq != 1 || j.nv != 1) continue;
    const bool linear = j.type == JointType::kPrismatic;
    published_.push_back({bus.add({"joint." + j.name + ".position", linear ? "m" : "rad", "joint coordinate"}),
                          j.q_start, Published::kPosition});
    published_.push_back({bus.add({"joint." + j.name + ".velocity", linear ? "m/s" : "rad/s", "joint velocity"}),
                          j.v_start, Published::kVelocity});
  }
  energy_ = bus.add({"mechanism.energy", "J", "kinetic + potential energy (gravity, springs, elements)"});
  closure_ = bus.add({"mechanism.closure_error", "m", "norm of the loop-closure equations Phi"});
  // The machine's measured sensors under their catalogue names (SI); an element signal of the same
  // name is left to the sensor that reads it.
  const SensorSet* sensors = mc.sensors.get();
  auto is_sensor = [&](const std::string& n) {
    if (!sensors) return false;
    const int i = sensors->index(n);
    return i >= 0 && sensors->measured(static_cast<std::size_t>(i));
  };
  for (std::size_t i = 0; i < mc.signals.size(); ++i)
    if (!is_sensor(mc.signals[i].name))
      published_.push_back({bus.add({mc.signals[i].name, mc.signals[i].unit, mc.signals[i].doc}), static_cast<int>(i),
                            Published::kElement});
  if (sensors)
    for (std::size_t i = 0; i < sensors->size(); ++i) {
      if (!sensors->measured(i)) continue;  // declared only: another system publishes it
      const auto* d = mc.sensors_desc.find(sensors->name(i));
      published_.push_back({bus.add({sensors->name(i), d ? d->dim.si_unit() : "1", d ? d->doc : ""}), static_cast<int>(i),
                            Published::kSensor});
    }
}

void MachinePlugin::apply_controls(const engine::Controls& c) {
  ActuatorInputs in = machine_->driver;
  in.steering = c.steering;
  in.throttle = c.throttle;
  in.brake = c.brake;
  in.clutch = c.clutch;
  in.loader_lift = c.loader_lift;
  in.loader_tilt = c.loader_tilt;
  if (c.gear_select != engine::Controls::kKeepGear) in.gear = std::clamp(c.gear_select, gear_min_, gear_max_);
  if (c.gear_up) in.gear = std::min(in.gear + 1, gear_max_);
  if (c.gear_down) in.gear = std::max(in.gear - 1, gear_min_);
  in.parking_brake = c.parking_brake;
  in.diff_lock = c.diff_lock;
  in.four_wheel_drive = c.four_wheel_drive;
  set_driver_controls(*machine_, in);
}

engine::StepStatus MachinePlugin::step(double h) {
  const Model& m = machine_->model;
  // The step size is part of the model (stiffness, penalty and Newton settings are tuned to it).
  if (std::abs(h - m.h) > 1e-12 * m.h)
    return {false, "the engine steps at h = " + std::to_string(h) + " s but the machine '" + machine_->name +
                       "' is built for h = " + std::to_string(m.h) + " s"};
  const Status status = step_machine(*machine_);
  if (!status.ok()) return {false, describe_failure(*machine_, status)};
  return {};
}

void MachinePlugin::publish_signals(engine::SignalBus& bus) const {
  Machine& mc = *machine_;
  for (const Published& p : published_) {
    switch (p.kind) {
      case Published::kPosition: bus.set(p.id, mc.state.q[p.index]); break;
      case Published::kVelocity: bus.set(p.id, mc.state.v[p.index]); break;
      case Published::kElement: bus.set(p.id, mc.signal_values[static_cast<std::size_t>(p.index)]); break;
      case Published::kSensor: bus.set(p.id, mc.sensors->value(static_cast<std::size_t>(p.index))); break;
    }
  }
  bus.set(energy_, mechanical_energy(mc.model, mc.state, mc.ws));  // leaves the kinematics current
  closure_terms(mc.model, mc.ws);
  bus.set(closure_, closure_norm(mc.model, mc.ws));
}

void MachinePlugin::poses(std::vector<engine::Pose>& out) const {
  const Model& m = machine_->model;
  Workspace& ws = machine_->ws;
  fwd_position_base_to_tip(m, machine_->state.q.data(), ws);
  out.resize(static_cast<std::size_t>(m.body_count() - 1));
  for (int b = 1; b < m.body_count(); ++b) {
    const BodyKinematics& k = ws.body[b];
    engine::Pose& p = out[b - 1];
    p.body = static_cast<std::uint32_t>(b);
    // The drawn frame is the author's body frame: its origin is the centre of mass minus the offset.
    const Vec3 p_WBo = k.p_WBcm - k.R_WB * m.bodies[b].p_BoBcm_B;
    const Eigen::Quaterniond q_WB(k.R_WB);
    for (int i = 0; i < 3; ++i) p.position[i] = p_WBo[i];
    p.orientation[0] = q_WB.w(), p.orientation[1] = q_WB.x(), p.orientation[2] = q_WB.y(), p.orientation[3] = q_WB.z();
  }
}

std::uint64_t MachinePlugin::state_hash() const {
  const State& s = machine_->state;
  engine::StateHasher h;
  h.add(s.t);
  h.add(static_cast<std::int64_t>(s.steps));
  h.add(std::span<const double>(s.q));
  h.add(std::span<const double>(s.v));
  h.add(std::span<const double>(s.x));
  h.add(std::span<const double>(s.lambda));
  return h.value();
}

}  // namespace hudsim::physics
