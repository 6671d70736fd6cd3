// The immutable multibody model: bodies (centre-of-mass frames), tree joints numbered
// parent-before-child (tree joint j moves body j + 1), cut joints expanded into loop-closure
// rows, force elements, integrator and loop-closure settings. Built by ModelBuilder or build_model().
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "dsl/name_index.h"
#include "physics/physics_element.h"

namespace hudsim::physics {

using Quat = Eigen::Quaterniond;

struct JointIndex {
  std::int32_t value = -1;
  constexpr bool valid() const { return value >= 0; }
  friend constexpr bool operator==(JointIndex, JointIndex) = default;
};

enum class JointType { kRevolute, kPrismatic, kCylindrical, kUniversal, kSpherical, kPlanar, kFixed, kFloating };
enum class Integrator { kRk4, kTrapezoidal };
enum class LoopMethod { kPenalty, kAli3p, kLagrange };

const char* joint_type_name(JointType t);
// Position coordinates (nq) and velocity coordinates (nv) of a joint type.
int joint_nq(JointType t);
int joint_nv(JointType t);

// A rigid body. Its frame Bcm has its origin at the centre of mass (the axes are the author's body axes).
struct Body {
  std::string name;
  double mass = 0.0;
  Mat3 I_Bcm_B = Mat3::Zero();  // inertia about the centre of mass, body axes
  Vec3 p_BoBcm_B = Vec3::Zero(); // author's body origin -> centre of mass (for reporting poses)
  bool inertia_diagonal = false;  // I_Bcm_B diagonal: J_W = sum_k I_kk r_k r_k^T
};

// A tree joint: frame F fixed on the parent P, frame M fixed on the child C; coordinates give X_FM.
struct Joint {
  std::string name;
  JointType type = JointType::kRevolute;
  int parent = 0;  // body index (0 = ground)
  int child = 1;   // body index = joint index + 1
  Vec3 p_PcmF_P = Vec3::Zero();
  Mat3 R_PF = Mat3::Identity();
  Vec3 p_CcmM_C = Vec3::Zero();
  Mat3 R_CM = Mat3::Identity();
  Mat3 R_MC = Mat3::Identity();        // R_CM^T
  bool R_PF_identity = true, R_CM_identity = true;  // skip multiplications by identities
  int q_start = 0, nq = 0;  // position coordinates in State::q
  int v_start = 0, nv = 0;  // velocity coordinates in State::v
  bool locked_for_assembly = false;
};

// One scalar loop-closure equation of a cut joint, between body a (frame F) and body b (frame M).
//   kPoint: e_axis . (p_WFo - p_WMo)                 (point coincidence, one world axis)
//   kDot:   u_a . u_b                                (vectors fixed on a and b stay perpendicular)
//   kLine:  u_a . (p_WMo - p_WFo)                    (M's origin stays on a plane/line of F)
struct ClosureRow {
  enum Kind { kPoint, kDot, kLine } kind = kPoint;
  int cut = 0;       // cut joint index
  int body_a = 0, body_b = 0;
  int axis = 0;      // kPoint: world axis 0..2
  Vec3 p_AcmF_A = Vec3::Zero();  // point on a (F origin)
  Vec3 p_BcmM_B = Vec3::Zero();  // point on b (M origin)
  Vec3 u_A = Vec3::Zero();       // unit vector fixed on a (a's axes)
  Vec3 u_B = Vec3::Zero();       // unit vector fixed on b (b's axes)
};

struct CutJoint {
  std::string name;
  JointType type = JointType::kRevolute;
  int body_a = 0, body_b = 0;
  int row_start = 0, row_count = 0;
};

struct Spring {
  std::string name;
  int body_a = 0, body_b = 0;
  Vec3 p_AcmA_A = Vec3::Zero(), p_BcmB_B = Vec3::Zero();
  double stiffness = 0.0, damping = 0.0, rest_length = 0.0;
};

struct JointForce {
  std::string name;
  int v_index = 0;  // velocity coordinate
  double value = 0.0;
};

struct PointLoad {
  std::string name;
  int body = 0;
  Vec3 p_BcmP_B = Vec3::Zero();
  Vec3 f_W = Vec3::Zero();
  Vec3 t_W = Vec3::Zero();
};

struct LoopSettings {
  LoopMethod method = LoopMethod::kPenalty;
  // Penalty factor. By default (ModelBuilder::set_loop with alpha <= 0) from the model's own mass
  // scale m_loop (loop_mass_scale, mb_loop_closure.h): penalty 3e8 m_loop (1/s^2), ALI3-P
  // 4e4 m_loop / h^2 (h^2/4 alpha = 1e4 m_loop).
  double alpha = 1e7;
  double mass_scale = 0.0;  // m_loop at q0 (kg, or kg m^2 when the smallest is an axis row)
  double xi = 1.0;
  double omega = 10.0;
};

class Model {
 public:
  std::string name;
  std::vector<Body> bodies;        // (nbody); bodies[0] = ground
  std::vector<Joint> joints;       // (nbody - 1); joints[j].child == j + 1
  std::vector<CutJoint> cuts;      // (ncut)
  std::vector<ClosureRow> rows;    // (nconstraint)
  // The rows the equations of motion use: `rows` without those that the structure of the tree
  // keeps constant (a planar loop's out-of-plane point and axis rows), whose Jacobian is
  // identically zero so that they add nothing to the dynamics. Assembly, closure errors and the
  // rank keep all rows. Set by build() (select_dynamic_rows in mb_loop_closure.cpp).
  std::vector<ClosureRow> dynamic_rows;
  std::vector<Spring> springs;
  std::vector<JointForce> joint_forces;
  std::vector<PointLoad> point_loads;
  std::vector<std::shared_ptr<ForceElement>> elements;
  std::vector<int> element_state_start;  // (nelement)
  Vec3 gravity_W{0, 0, -9.81};
  Integrator integrator = Integrator::kRk4;
  LoopSettings loop;
  double h = 1.3e-3;
  int max_newton_iterations = 20;
  // Relative stop test of the trapezoidal rule's iterations: the position correction h^2/4 |da|
  // (max norm) at most newton_tolerance times the step's own displacement h |v| + h^2/4 |a|, so
  // that the error the iterations leave grows with the distance travelled, not the step count
  // (or at most 1e-4 of the step's truncation error, when that is larger: see
  // mb_integrator_trapezoidal.cpp).
  double newton_tolerance = 1e-10;
  double divergence_speed = 1e6;  // |v| beyond this (per coordinate) is reported as a divergence

