// The machine's mechanism: bodies, joints (tree and cut), springs, joint torques, point loads,
// gravity, integrator, loop-closure method and step. Lowers into MechanismDesc (dsl/desc_mechanism.h).
//
//   mechanism {
//     gravity = (0, -9.81, 0) m/s^2   integrator = rk4   loop_closure = penalty   step = 1.3 ms
//     body crank { mass = 1 kg  com = (0.15, 0, 0) m  inertia = (0, 0.0075, 0.0075) kg m^2 }
//     joint crank_pivot revolute { parent = ground  child = crank  position = [90 deg]  locked = on }
//     joint close revolute { parent = coupler  child = rocker  parent_at = (1, 0, 0) m
//                            child_at = (0.8, 0, 0) m  cut = on }
//   }
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <fmt/format.h>


#include "dsl/dsl.h"
#include "dsl/name_index.h"

namespace hudsim::dsl {
namespace {

const Section body_section{
    "body",
    "A rigid body. Its frame is the author's; the centre of mass and the inertia are given in it.",
    {
        prop("mass", number(dims::mass).at_least(0.0), "mass").required(),
        prop("com", vec(3, dims::length), "centre of mass in the body frame").defaults("(0, 0, 0) m"),
        prop("inertia", vec(3, dims::inertia), "principal moments Ixx, Iyy, Izz about the centre of mass, body axes")
            .required(),
        prop("products", vec(3, dims::inertia), "products of inertia Ixy, Ixz, Iyz").defaults("(0, 0, 0) kg m^2"),
    }};

const Section joint_section{
    "joint",
    "A joint between a frame F on the parent and a frame M on the child. F's z axis is the joint axis "
    "(revolute, prismatic, cylindrical; the planar joint's normal; the universal's first axis is F's x).",
    {
        prop("parent", name(), "parent body (ground for the world)").required(),
        prop("child", name(), "child body").required(),
        prop("parent_at", vec(3, dims::length), "origin of F in the parent's frame").defaults("(0, 0, 0) m"),
        prop("parent_axis", vec(3), "z axis of F in the parent's frame").defaults("(0, 0, 1)"),
        prop("parent_ref", vec(3), "direction of F's x axis (projected normal to the axis)").defaults("(0, 0, 0)"),
        prop("child_at", vec(3, dims::length), "origin of M in the child's frame").defaults("(0, 0, 0) m"),
        prop("child_axis", vec(3), "z axis of M in the child's frame").defaults("(0, 0, 1)"),
        prop("child_ref", vec(3), "direction of M's x axis").defaults("(0, 0, 0)"),
        prop("position", list_of(any_quantity()),
             "initial joint coordinates (angles, lengths; Euler parameters for spherical/floating)")
            .defaults("[]"),
        prop("velocity", list_of(any_quantity()), "initial joint velocities").defaults("[]"),
        prop("cut", boolean(), "a cut joint: closes a loop by constraint equations").defaults("off"),
        prop("locked", boolean(), "kept at its initial position by the initial assembly of the loops").defaults("off"),
    }};

const Section spring_section{
    "spring",
    "A linear spring-damper between two body points.",
    {
        prop("a", name(), "first body (ground allowed)").required(),
        prop("a_at", vec(3, dims::length), "attachment point on a, in a's frame").defaults("(0, 0, 0) m"),
        prop("b", name(), "second body").required(),
        prop("b_at", vec(3, dims::length), "attachment point on b, in b's frame").defaults("(0, 0, 0) m"),
        prop("stiffness", number(dims::stiffness).at_least(0.0), "stiffness").required(),
        prop("damping", number(dims::damping).at_least(0.0), "damping").defaults("0 N s/m"),
        prop("rest_length", number(dims::length).at_least(0.0), "rest length").required(),
    }};

const Section torque_section{
    "torque",
    "A constant generalized force on a tree joint coordinate (a motor torque, a prismatic force).",
    {
        prop("joint", name(), "tree joint").required(),
        prop("coordinate", integer().at_least(0.0), "coordinate of the joint (0 = first)").defaults("0"),
        prop("value", any_quantity(), "torque (N m) or force (N)").required(),
    }};

const Section load_section{
    "load",
    "A constant force at a body point and/or a torque, in world axes.",
    {
        prop("body", name(), "loaded body").required(),
        prop("at", vec(3, dims::length), "point in the body frame").defaults("(0, 0, 0) m"),
        prop("force", vec(3, dims::force), "force, world axes").defaults("(0, 0, 0) N"),
        prop("torque", vec(3, dims::torque), "torque, world axes").defaults("(0, 0, 0) N m"),
    }};

const Section penalty_section{
    "penalty",
    "Loop-closure parameters (penalty and ALI3-P).",
    {
        prop("alpha", number().at_least(0.0), "penalty factor (0 = scale with the masses and the step)").defaults("0"),
        prop("xi", number().at_least(0.0), "damping ratio of the constraint stabilisation").defaults("1"),
        prop("omega", number(dims::angular_velocity).at_least(0.0), "natural frequency of the stabilisation")
            .defaults("10 rad/s"),
    }};

const Section mechanism_section{
    "mechanism",
    "Bodies, joints, force elements and the solver settings of the multibody model.",
    {
        prop("gravity", vec(3, dims::acceleration), "gravity, world axes").defaults("(0, 0, -9.81) m/s^2"),
        prop("integrator", one_of({"rk4", "trapezoidal"}), "time integrator").defaults("rk4"),
        prop("loop_closure", one_of({"penalty", "ali3p", "lagrange"}),
             "loop-closure method: penalty, ALI3-P (trapezoidal), or Lagrange multipliers with Baumgarte terms")
            .defaults("penalty"),
        prop("step", number(dims::time).between(1e-7, 1.0), "integration step").defaults("1.3 ms"),
        prop("newton_iterations", integer().between(1, 1000), "maximum Newton iterations (trapezoidal)").defaults("20"),
        prop("newton_tolerance", number().at_least(1e-16),
             "stop test of the trapezoidal rule's iterations, relative: the position correction h^2/4 |da| "
             "at most this times the step's displacement h |v| + h^2/4 |a| (or at most 1e-4 of the step's "
             "truncation error h^2/12 |a_{n+1} - a_n|, whichever is larger)")
            .defaults("1e-10"),
        block("penalty", {}, penalty_section, "loop-closure parameters"),
        block("body", {label("name", name(), "body name")}, body_section, "a rigid body").many(),
        block("joint",
              {label("name", name(), "joint name"),
               label("type", one_of({"revolute", "prismatic", "cylindrical", "universal", "spherical", "planar",
                                     "fixed", "floating"}),
                     "joint type")},
              joint_section, "a joint")
            .many(),
        block("spring", {label("name", name(), "spring name")}, spring_section, "a spring-damper").many(),
        block("torque", {label("name", name(), "name")}, torque_section, "a joint torque or force").many(),
        block("load", {label("name", name(), "name")}, load_section, "a point force / torque").many(),
    }};

// A 3-tuple value as Block::vector reads it (a component that is not a number reads 0; absent
// components are 0), without the vector: lowering 20,000 bodies and joints reads 100,000 of them.
Vec3d vec3(const Block& b, std::string_view key) {
  Vec3d v{0, 0, 0};
  const Expr* x = b.expr(key);
  if (x && x->kind == ExprKind::Tuple)
    for (std::size_t i = 0; i < 3 && i < x->args.size(); ++i)
      v[i] = x->args[i].kind == ExprKind::Number ? x->args[i].number : 0.0;
  return v;
}

// A name value as Block::text reads it, without the copy.
std::string_view text_view(const Block& b, std::string_view key) {
  const Expr* x = b.expr(key);
  return x && (x->kind == ExprKind::String || x->kind == ExprKind::Name || x->kind == ExprKind::Bool)
             ? std::string_view(x->text)
             : std::string_view();
}

SourceRef where(const Block& b) { return source_ref(b); }

// The location of an entry (the block's own when the entry is absent).
SourceRef where_entry(const Block& b, std::string_view key) {
  SourceRef r;
  const SourceRange range = b.where(key);
  const SourceFile& f = b.session().sources.file(range.file);
  r.file = f.path;
  f.line_col(range.begin, r.line, r.column);
  return r;
}

std::vector<double> numbers(const Block& b, std::string_view key) {
  std::vector<double> out;
  const Expr* x = b.expr(key);
  if (x && (x->kind == ExprKind::List || x->kind == ExprKind::Tuple))
    for (const Expr& a : x->args) out.push_back(a.kind == ExprKind::Neg && !a.args.empty() ? -a.args[0].number : a.number);
  return out;
}

// Frame orientation: z along `axis`, x along `ref` projected (any perpendicular when ref is zero).
bool frame(const Block& b, std::string_view at, std::string_view axis, std::string_view ref, FrameDesc& f) {
  f.position = vec3(b, at);
  const Vec3d z3 = vec3(b, axis), x3 = vec3(b, ref);
  Eigen::Vector3d z(z3[0], z3[1], z3[2]), x(x3[0], x3[1], x3[2]);
  if (z.norm() < 1e-12) {
    b.error(b.where(axis), "the joint axis must not be zero");
    return false;
  }
  z.normalize();
  Eigen::Matrix3d R = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), z).toRotationMatrix();
  x -= z * z.dot(x);
  if (x.norm() > 1e-9) {
    x.normalize();
    R.col(0) = x;
    R.col(1) = z.cross(x);
    R.col(2) = z;
  }
  const Eigen::Quaterniond q(R);
  f.orientation = {q.w(), q.x(), q.y(), q.z()};
  return true;
}

