#include "physics/multibody/mb_model.h"

#include "physics/multibody/mb_loop_closure.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

namespace hudsim::physics {

const char* joint_type_name(JointType t) {
  switch (t) {
    case JointType::kRevolute: return "revolute";
    case JointType::kPrismatic: return "prismatic";
    case JointType::kCylindrical: return "cylindrical";
    case JointType::kUniversal: return "universal";
    case JointType::kSpherical: return "spherical";
    case JointType::kPlanar: return "planar";
    case JointType::kFixed: return "fixed";
    case JointType::kFloating: return "floating";
  }
  return "?";
}

int joint_nq(JointType t) {
  switch (t) {
    case JointType::kRevolute: case JointType::kPrismatic: return 1;
    case JointType::kCylindrical: case JointType::kUniversal: return 2;
    case JointType::kSpherical: return 4;
    case JointType::kPlanar: return 3;
    case JointType::kFixed: return 0;
    case JointType::kFloating: return 7;
  }
  return 0;
}

int joint_nv(JointType t) {
  switch (t) {
    case JointType::kRevolute: case JointType::kPrismatic: return 1;
    case JointType::kCylindrical: case JointType::kUniversal: return 2;
    case JointType::kSpherical: return 3;
    case JointType::kPlanar: return 3;
    case JointType::kFixed: return 0;
    case JointType::kFloating: return 6;
  }
  return 0;
}

int Model::find_body(std::string_view n) const {
  for (int i = 0; i < body_count(); ++i)
    if (bodies[i].name == n) return i;
  return -1;
}

int Model::find_joint(std::string_view n) const {
  for (int i = 0; i < static_cast<int>(joints.size()); ++i)
    if (joints[i].name == n) return i;
  return -1;
}

double Model::total_mass() const {
  double s = 0.0;
  for (const Body& b : bodies) s += b.mass;
  return s;
}

std::vector<std::string> Model::coordinate_names() const {
  std::vector<std::string> out;
  for (const Joint& j : joints) {
    if (j.nq == 1) out.push_back(j.name);
    else
      for (int k = 0; k < j.nq; ++k) out.push_back(j.name + "." + std::to_string(k));
  }
  return out;
}

ModelBuilder::ModelBuilder(std::string name) {
  m_.name = std::move(name);
  bodies_.push_back(Body{"ground", 0.0, Mat3::Zero(), Vec3::Zero()});
  com_.push_back(Vec3::Zero());
}

void ModelBuilder::reserve(std::size_t bodies, std::size_t joints) {
  bodies_.reserve(bodies + 1);
  com_.reserve(bodies + 1);
  body_names_.reserve(bodies);
  joints_.reserve(joints);
  joint_names_.reserve(joints);
}

// The principal moments of a symmetric inertia, ascending. Most bodies are written with their
// principal axes (no products of inertia): the moments are then the diagonal itself, without the
// iterative solver (a 20,000-body machine builds 15 ms faster).
static Vec3 principal_moments(const Mat3& I) {
  if (I(0, 1) == 0.0 && I(0, 2) == 0.0 && I(1, 2) == 0.0 && I(1, 0) == 0.0 && I(2, 0) == 0.0 && I(2, 1) == 0.0) {
    Vec3 d = I.diagonal();
    std::sort(d.data(), d.data() + 3);
    return d;
  }
  return Eigen::SelfAdjointEigenSolver<Mat3>(I).eigenvalues();
}

int ModelBuilder::add_body(std::string name, double mass, const Vec3& com_B, const Mat3& I_Bcm_B) {
  if (name.empty()) throw std::invalid_argument("a body needs a name");
  if (name == bodies_[0].name || body_names_.find(name, body_name_of()) != dsl::NameIndex::kAbsent)
    throw std::invalid_argument("body '" + name + "' is defined twice");
  if (!(mass > 0.0) || !std::isfinite(mass))
    throw ModelError(ModelError::Subject::kBody, {name}, "mass", "body '" + name + "': mass must be positive and finite");
  if (!I_Bcm_B.allFinite() || (I_Bcm_B - I_Bcm_B.transpose()).norm() > 1e-9 * (1.0 + I_Bcm_B.norm()))
    throw ModelError(ModelError::Subject::kBody, {name}, "inertia", "body '" + name + "': inertia must be a finite symmetric matrix");
  const Vec3 ev = principal_moments(I_Bcm_B);
  if (ev.minCoeff() < -1e-12 * (1.0 + ev.maxCoeff()) ||
      ev(0) + ev(1) < ev(2) * (1 - 1e-9) - 1e-12)
    throw ModelError(ModelError::Subject::kBody, {name}, "inertia", "body '" + name + "': inertia is not physically possible (principal moments " +
                                std::to_string(ev(0)) + ", " + std::to_string(ev(1)) + ", " + std::to_string(ev(2)) +
                                " violate the triangle inequality)");
  body_names_.insert(name, bodies_.size(), body_name_of());
  bodies_.push_back(Body{std::move(name), mass, I_Bcm_B, com_B});
  com_.push_back(com_B);
  return static_cast<int>(bodies_.size()) - 1;
}

// `what` and `name` make the message ("joint 'j1': unknown body index 7"), written only on a refusal.
static void check_body(const std::vector<Body>& bodies, int b, const char* what, const std::string& name) {
  if (b < 0 || b >= static_cast<int>(bodies.size()))
    throw std::invalid_argument(std::string(what) + " '" + name + "': unknown body index " + std::to_string(b));
}

int ModelBuilder::add_joint(std::string name, JointType type, int parent, const Frame& F, int child, const Frame& M,
                            std::vector<double> q0, std::vector<double> v0, bool locked) {
  check_body(bodies_, parent, "joint", name);
  check_body(bodies_, child, "joint", name);
  if (child == 0) throw ModelError(ModelError::Subject::kJoint, {name}, "child", "joint '" + name + "': the ground cannot be a child");
  if (parent == child)
    throw ModelError(ModelError::Subject::kJoint, {name}, "child", "joint '" + name + "': parent and child are the same body");
  if (!joint_names_.insert(name, joints_.size(), joint_name_of()))
    throw std::invalid_argument("joint '" + name + "' is defined twice");
  joints_.push_back(PendingJoint{std::move(name), type, parent, child, F, M, std::move(q0), std::move(v0), locked, false});
  return static_cast<int>(joints_.size()) - 1;
}

void ModelBuilder::add_cut_joint(std::string name, JointType type, int a, const Frame& F, int b, const Frame& M) {
  check_body(bodies_, a, "cut joint", name);
  check_body(bodies_, b, "cut joint", name);
  if (a == b) throw ModelError(ModelError::Subject::kJoint, {name}, "child", "cut joint '" + name + "': both sides are the same body");
  if (type == JointType::kFloating)
    throw ModelError(ModelError::Subject::kJoint, {name}, "cut", "cut joint '" + name + "': a floating joint closes no loop");
  if (!joint_names_.insert(name, joints_.size(), joint_name_of()))
    throw std::invalid_argument("joint '" + name + "' is defined twice");
  joints_.push_back(PendingJoint{std::move(name), type, a, b, F, M, {}, {}, false, true});
}

void ModelBuilder::add_spring(std::string name, int a, const Vec3& p_A, int b, const Vec3& p_B, double k, double c,
                              double rest) {
  check_body(bodies_, a, "spring", name);
  check_body(bodies_, b, "spring", name);
  if (k < 0 || c < 0 || rest < 0 || !std::isfinite(k + c + rest))
    throw ModelError(ModelError::Subject::kSpring, {name},
                     !(k >= 0 && std::isfinite(k)) ? "stiffness" : !(c >= 0 && std::isfinite(c)) ? "damping" : "rest_length",
                     "spring '" + name + "': stiffness, damping and rest length must be finite and >= 0");
  Spring s;
  s.name = std::move(name);
  s.body_a = a;
  s.body_b = b;
  s.stiffness = k;
  s.damping = c;
  s.rest_length = rest;
  springs_.push_back(PendingSpring{s, p_A, p_B});
}

void ModelBuilder::add_joint_force(std::string name, std::string_view joint, int coordinate, double value) {
  forces_.push_back(PendingForce{std::move(name), std::string(joint), coordinate, value});
}

void ModelBuilder::add_point_load(std::string name, int body, const Vec3& p_B, const Vec3& f_W, const Vec3& t_W) {
  check_body(bodies_, body, "load", name);
  loads_.push_back(PointLoad{std::move(name), body, p_B, f_W, t_W});
}

void set_elements(Model& m, std::vector<std::shared_ptr<ForceElement>> elements) {
  m.elements = std::move(elements);
  m.element_state_start.clear();
  int nx = 0;
  for (const auto& e : m.elements) {
    m.element_state_start.push_back(nx);
    nx += static_cast<int>(e->state_count());
  }
  m.nx = nx;
}

void ModelBuilder::add_element(std::shared_ptr<ForceElement> e) { m_.elements.push_back(std::move(e)); }
void ModelBuilder::set_gravity(const Vec3& g) { m_.gravity_W = g; }
void ModelBuilder::set_integrator(Integrator i) { m_.integrator = i; }
void ModelBuilder::set_loop(LoopMethod method, double alpha, double xi, double omega) {
  m_.loop.method = method;
  alpha_ = alpha;
  m_.loop.xi = xi;
  m_.loop.omega = omega;
}
void ModelBuilder::set_step(double h) {
  if (!(h > 0.0) || !std::isfinite(h)) throw std::invalid_argument("step must be positive");
  m_.h = h;
}
void ModelBuilder::set_newton(int it, double tol) {
  m_.max_newton_iterations = it;
  m_.newton_tolerance = tol;
}

Model ModelBuilder::build() const {
  Model m = m_;
  const int nb = static_cast<int>(bodies_.size());
  // Tree: each moving body has exactly one tree joint to its parent.
  std::vector<int> joint_of(nb, -1);
  for (int i = 0; i < static_cast<int>(joints_.size()); ++i) {
    const PendingJoint& j = joints_[i];
    if (j.cut) continue;
    if (joint_of[j.child] >= 0)
      throw ModelError(ModelError::Subject::kJoint, {j.name, joints_[joint_of[j.child]].name}, "child",
                       "body '" + bodies_[j.child].name + "' is the child of two tree joints ('" +
                           joints_[joint_of[j.child]].name + "' and '" + j.name +
                           "'): declare one of them a cut joint to close the loop");
    joint_of[j.child] = i;
  }
  for (int b = 1; b < nb; ++b)
    if (joint_of[b] < 0)
      throw ModelError(ModelError::Subject::kBody, {bodies_[b].name}, "",
                       "body '" + bodies_[b].name + "' has no joint to a parent (use a floating joint for a free body)");
  // Order parent-before-child (depth first from the ground); detects loops of tree joints.
  std::vector<int> order;  // new index -> old index
  order.reserve(nb);
  order.push_back(0);
  // The children of each body in declaration order, in one array (child_start[p] .. child_start[p + 1]).
  std::vector<int> child_start(nb + 1, 0), children(nb > 0 ? nb - 1 : 0);
  for (int b = 1; b < nb; ++b) ++child_start[joints_[joint_of[b]].parent + 1];
  for (int b = 0; b < nb; ++b) child_start[b + 1] += child_start[b];
  {
    std::vector<int> next(child_start.begin(), child_start.end() - 1);
    for (int b = 1; b < nb; ++b) children[next[joints_[joint_of[b]].parent]++] = b;
  }
  auto push_children = [&](std::vector<int>& stack, int p) {
    for (int k = child_start[p + 1]; k-- > child_start[p];) stack.push_back(children[k]);
  };
  // Depth first, children in declaration order, with an explicit stack: a chain of tens of thousands
  // of bodies must not recurse that deep.
  std::vector<int> pending;
  push_children(pending, 0);
  while (!pending.empty()) {
    const int c = pending.back();
    pending.pop_back();
    order.push_back(c);
    push_children(pending, c);
  }
  if (static_cast<int>(order.size()) != nb) {
    // A body the walk from the ground missed hangs below a cycle of tree joints: follow its
    // parents until one repeats and name the cycle's joints.
    std::vector<char> reached(nb, 0);
    for (int b : order) reached[b] = 1;
    for (int b = 1; b < nb; ++b) {
      if (reached[b]) continue;
      std::vector<int> path;
      int c = b;
      while (std::find(path.begin(), path.end(), c) == path.end()) {
        path.push_back(c);
        c = joints_[joint_of[c]].parent;
      }
      std::vector<std::string> cycle;
      std::string bodies;
      for (auto it = std::find(path.begin(), path.end(), c); it != path.end(); ++it) {
        cycle.push_back(joints_[joint_of[*it]].name);
        bodies += (bodies.empty() ? "'" : ", '") + bodies_[*it].name + "'";
      }
      throw ModelError(ModelError::Subject::kJoint, cycle, "parent",
                       "joint '" + cycle.front() + "' is in a cycle of tree joints (bodies " + bodies +
                           ") that does not reach the ground: no body of it has a path to the ground; declare one "
                           "joint of the cycle a cut joint and connect the bodies to the ground");
    }
  }
  std::vector<int> new_of(nb);
  for (int i = 0; i < nb; ++i) new_of[order[i]] = i;
  m.bodies.clear();
  m.bodies.reserve(nb);
  for (int i = 0; i < nb; ++i) m.bodies.push_back(bodies_[order[i]]);
  for (Body& bd : m.bodies) {
    const Mat3& I = bd.I_Bcm_B;
    bd.inertia_diagonal = I(0, 1) == 0 && I(0, 2) == 0 && I(1, 2) == 0 && I(1, 0) == 0 && I(2, 0) == 0 && I(2, 1) == 0;
  }
  auto com = [&](int old) { return com_[old]; };

  // Tree joints.
  m.joints.clear();
  m.joints.reserve(nb > 0 ? nb - 1 : 0);
  {
    std::size_t nq = 0, nv = 0;
    for (int i = 1; i < nb; ++i) {
      nq += static_cast<std::size_t>(joint_nq(joints_[joint_of[i]].type));
      nv += static_cast<std::size_t>(joint_nv(joints_[joint_of[i]].type));
    }
    m.q0.reserve(m.q0.size() + nq);
    m.v0.reserve(m.v0.size() + nv);
  }
  int q = 0, v = 0;
  for (int i = 1; i < nb; ++i) {
    const PendingJoint& pj = joints_[joint_of[order[i]]];
    Joint J;
    J.name = pj.name;
    J.type = pj.type;
    J.parent = new_of[pj.parent];
    J.child = i;
    J.p_PcmF_P = pj.F.p - com(pj.parent);
    J.R_PF = pj.F.R;
    J.p_CcmM_C = pj.M.p - com(pj.child);
    J.R_CM = pj.M.R;
    J.R_MC = pj.M.R.transpose();
    J.R_PF_identity = pj.F.R == Mat3::Identity();
    J.R_CM_identity = pj.M.R == Mat3::Identity();
    J.nq = joint_nq(pj.type);
    J.nv = joint_nv(pj.type);
    J.q_start = q;
    J.v_start = v;
    J.locked_for_assembly = pj.locked;
    for (const Mat3* R : {&pj.F.R, &pj.M.R})
      if (((*R) * R->transpose() - Mat3::Identity()).norm() > 1e-9 || R->determinant() < 0)
        throw ModelError(ModelError::Subject::kJoint, {pj.name}, "", "joint '" + pj.name + "': frame orientation is not a rotation");
    // Initial coordinates (at most 7 and 6: a floating joint's), in place: no vector per joint.
    const std::size_t nq0 = pj.q0.empty() ? static_cast<std::size_t>(J.nq) : pj.q0.size();
    const std::size_t nv0 = pj.v0.empty() ? static_cast<std::size_t>(J.nv) : pj.v0.size();
    if (static_cast<int>(nq0) != J.nq)
      throw ModelError(ModelError::Subject::kJoint, {pj.name}, "position",
                       "joint '" + pj.name + "' (" + joint_type_name(J.type) + ") needs " + std::to_string(J.nq) +
                           " initial position values, got " + std::to_string(nq0));
    if (static_cast<int>(nv0) != J.nv)
      throw ModelError(ModelError::Subject::kJoint, {pj.name}, "velocity",
                       "joint '" + pj.name + "' (" + joint_type_name(J.type) + ") needs " + std::to_string(J.nv) +
                           " initial velocity values, got " + std::to_string(nv0));
    double q0[7] = {0, 0, 0, 0, 0, 0, 0}, v0[6] = {0, 0, 0, 0, 0, 0};
    if (pj.q0.empty()) {
      if (J.type == JointType::kSpherical) q0[0] = 1.0;
      if (J.type == JointType::kFloating) q0[3] = 1.0;
    } else {
      std::copy(pj.q0.begin(), pj.q0.end(), q0);
    }
    std::copy(pj.v0.begin(), pj.v0.end(), v0);
    if (J.type == JointType::kSpherical || J.type == JointType::kFloating) {
      double* e = q0 + (J.type == JointType::kFloating ? 3 : 0);
      const double n = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2] + e[3] * e[3]);
      if (!(n > 1e-9))
        throw ModelError(ModelError::Subject::kJoint, {pj.name}, "position",
                         "joint '" + pj.name + "': Euler parameters must not be all zero (the identity is " +
                             (J.type == JointType::kFloating ? "[0, 0, 0, 1, 0, 0, 0]" : "[1, 0, 0, 0]") + ")");
      for (int k = 0; k < 4; ++k) e[k] /= n;
    }
    for (std::size_t k = 0; k < nq0; ++k)
      if (!std::isfinite(q0[k]))
        throw ModelError(ModelError::Subject::kJoint, {pj.name}, "position", "joint '" + pj.name + "': non-finite initial position");
    for (std::size_t k = 0; k < nv0; ++k)
      if (!std::isfinite(v0[k]))
        throw ModelError(ModelError::Subject::kJoint, {pj.name}, "velocity", "joint '" + pj.name + "': non-finite initial velocity");
    m.q0.insert(m.q0.end(), q0, q0 + nq0);
    m.v0.insert(m.v0.end(), v0, v0 + nv0);
    q += J.nq;
    v += J.nv;
    m.joints.push_back(std::move(J));
  }
  m.nq = q;
  m.nv = v;
  m.v_body.assign(v, 0);
  m.v_parent.assign(v, -1);
  for (const Joint& J : m.joints) {
    for (int k = 0; k < J.nv; ++k) m.v_body[J.v_start + k] = J.child;
    int prev = -1;
    for (int b = J.parent; b > 0 && prev < 0; b = m.joints[b - 1].parent)
      if (m.joints[b - 1].nv > 0) prev = m.joints[b - 1].v_start + m.joints[b - 1].nv - 1;
    for (int k = 0; k < J.nv; ++k) m.v_parent[J.v_start + k] = (k == 0) ? prev : J.v_start + k - 1;
  }

  // Cut joints -> closure rows.
  m.cuts.clear();
  m.rows.clear();
  for (const PendingJoint& pj : joints_) {
    if (!pj.cut) continue;
    CutJoint c;
    c.name = pj.name;
    c.type = pj.type;
    c.body_a = new_of[pj.parent];
    c.body_b = new_of[pj.child];
    c.row_start = static_cast<int>(m.rows.size());
    const Vec3 pF = pj.F.p - com(pj.parent), pM = pj.M.p - com(pj.child);
    const int ci = static_cast<int>(m.cuts.size());
    auto point_rows = [&] {
      for (int k = 0; k < 3; ++k) {
        ClosureRow r;
        r.kind = ClosureRow::kPoint;
        r.cut = ci;
        r.body_a = c.body_a;
        r.body_b = c.body_b;
        r.axis = k;
        r.p_AcmF_A = pF;
        r.p_BcmM_B = pM;
        m.rows.push_back(r);
      }
    };
    auto dot_row = [&](int fa, int mb) {
      ClosureRow r;
      r.kind = ClosureRow::kDot;
      r.cut = ci;
      r.body_a = c.body_a;
      r.body_b = c.body_b;
      r.u_A = pj.F.R.col(fa);
      r.u_B = pj.M.R.col(mb);
      m.rows.push_back(r);
    };
    auto line_row = [&](int fa) {
      ClosureRow r;
      r.kind = ClosureRow::kLine;
      r.cut = ci;
      r.body_a = c.body_a;
      r.body_b = c.body_b;
      r.u_A = pj.F.R.col(fa);
      r.p_AcmF_A = pF;
      r.p_BcmM_B = pM;
      m.rows.push_back(r);
    };
    switch (pj.type) {
      case JointType::kRevolute: point_rows(); dot_row(2, 0); dot_row(2, 1); break;
      case JointType::kSpherical: point_rows(); break;
      case JointType::kUniversal: point_rows(); dot_row(0, 1); break;
      case JointType::kFixed: point_rows(); dot_row(2, 0); dot_row(2, 1); dot_row(0, 1); break;
      case JointType::kPrismatic: line_row(0); line_row(1); dot_row(2, 0); dot_row(2, 1); dot_row(0, 1); break;
      case JointType::kCylindrical: line_row(0); line_row(1); dot_row(2, 0); dot_row(2, 1); break;
      case JointType::kPlanar: line_row(2); dot_row(2, 0); dot_row(2, 1); break;
      case JointType::kFloating: break;
    }
    c.row_count = static_cast<int>(m.rows.size()) - c.row_start;
    m.cuts.push_back(c);
  }

  // Force elements.
  m.springs.clear();
  for (const PendingSpring& ps : springs_) {
    Spring s = ps.s;
    s.p_AcmA_A = ps.pa - com(s.body_a);
    s.p_BcmB_B = ps.pb - com(s.body_b);
    s.body_a = new_of[s.body_a];
    s.body_b = new_of[s.body_b];
    m.springs.push_back(s);
  }
  m.point_loads.clear();
  for (const PointLoad& l0 : loads_) {
    PointLoad l = l0;
    l.p_BcmP_B = l0.p_BcmP_B - com(l0.body);
    l.body = new_of[l0.body];
    m.point_loads.push_back(l);
  }
  m.joint_forces.clear();
  for (const PendingForce& f : forces_) {
    const int j = m.find_joint(f.joint);
    if (j < 0) throw std::invalid_argument("joint force '" + f.name + "': unknown tree joint '" + f.joint + "'");
    if (f.coordinate < 0 || f.coordinate >= m.joints[j].nv)
      throw std::invalid_argument("joint force '" + f.name + "': joint '" + f.joint + "' has no coordinate " +
                                  std::to_string(f.coordinate));
    m.joint_forces.push_back(JointForce{f.name, m.joints[j].v_start + f.coordinate, f.value});
  }
  set_elements(m, m.elements);
  if (m.loop.method == LoopMethod::kAli3p && m.integrator != Integrator::kTrapezoidal)
    throw std::invalid_argument(
        "loop closure 'ali3p' needs the trapezoidal integrator (integrator = trapezoidal); with rk4 close the loop "
        "by 'lagrange' or 'penalty'");
  if (!(m.newton_tolerance > 0.0) || !std::isfinite(m.newton_tolerance) || m.max_newton_iterations < 1)
    throw std::invalid_argument("Newton iterations: the tolerance must be positive and the iterations at least 1");
  select_dynamic_rows(m);
  // Penalty factor from the model's own mass scale: the smallest effective mass of a closure row
  // times 3e8 (1/s^2). The penalty's model error falls as 1 / alpha and its round-off grows with
  // alpha: on the convergence tests' four-bars (mb_integrators_test.cpp) 3e8 m_loop leaves 5e-8
  // rad on the gram-scale one (2.3e-3 kg: alpha 7e5) and 6e-8 rad on the metre-scale one (0.98 kg:
  // alpha 3e8); a fixed alpha cannot serve both (1e7 leaves 1.5e-6 rad on the first). ALI3-P:
  // h^2/4 alpha = 1e4 m_loop, so that the projections (Mz + h^2/4 alpha Phi_z^T Phi_z) remove the
  // constraint violations to ~1e-4 per pass, the multiplier iteration contracts fast, and the
  // tangent stays well conditioned at any mass and step.
  m.loop.mass_scale = loop_mass_scale(m);
  const double m_loop = m.loop.mass_scale > 0.0 ? m.loop.mass_scale : 1.0;
  if (alpha_ > 0.0) m.loop.alpha = alpha_;
  else if (m.loop.method == LoopMethod::kAli3p) m.loop.alpha = 4e4 * m_loop / (m.h * m.h);
  else m.loop.alpha = 3e8 * m_loop;
  if (!(m.loop.xi >= 0) || !(m.loop.omega >= 0)) throw std::invalid_argument("loop closure: xi and omega must be >= 0");
  return m;
}

}  // namespace hudsim::physics