  // Initial coordinates (from the description).
  std::vector<double> q0, v0;

  // Derived sizes and topology.
  int nq = 0, nv = 0, nx = 0;
  std::vector<int> v_body;       // (nv) body moved by each velocity coordinate
  std::vector<int> v_parent;     // (nv) previous velocity coordinate on the path to the root (-1 = none)

  int body_count() const { return static_cast<int>(bodies.size()); }
  int constraint_count() const { return static_cast<int>(rows.size()); }
  int dynamic_row_count() const { return static_cast<int>(dynamic_rows.size()); }
  int find_body(std::string_view n) const;
  int find_joint(std::string_view n) const;
  double total_mass() const;
  // Names of the position coordinates in State::q (a joint "name", or "name.0", "name.1", ...).
  std::vector<std::string> coordinate_names() const;
};

// Replaces the model's force elements (in evaluation order) and lays out their states in State::x.
void set_elements(Model& m, std::vector<std::shared_ptr<ForceElement>> elements);

// What ModelBuilder refuses, with the bodies or joints it is about (in order: the first is the
// subject, the others are related, e.g. the other joints of a loop) and the property concerned
// ("mass", "inertia", "child", "cut", "position", "velocity", "stiffness"; empty: the whole entry).
// build_model() locates them in the content text.
class ModelError : public std::invalid_argument {
 public:
  enum class Subject { kBody, kJoint, kSpring };
  ModelError(Subject subject_, std::vector<std::string> names_, std::string key_, const std::string& message)
      : std::invalid_argument(message), subject(subject_), names(std::move(names_)), key(std::move(key_)) {}
  Subject subject;
  std::vector<std::string> names;
  std::string key;
};

// Builds a model in C++ (the API build_model() uses for descriptions). Poses of frames are given
// in the author's body frames (origin anywhere; centre of mass at `com`).
class ModelBuilder {
 public:
  explicit ModelBuilder(std::string name = "mechanism");
  // Room for this many bodies and joints (tree and cut): a builder told its sizes fills its
  // tables without growing them (a 20,000-body chain is 13 MB of them).
  void reserve(std::size_t bodies, std::size_t joints);
  // Returns the body index (>= 1).
  int add_body(std::string name, double mass, const Vec3& com_B, const Mat3& I_Bcm_B);
  struct Frame {
    Vec3 p = Vec3::Zero();
    Mat3 R = Mat3::Identity();
  };
  // Adds a tree joint between parent (0 = ground) and child; the child must not have a joint yet.
  // q0/v0 empty = zero (identity Euler parameters). Returns the joint's position in the builder.
  int add_joint(std::string name, JointType type, int parent, const Frame& F_on_parent, int child,
                const Frame& M_on_child, std::vector<double> q0 = {}, std::vector<double> v0 = {},
                bool locked_for_assembly = false);
  void add_cut_joint(std::string name, JointType type, int body_a, const Frame& F_on_a, int body_b, const Frame& M_on_b);
  void add_spring(std::string name, int body_a, const Vec3& p_A, int body_b, const Vec3& p_B, double k, double c,
                  double rest_length);
  void add_joint_force(std::string name, std::string_view joint, int coordinate, double value);
  void add_point_load(std::string name, int body, const Vec3& p_B, const Vec3& f_W, const Vec3& t_W);
  void add_element(std::shared_ptr<ForceElement> e);
  void set_gravity(const Vec3& g_W);
  void set_integrator(Integrator i);
  void set_loop(LoopMethod m, double alpha = 0.0, double xi = 1.0, double omega = 10.0);  // alpha <= 0: auto
  void set_step(double h);
  void set_newton(int max_iterations, double tolerance);
  // Validates, orders bodies parent-before-child, expands cut joints. Throws std::invalid_argument
  // with a clear message on bad input.
  Model build() const;

 private:
  struct PendingJoint {
    std::string name;
    JointType type;
    int parent, child;
    Frame F, M;
    std::vector<double> q0, v0;
    bool locked;
    bool cut;
  };
  struct PendingForce {
    std::string name, joint;
    int coordinate;
    double value;
  };
  Model m_;                  // everything but the bodies, which build() lays out in tree order
  std::vector<Body> bodies_;  // in the order added; bodies_[0] = ground
  std::vector<Vec3> com_;
  std::vector<PendingJoint> joints_;
  dsl::NameIndex body_names_, joint_names_;  // duplicate checks in O(1): indices into bodies_, joints_
  auto body_name_of() const {
    return [this](std::size_t i) -> std::string_view { return bodies_[i].name; };
  }
  auto joint_name_of() const {
    return [this](std::size_t i) -> std::string_view { return joints_[i].name; };
  }
  std::vector<PendingForce> forces_;
  struct PendingSpring {
    Spring s;
    Vec3 pa, pb;
  };
  std::vector<PendingSpring> springs_;
  std::vector<PointLoad> loads_;
  double alpha_ = 0.0;
};

}  // namespace hudsim::physics
