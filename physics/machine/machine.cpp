#include "physics/machine/machine.h"

#include <fmt/format.h>

#include <cmath>

#include "physics/contact/contact_mechanism.h"
#include "physics/contact/contact_model.h"
#include "physics/machine/machine_placement.h"
#include "physics/machine/terrain_heightfield.h"
#include "physics/multibody/mb_assembly.h"
#include "physics/multibody/mb_build.h"
#include "physics/multibody/mb_kinematics.h"
#include "physics/multibody/mb_forces.h"
#include "physics/multibody/mb_step.h"
#include "physics/physics_build_error.h"

namespace hudsim::physics {

namespace {

// "file:line:col: " of an entry, or "file: " when the entry has no position.
std::string at(const std::string& file, const dsl::SourceRef& w) {
  if (w.line > 0) return fmt::format("{}:{}:{}: ", w.file.empty() ? file : w.file, w.line, w.column);
  return file + ": ";
}

// The pieces assemble_machine() builds, one function per section of the machine file.
struct Assembly {
  const dsl::MachineDesc& desc;
  const dsl::WorldDesc& world;
  Machine& m;
  std::vector<std::shared_ptr<ForceElement>> elements;
  int next_channel = 0;
  bool to_step = true;  // false: built to be checked (check_machine), then dropped

  const std::string& file() const { return desc.source_file; }
  [[noreturn]] void fail(const std::string& message) const { throw MachineError(file() + ": " + message); }

  BodyIndex body(const std::string& name) const {
    if (name.empty() || name == "ground" || name == "world") return kGround;
    const int b = m.model.find_body(name);
    return BodyIndex{b};
  }
  Vec3 com(BodyIndex b) const { return b.value > 0 ? m.model.bodies[b.value].p_BoBcm_B : Vec3::Zero(); }

  // The channel a route gives a servo or valve (one per actuator, shared by its routes).
  int channel_for(dsl::ControlRouteDesc::Target target, const std::string& name, std::vector<std::string>& owners) {
    const std::string key = std::to_string(static_cast<int>(target)) + ":" + name;
    for (std::size_t i = 0; i < owners.size(); ++i)
      if (owners[i] == key) return static_cast<int>(i);
    if (next_channel >= ActuatorInputs::kMaxChannels)
      fail(fmt::format("more than {} servo and valve inputs in the control map", ActuatorInputs::kMaxChannels));
    owners.push_back(key);
    return next_channel++;
  }

  void mechanism() {
    if (desc.mechanism.empty()) fail("the machine has no mechanism (bodies and joints)");
    try {
      m.model = build_model(desc.mechanism);
    } catch (const BuildError&) {
      throw;
    } catch (const std::invalid_argument& e) {
      const std::string msg = e.what();
      throw MachineError(msg.find(".machine:") != std::string::npos ? msg : file() + ": " + msg);
    }
  }

  void ground() {
    try {
      m.terrain = std::shared_ptr<const vehicle::Terrain>(vehicle::make_terrain(world.terrain));
    } catch (const BuildError&) {
      throw;
    } catch (const std::exception& e) {
      throw MachineError(world.source_file + ": terrain: " + e.what());
    }
  }

  // The world's sand field, dug by the machine's bucket (if it has one). A machine with a bucket in a
  // world without sand gets an empty one-cell field, so its sand signals and sensors exist (reading 0).
  void sand_field() {
    dsl::SandFieldDesc none;
    none.present = true;
    none.x_min = none.y_min = 0.0;
    none.x_max = none.y_max = none.cell;
    const dsl::SandFieldDesc& field = world.sand.present ? world.sand : none;
    if (!world.sand.present && !desc.bucket.present) return;
    const dsl::BucketDesc* tool = desc.bucket.present ? &desc.bucket : nullptr;
    BodyIndex b;
    if (tool) {
      b = body(tool->body);
      if (!b.valid() || b == kGround)
        throw build_error(tool->where, "body", "bucket: unknown body '" + tool->body + "'", "E046");
    }
    try {
      sand::SandModel sm = sand::make_sand_model(field, world, tool, b, tool ? com(b) : Vec3::Zero(), m.model.h, m.terrain);
      sand::FieldState fs = sand::make_field_state(sm, field, world.source_file);
      m.sand = std::make_shared<sand::SandElement>(std::move(sm), std::move(fs));
    } catch (const BuildError&) {
      throw;
    } catch (const std::invalid_argument& e) {
      const std::string msg = e.what();
      throw MachineError(msg.find(".world:") != std::string::npos ? msg : at(world.source_file, world.sand.where) + msg);
    }
    elements.push_back(m.sand);
  }