void lower_mechanism(Block& root, MachineDesc& machine) {
  Block mech = root.child("mechanism");
  if (!mech.present()) return;
  MechanismDesc& d = machine.mechanism;
  d.name = machine.name;
  d.gravity = vec3(mech, "gravity");
  d.integrator = mech.text("integrator") == "trapezoidal" ? IntegratorType::kTrapezoidal : IntegratorType::kRk4;
  const std::string loop = mech.text("loop_closure");
  d.loop_method = loop == "ali3p" ? LoopMethod::kAli3p : loop == "lagrange" ? LoopMethod::kLagrange : LoopMethod::kPenalty;
  d.step = mech.number("step");
  d.max_newton_iterations = mech.integer("newton_iterations");
  d.newton_tolerance = mech.number("newton_tolerance");
  if (d.max_newton_iterations < 1)
    mech.error(mech.where("newton_iterations"), "the trapezoidal rule needs at least 1 Newton iteration", "E025");
  d.integrator_where = where_entry(mech, "integrator");
  d.loop_closure_where = where_entry(mech, "loop_closure");
  if (d.loop_method == LoopMethod::kAli3p && d.integrator != IntegratorType::kTrapezoidal)
    mech.error(mech.where("loop_closure"),
               "loop_closure = ali3p needs integrator = trapezoidal (the solver has no ALI3-P with rk4); with rk4 "
               "use lagrange or penalty",
               "E029");
  Block pen = mech.child("penalty");
  if (pen.present()) {
    d.penalty_alpha = pen.number("alpha");
    d.penalty_xi = pen.number("xi");
    d.penalty_omega = pen.number("omega");
  }
  // Names by hash (name_index.h): a machine of tens of thousands of bodies lowers in linear time.
  const std::vector<Block> bodies = mech.all("body"), joints = mech.all("joint");
  d.bodies.reserve(bodies.size());
  d.joints.reserve(joints.size());
  NameIndex body_index(bodies.size()), joint_index(joints.size());
  auto body_name = [&](std::size_t i) -> std::string_view { return d.bodies[i].name; };
  auto joint_name = [&](std::size_t i) -> std::string_view { return d.joints[i].name; };
  for (const Block& b : bodies) {
    BodyDesc& bd = d.bodies.emplace_back();
    bd.name = b.label_text(0);
    bd.mass = b.number("mass");
    bd.com = vec3(b, "com");
    const Vec3d I = vec3(b, "inertia"), P = vec3(b, "products");
    bd.inertia = {I[0], P[0], P[1], P[0], I[1], P[2], P[1], P[2], I[2]};
    bd.where = where(b);
    if (!(bd.mass > 0)) b.error(b.where("mass"), fmt::format("body '{}' needs a positive mass", bd.name));
    if (!body_index.insert(bd.name, d.bodies.size() - 1, body_name))
      b.error(b.label(0)->range, fmt::format("body '{}' defined twice", bd.name), "E027");
  }
  auto known_body = [&](const Block& b, std::string_view key) {
    const std::string_view n = text_view(b, key);
    if (n == "ground" || n == "world" || body_index.find(n, body_name) != NameIndex::kAbsent) return;
    b.error(b.where(key), fmt::format("unknown body '{}'", n));
  };
  for (const Block& j : joints) {
    JointDesc& jd = d.joints.emplace_back();
    jd.name = j.label_text(0);
    const std::string t = j.label_text(1);
    jd.type = t == "prismatic" ? JointType::kPrismatic
            : t == "cylindrical" ? JointType::kCylindrical
            : t == "universal" ? JointType::kUniversal
            : t == "spherical" ? JointType::kSpherical
            : t == "planar" ? JointType::kPlanar
            : t == "fixed" ? JointType::kFixed
            : t == "floating" ? JointType::kFloating
            : JointType::kRevolute;
    jd.parent = j.text("parent");
    jd.child = j.text("child");
    known_body(j, "parent");
    known_body(j, "child");
    frame(j, "parent_at", "parent_axis", "parent_ref", jd.frame_on_parent);
    frame(j, "child_at", "child_axis", "child_ref", jd.frame_on_child);
    jd.initial_position = numbers(j, "position");
    jd.initial_velocity = numbers(j, "velocity");
    jd.cut = j.boolean("cut");
    jd.locked_for_assembly = j.boolean("locked");
    jd.where = where(j);
    if (!joint_index.insert(jd.name, d.joints.size() - 1, joint_name))
      j.error(j.label(0)->range, fmt::format("joint '{}' defined twice", jd.name), "E027");
  }
  // Size limits (in the reference): bodies, and the coordinates of a mechanism with loops.
  {
    if (bodies.size() > static_cast<std::size_t>(kMaxBodies))
      bodies[kMaxBodies].error(bodies[kMaxBodies].label(0)->range,
                               fmt::format("too many bodies: {}, limit {} in one mechanism", bodies.size(), kMaxBodies),
                               "E026");
    long coordinates = 0;
    std::size_t first_cut = d.joints.size();  // index of the first cut joint (none: size)
    for (std::size_t i = 0; i < d.joints.size(); ++i) {
      const JointDesc& jd = d.joints[i];
      if (jd.cut) {
        first_cut = std::min(first_cut, i);
        continue;
      }
      switch (jd.type) {
        case JointType::kRevolute: case JointType::kPrismatic: coordinates += 1; break;
        case JointType::kCylindrical: case JointType::kUniversal: coordinates += 2; break;
        case JointType::kSpherical: case JointType::kPlanar: coordinates += 3; break;
        case JointType::kFixed: break;
        case JointType::kFloating: coordinates += 6; break;
      }
    }
    if (first_cut < d.joints.size() && coordinates > kMaxLoopCoordinates) {
      const Block& cut = joints[first_cut];
      cut.error(cut.label(0)->range,
                fmt::format("a mechanism with cut joints may have at most {} velocity coordinates, this one has {}",
                            kMaxLoopCoordinates, coordinates),
                "E026")
          .note("closed loops are solved with dense matrices (memory and work grow with the square and the cube of "
                "the coordinates); an open tree of any size is solved in linear time")
          .help("close the loops in a smaller mechanism, or replace the cut joint by a spring");
    }
  }
  for (Block s : mech.all("spring")) {
    SpringDesc sd;
    sd.name = s.label_text(0);
    sd.body_a = s.text("a");
    sd.body_b = s.text("b");
    known_body(s, "a");
    known_body(s, "b");
    sd.point_a = vec3(s, "a_at");
    sd.point_b = vec3(s, "b_at");
    sd.stiffness = s.number("stiffness");
    sd.damping = s.number("damping");
    sd.rest_length = s.number("rest_length");
    sd.where = where(s);
    d.springs.push_back(sd);
  }
  for (Block t : mech.all("torque")) {
    JointForceDesc f;
    f.name = t.label_text(0);
    f.joint = t.text("joint");
    f.coordinate = t.integer("coordinate");
    f.value = t.number("value");
    f.where = where(t);
    const std::size_t j = joint_index.find(f.joint, joint_name);
    const bool found = j != NameIndex::kAbsent && !d.joints[j].cut;
    if (!found) t.error(t.where("joint"), fmt::format("unknown tree joint '{}'", f.joint));
    d.joint_forces.push_back(f);
  }
  for (Block l : mech.all("load")) {
    PointLoadDesc p;
    p.name = l.label_text(0);
    p.body = l.text("body");
    known_body(l, "body");
    p.point = vec3(l, "at");
    p.force = vec3(l, "force");
    p.torque = vec3(l, "torque");
    p.where = where(l);
    d.point_loads.push_back(p);
  }
}

const bool registered = register_schema<MachineDesc>(
    "mechanism", "The multibody model: bodies, joints, cut joints, force elements, solver settings.",
    {block("mechanism", {}, mechanism_section, "the machine's multibody model")}, &lower_mechanism);

}  // namespace
SourceRef source_ref(const Block& b) {
  SourceRef r;
  const SourceFile& f = b.session().sources.file(b.range().file);
  r.file = f.path;
  f.line_col(b.range().begin, r.line, r.column);
  return r;
}

}  // namespace hudsim::dsl
