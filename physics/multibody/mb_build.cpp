#include "physics/multibody/mb_build.h"

#include <cmath>
#include <stdexcept>
#include <string_view>

#include "dsl/name_index.h"
#include "physics/physics_build_error.h"

namespace hudsim::physics {

namespace {
Vec3 vec(const dsl::Vec3d& a) { return Vec3(a[0], a[1], a[2]); }
Mat3 mat(const dsl::Mat3d& a) {
  Mat3 M;
  M << a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7], a[8];
  return M;
}
std::string where(const dsl::SourceRef& w) {
  if (w.file.empty() && w.line == 0) return "";
  return w.file + ":" + std::to_string(w.line) + ":" + std::to_string(w.column) + ": ";
}
// The name of what is built, "joint 'j1'", for a message: written only when there is one.
std::string who(const char* what, const std::string& name) { return std::string(what) + " '" + name + "'"; }
ModelBuilder::Frame frame(const dsl::FrameDesc& f, const std::string& joint) {
  const auto& e = f.orientation;
  const double n = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2] + e[3] * e[3]);
  if (!(n > 1e-12))
    throw std::invalid_argument(who("joint", joint) + ": frame orientation (Euler parameters) must not be zero");
  const Quat qt(e[0] / n, e[1] / n, e[2] / n, e[3] / n);
  return ModelBuilder::Frame{vec(f.position), qt.toRotationMatrix()};
}
// A refusal of the ModelBuilder located in the description: the entry of its first body, joint or
// spring at the key it names; the other names (the rest of a loop) become notes at their entries.
BuildError located(const dsl::MechanismDesc& d, const ModelError& e) {
  auto where_of = [&](const std::string& name) -> dsl::SourceRef {
    switch (e.subject) {
      case ModelError::Subject::kBody:
        for (const auto& b : d.bodies)
          if (b.name == name) return b.where;
        break;
      case ModelError::Subject::kJoint:
        for (const auto& j : d.joints)
          if (j.name == name) return j.where;
        break;
      case ModelError::Subject::kSpring:
        for (const auto& s : d.springs)
          if (s.name == name) return s.where;
        break;
    }
    return {};
  };
  dsl::BuildFinding f;
  f.code = e.names.size() > 1 || e.key == "parent" ? "E042" : "E041";
  f.where = e.names.empty() ? dsl::SourceRef{} : where_of(e.names.front());
  f.key = e.key;
  f.message = e.what();
  const char* what = e.subject == ModelError::Subject::kBody ? "body" : e.subject == ModelError::Subject::kJoint ? "joint" : "spring";
  for (std::size_t i = 1; i < e.names.size(); ++i)
    f.notes.push_back({where_of(e.names[i]), e.key, std::string(what) + " '" + e.names[i] + "' is part of it"});
  return BuildError(std::move(f));
}

JointType type(dsl::JointType t) {
  switch (t) {
    case dsl::JointType::kRevolute: return JointType::kRevolute;
    case dsl::JointType::kPrismatic: return JointType::kPrismatic;
    case dsl::JointType::kCylindrical: return JointType::kCylindrical;
    case dsl::JointType::kUniversal: return JointType::kUniversal;
    case dsl::JointType::kSpherical: return JointType::kSpherical;
    case dsl::JointType::kPlanar: return JointType::kPlanar;
    case dsl::JointType::kFixed: return JointType::kFixed;
    case dsl::JointType::kFloating: return JointType::kFloating;
  }
  return JointType::kFixed;
}
}  // namespace