  // The bucket's payload estimate: the lift cylinders' pressures and the boom and carrier joints.
  void sand_scale() {
    const dsl::BucketDesc& d = desc.bucket;
    if (!m.sand || !d.present || d.lift_cylinders.empty()) return;
    sand::ScaleModel s;
    s.present = true;
    s.gravity = world.gravity;
    auto joint = [&](const std::string& n, const char* key) -> const Joint& {
      const int j = m.model.find_joint(n);
      if (j < 0) throw build_error(d.where, key, "bucket: unknown tree joint '" + n + "'", "E046");
      const Joint& jt = m.model.joints[static_cast<std::size_t>(j)];
      if (jt.type != JointType::kRevolute) throw build_error(d.where, key, "bucket: joint '" + n + "' is not revolute", "E046");
      return jt;
    };
    const Joint& boom = joint(d.boom_joint, "boom");
    const Joint& carrier = joint(d.carrier_joint, "carrier");
    s.boom_parent = BodyIndex{boom.parent}, s.boom_child = BodyIndex{boom.child};
    s.pivot_B = boom.p_CcmM_C;
    s.axis_parent_B = boom.R_PF.col(2);
    s.boom_q = boom.q_start, s.boom_v = boom.v_start;
    s.carrier_body = BodyIndex{carrier.child};
    s.carrier_B = carrier.p_CcmM_C;
    s.window_lo = d.weigh_from, s.window_hi = d.weigh_to;
    s.rate_lo = d.weigh_rate_lo, s.rate_hi = d.weigh_rate_hi;
    for (const auto& name : d.lift_cylinders) {
      const dsl::HydraulicCylinderDesc* c = nullptr;
      for (const auto& x : desc.hydraulics.cylinders)
        if (x.name == name) c = &x;
      if (!c) throw build_error(d.where, "lift", "bucket: unknown cylinder '" + name + "' in `lift`", "E046");
      sand::ScaleModel::Cylinder sc;
      sc.base_body = body(c->body_a), sc.eye_body = body(c->body_b);
      for (int k = 0; k < 3; ++k) {
        sc.base_B[k] = c->point_a[static_cast<std::size_t>(k)] - com(sc.base_body)[k];
        sc.eye_B[k] = c->point_b[static_cast<std::size_t>(k)] - com(sc.eye_body)[k];
      }
      constexpr double kPi = 3.14159265358979323846;
      sc.area_a = kPi / 4 * c->bore * c->bore;
      sc.area_b = sc.area_a - kPi / 4 * c->rod * c->rod;
      sc.signal_pa = m.find_signal("hydraulics." + name + ".pressure_a");
      sc.signal_pb = m.find_signal("hydraulics." + name + ".pressure_b");
      if (sc.signal_pa < 0 || sc.signal_pb < 0)
        throw build_error(d.where, "lift", "bucket: no pressure signals for cylinder '" + name + "'", "E046");
      s.cylinders.push_back(sc);
    }
    m.sand->set_scale(std::move(s));
    update_signals(m);
  }

  // Valves routed by the control map read an input channel instead of a fixed driver input.
  void hydraulics(std::vector<std::string>& owners) {
    if (desc.hydraulics.empty()) return;
    dsl::HydraulicsDesc h = desc.hydraulics;
    for (const auto& r : desc.controls.routes) {
      if (r.target != dsl::ControlRouteDesc::Target::kValve) continue;
      dsl::HydraulicDirectionalValveDesc* valve = nullptr;
      for (auto& v : h.directional_valves)
        if (v.name == r.name) valve = &v;
      if (!valve)
        throw build_error(r.where, "valve", "control '" + r.control + "': unknown valve '" + r.name + "'", "E046");
      valve->input = dsl::HydraulicDirectionalValveDesc::Input::kChannel;
      valve->channel = channel_for(r.target, r.name, owners);
    }
    // The cylinders' bodies are the mechanism's: checked here, at the key that names them.
    for (const auto& c : h.cylinders) {
      const dsl::SourceRef where{c.where.file, c.where.line, c.where.column};
      for (const auto& [key, name] : {std::pair{"base", &c.body_a}, std::pair{"eye", &c.body_b}})
        if (!body(*name).valid())
          throw build_error(where, key, fmt::format("cylinder '{}': unknown body '{}'", c.name, *name), "E046");
    }
    try {
      auto model = hydraulics::compile_hydraulics(
          h, [&](std::string_view n) { return body(std::string(n)); }, [&](BodyIndex b) { return com(b); });
      m.hydraulics = std::make_shared<hydraulics::HydraulicCircuit>(std::move(model), "hydraulics");
    } catch (const std::exception& e) {
      throw MachineError(file() + ": hydraulics: " + e.what());
    }
    elements.push_back(m.hydraulics);
  }

  // Wheel centres are authored in the carrier's body frame; the element takes them from its centre of mass.
  void vehicle() {
    if (desc.vehicle.empty()) return;
    dsl::VehicleDesc v = desc.vehicle;
    if (!body(v.chassis).valid())
      throw build_error(v.where, "chassis", fmt::format("vehicle: unknown body '{}'", v.chassis), "E046");
    for (auto& w : v.wheels) {
      const BodyIndex b = body(w.body);
      if (!b.valid()) throw build_error(w.where, "body", fmt::format("wheel '{}': unknown body '{}'", w.name, w.body), "E046");
      const Vec3 c = com(b);
      for (int i = 0; i < 3; ++i) w.center[static_cast<std::size_t>(i)] -= c[i];
    }
    try {
      m.vehicle = std::make_shared<vehicle::VehicleElement>(
          v, *m.terrain,
          [&](const std::string& n) {
            const BodyIndex b = body(n);
            if (!b.valid()) throw std::invalid_argument("unknown body '" + n + "'");
            return b;
          },
          "vehicle");
    } catch (const std::exception& e) {
      throw MachineError(file() + ": vehicle: " + e.what());
    }
    elements.insert(elements.begin(), m.vehicle);  // first: it writes the engine speed others read
  }

  void servos(std::vector<std::string>& owners) {
    for (const auto& s : desc.controls.servos) {
      const int j = m.model.find_joint(s.joint);
      if (j < 0) throw build_error(s.where, "joint", "servo '" + s.name + "': unknown tree joint '" + s.joint + "'", "E046");
      const Joint& jt = m.model.joints[static_cast<std::size_t>(j)];
      if (jt.type != JointType::kRevolute)
        throw build_error(s.where, "joint",
                          "servo '" + s.name + "': joint '" + s.joint + "' is a " + joint_type_name(jt.type) +
                              "; a servo drives a revolute joint",
                          "E046");
      int channel = -1;
      for (const auto& r : desc.controls.routes)
        if (r.target == dsl::ControlRouteDesc::Target::kServo && r.name == s.name) channel = channel_for(r.target, r.name, owners);
      auto servo = std::make_shared<JointServo>(s, jt.q_start, jt.v_start, channel);
      m.servos.push_back(servo);
      elements.push_back(servo);
    }
  }

  void contact() {
    const dsl::ContactDesc& c = desc.contact;
    if (c.empty() && c.visuals.empty()) return;
    try {
      contact::ContactModel cm = contact::compile_contact(c, contact::contact_bodies(m.model));
      m.visuals = cm.visuals;
      if (c.empty()) return;
      m.contact = std::make_shared<contact::ContactElement>(std::move(cm), std::make_shared<TerrainHeightField>(m.terrain));
    } catch (const std::exception& e) {
      throw MachineError(file() + ": contact: " + e.what());
    }
    elements.push_back(m.contact);
  }