Model build_model(const dsl::MechanismDesc& d) {
  if (d.loop_method == dsl::LoopMethod::kAli3p && d.integrator != dsl::IntegratorType::kTrapezoidal)
    throw std::invalid_argument(where(d.loop_closure_where) +
                                "loop_closure = ali3p needs integrator = trapezoidal (the solver has no ALI3-P with "
                                "rk4); with rk4 use lagrange or penalty");
  ModelBuilder b(d.name.empty() ? "mechanism" : d.name);
  b.reserve(d.bodies.size(), d.joints.size());
  // Body name -> index in d.bodies (the first declaration; the builder's index is one more).
  auto body_name = [&](std::size_t i) -> std::string_view { return d.bodies[i].name; };
  dsl::NameIndex index_of(d.bodies.size());
  for (std::size_t i = 0; i < d.bodies.size(); ++i) index_of.insert(d.bodies[i].name, i, body_name);
  // `what` and `owner` name the entry in the message ("joint 'j1': unknown body 'b9'").
  auto body = [&](const std::string& name, const dsl::SourceRef& w, const char* what, const std::string& owner) {
    if (name.empty() || name == "ground" || name == "world") return 0;
    if (const std::size_t i = index_of.find(name, body_name); i != dsl::NameIndex::kAbsent) return static_cast<int>(i) + 1;
    throw std::invalid_argument(where(w) + who(what, owner) + ": unknown body '" + name + "'");
  };
  for (const auto& bd : d.bodies) {
    try {
      b.add_body(bd.name, bd.mass, vec(bd.com), mat(bd.inertia));
    } catch (const ModelError& e) {
      throw located(d, e);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(where(bd.where) + e.what());
    }
  }
  for (const auto& jd : d.joints) {
    try {
      const int p = body(jd.parent, jd.where, "joint", jd.name), c = body(jd.child, jd.where, "joint", jd.name);
      if (jd.cut)
        b.add_cut_joint(jd.name, type(jd.type), p, frame(jd.frame_on_parent, jd.name), c,
                        frame(jd.frame_on_child, jd.name));
      else
        b.add_joint(jd.name, type(jd.type), p, frame(jd.frame_on_parent, jd.name), c, frame(jd.frame_on_child, jd.name),
                    jd.initial_position, jd.initial_velocity, jd.locked_for_assembly);
    } catch (const ModelError& e) {
      throw located(d, e);
    } catch (const std::invalid_argument& e) {
      const std::string msg = e.what(), at = where(jd.where);
      throw std::invalid_argument(!at.empty() && msg.rfind(at, 0) == 0 ? msg : at + msg);
    }
  }
  for (const auto& s : d.springs) {
    try {
      b.add_spring(s.name, body(s.body_a, s.where, "spring", s.name), vec(s.point_a),
                   body(s.body_b, s.where, "spring", s.name), vec(s.point_b), s.stiffness, s.damping, s.rest_length);
    } catch (const ModelError& e) {
      throw located(d, e);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(where(s.where) + e.what());
    }
  }
  for (const auto& f : d.joint_forces) b.add_joint_force(f.name, f.joint, f.coordinate, f.value);
  for (const auto& l : d.point_loads) {
    const int bi = body(l.body, l.where, "load", l.name);
    if (bi == 0) throw std::invalid_argument(where(l.where) + "load '" + l.name + "': cannot load the ground");
    b.add_point_load(l.name, bi, vec(l.point), vec(l.force), vec(l.torque));
  }
  b.set_gravity(vec(d.gravity));
  b.set_integrator(d.integrator == dsl::IntegratorType::kRk4 ? Integrator::kRk4 : Integrator::kTrapezoidal);
  const LoopMethod loop = d.loop_method == dsl::LoopMethod::kAli3p      ? LoopMethod::kAli3p
                          : d.loop_method == dsl::LoopMethod::kLagrange ? LoopMethod::kLagrange
                                                                        : LoopMethod::kPenalty;
  b.set_loop(loop, d.penalty_alpha,
             d.penalty_xi, d.penalty_omega);
  b.set_step(d.step);
  b.set_newton(d.max_newton_iterations, d.newton_tolerance);
  try {
    return b.build();
  } catch (const ModelError& e) {
    throw located(d, e);
  }
}

}  // namespace hudsim::physics