  void control_map() {
    for (const auto& r : desc.controls.routes) {
      try {
        if (r.target == dsl::ControlRouteDesc::Target::kVehicle) {
          if (!m.vehicle) throw std::invalid_argument("the machine has no vehicle section");
          m.controls.add_vehicle_route(r);
          continue;
        }
        const bool servo = r.target == dsl::ControlRouteDesc::Target::kServo;
        int channel = -1;
        if (servo) {
          for (const auto& s : m.servos)
            if (s->servo_name() == r.name) channel = s->channel();
          if (channel < 0) throw std::invalid_argument("unknown servo '" + r.name + "'");
        } else {
          for (const auto& v : m.hydraulics->model().valve)
            if (v.name == r.name) channel = v.channel;
        }
        m.controls.add_channel_route(r, channel);
      } catch (const std::invalid_argument& e) {
        const char* key = r.target == dsl::ControlRouteDesc::Target::kVehicle ? "vehicle"
                          : r.target == dsl::ControlRouteDesc::Target::kServo ? "servo"
                                                                               : "valve";
        throw build_error(r.where, key, "control '" + r.control + "': " + e.what(), "E046");
      }
    }
  }

  // The loops cannot be closed: the error points at the cut joint, with the joints the assembly
  // kept at their initial values as notes (their `position` is the usual culprit).
  [[noreturn]] void assembly_failed(const AssemblyResult& a) const {
    dsl::BuildFinding f;
    f.code = "E043";
    f.file = file();
    f.message = a.message;
    for (const auto& j : desc.mechanism.joints) {
      if (j.name == a.cut_joint) f.where = j.where;
      if (j.locked_for_assembly && !j.cut)
        f.notes.push_back({j.where, "position", "joint '" + j.name + "' is locked at this initial position"});
    }
    f.help = "the initial assembly solves the loop-closure equations with the locked joints held; check the link "
             "lengths, the attachment points and the locked positions";
    throw BuildError(std::move(f));
  }

  void finish() {
    Model& model = m.model;
    set_elements(model, elements);
    m.state = make_state(model);
    m.ws = to_step ? make_workspace(model) : make_kinematics_workspace(model);
    if (m.terrain) place_machine(model, m.state, world.start, *m.terrain);
    const AssemblyResult a = assemble(model, m.state, m.ws);
    if (!a.ok) assembly_failed(a);
    // Signals of every element, "<element>.<signal>".
    std::vector<ElementSignal> local;
    m.signal_start.push_back(0);
    for (const auto& e : model.elements) {
      local.clear();
      e->describe_signals(local);
      const std::string prefix = std::string(e->name()) + ".";
      for (auto& s : local) {
        if (s.name.rfind(prefix, 0) != 0) s.name = prefix + s.name;
        m.signals.push_back(s);
      }
      m.signal_start.push_back(m.signals.size());
    }
    m.signal_values.assign(m.signals.size(), 0.0);
    update_signals(m);
  }

  // Sensors name bodies, joint coordinates and element signals; an element signal may be named with
  // or without its element's prefix (engine.speed or vehicle.engine.speed).
  void sensors() {
    SensorResolver r = model_resolver(m.model, m.signals);
    r.element_signal = [this](std::string_view n) {
      const int exact = m.find_signal(n);
      if (exact >= 0) return exact;
      for (const auto& e : m.model.elements) {
        const int i = m.find_signal(std::string(e->name()) + "." + std::string(n));
        if (i >= 0) return i;
      }
      return -1;
    };
    try {
      m.sensors = std::make_unique<SensorSet>(desc.sensors, r, m.model.h, 0);
      m.sensors_desc = desc.sensors;
    } catch (const std::invalid_argument& e) {
      const std::string msg = e.what();
      throw MachineError(msg.find(".machine:") != std::string::npos ? msg : file() + ": sensors: " + msg);
    }
    m.sensors->reset(sensor_inputs(m));
  }
};

}  // namespace

void check_world(const dsl::WorldDesc& world) {
  const dsl::MachineDesc none;
  Machine m;
  Assembly a{none, world, m, {}, 0};
  a.ground();
  a.sand_field();
}

int Machine::find_signal(std::string_view n) const {
  for (std::size_t i = 0; i < signals.size(); ++i)
    if (signals[i].name == n) return static_cast<int>(i);
  return -1;
}

namespace {

// The machine file's sections in its order: mechanism, the world's ground and sand field,
// hydraulics, vehicle, actuators, contact, controls, the bucket's scale, sensors.
std::unique_ptr<Machine> assemble(const dsl::MachineDesc& desc, const dsl::WorldDesc& world, bool to_step) {
  auto m = std::make_unique<Machine>();
  m->name = desc.name;
  m->source_file = desc.source_file;
  Assembly a{desc, world, *m, {}, 0, to_step};
  std::vector<std::string> channel_owners;
  a.mechanism();
  a.ground();
  a.sand_field();
  a.hydraulics(channel_owners);
  a.vehicle();
  a.servos(channel_owners);
  a.contact();
  a.control_map();
  a.finish();
  a.sand_scale();
  a.sensors();
  return m;
}

}  // namespace

std::unique_ptr<Machine> assemble_machine(const dsl::MachineDesc& desc, const dsl::WorldDesc& world) {
  return assemble(desc, world, true);
}

void check_machine(const dsl::MachineDesc& desc, const dsl::WorldDesc& world) { assemble(desc, world, false); }

void set_driver_controls(Machine& m, const ActuatorInputs& driver) { m.driver = driver; }

Status step_machine(Machine& m) {
  m.controls.apply(m.driver, m.ws.inputs);
  const Status s = step(m.model, m.state, m.ws);
  if (!s.ok()) return s;
  update_signals(m);
  if (m.sensors) m.sensors->sample(sensor_inputs(m));
  return s;
}

SensorInputs sensor_inputs(const Machine& m) {
  SensorInputs in;
  in.t = m.state.t;
  in.h = m.model.h;
  in.bodies = std::span<const BodyKinematics>(m.ws.body.data(), m.ws.body.size());
  in.q = m.state.q;
  in.v = m.state.v;
  in.element_signals = m.signal_values;
  in.gravity = m.model.gravity_W;
  return in;
}

std::string describe_failure(const Machine& m, const Status& s) {
  std::string msg = describe(m.model, s);
  if (m.vehicle && !m.vehicle->last_error().empty()) msg += "; vehicle: " + m.vehicle->last_error();
  if (m.sand && !m.sand->step_failure().empty()) msg += "; " + std::string(m.sand->step_failure());
  if (m.contact) {
    const std::string c = m.contact->failure();
    if (!c.empty()) msg += "; contact: " + c;
  }
  return msg;
}

void update_signals(Machine& m) {
  const Model& model = m.model;
  fwd_position_base_to_tip(model, m.state.q.data(), m.ws);
  fwd_velocity_base_to_tip(model, m.state.v.data(), m.ws);
  const ElementContext ctx = element_context(model, m.state.t, m.state.q.data(), m.state.v.data(), m.ws);
  for (std::size_t e = 0; e < model.elements.size(); ++e) {
    const std::size_t n = model.elements[e]->state_count();
    const std::span<const double> x(m.state.x.data() + model.element_state_start[e], n);
    const std::size_t b = m.signal_start[e], k = m.signal_start[e + 1] - b;
    if (k) model.elements[e]->write_signals(ctx, x, std::span<double>(m.signal_values.data() + b, k));
    if (model.elements[e] == m.sand) m.sand_signal_start = b;
  }
  // The payload estimate reads the other elements' signals (the cylinders' pressures).
  if (m.sand) m.sand->update_scale(ctx, m.signal_values, std::span<double>(m.signal_values.data() + m.sand_signal_start + 9, 2));
}

}  // namespace hudsim::physics
