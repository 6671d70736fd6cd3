// State (everything that changes per step) and Workspace (scratch, allocated once by
// make_workspace(); nothing in the step allocates).
#pragma once

#include <array>
#include <vector>

#include "physics/multibody/mb_model.h"

namespace hudsim::physics {

using Mat6 = Eigen::Matrix<double, 6, 6>;

// Outcome of a step. On failure the state is left at the last good step.
struct Status {
  // kElementFailed: a force element reported step_failure() after begin_step/end_step (element set).
  enum Code { kOk = 0, kNonFinite, kDiverged, kNewtonFailed, kSingular, kElementFailed } code = kOk;
  int body = -1;   // body involved (-1: none)
  int joint = -1;  // tree joint involved (-1: none)
  int element = -1;
  double t = 0.0;
  bool ok() const { return code == kOk; }
};
// A one-line message naming the body/joint/element (formatting allocates; call outside the step).
std::string describe(const Model& m, const Status& s);

struct State {
  double t = 0.0;
  std::vector<double> q;  // (nq) joint position coordinates
  std::vector<double> v;  // (nv) joint velocities
  std::vector<double> a;  // (nv) joint accelerations (last evaluated; ALI3-P keeps them consistent)
  std::vector<double> x;  // (nx) element internal states
  std::vector<double> lambda;  // (nconstraint) ALI3-P multipliers (times alpha-scaled)
  long steps = 0;
  bool derivatives_valid = false;  // a (and the element rates) belong to (q, v, x)
};

State make_state(const Model& m);

// Scratch buffers sized for one model.
struct Workspace {
  // ---- POSITION dependent (fwd_position_base_to_tip)
  std::vector<BodyKinematics> body;  // (nbody)
  std::vector<Vec3> p_WFo;           // (njoint) joint origin o (F origin moved with M for translations)
  std::vector<Mat3> R_WF;            // (njoint)
  // ---- VELOCITY dependent (fwd_velocity_base_to_tip): b columns and bias accelerations
  std::vector<Vec6> b;               // (nv) joint vectors [o x u; u] or [u; 0]
  std::vector<Vec6> Z;               // (nbody) [v_WO; w_WB]
  std::vector<Vec6> D;               // (nbody) body accelerations with zddot = 0
  // ---- composite inertias and forces (mass_matrix_tip_to_base)
  // Composite (accumulated) inertia and residual wrench of a subtree, about the world origin:
  // mass, first moment h = sum m p_WBcm, inertia J_O (symmetric: xx yy zz xy xz yz) and the
  // residual wrench (force, moment). One flat block of 16 so that adding a child is 8 vector adds.
  struct Composite {
    enum { kM = 0, kH = 1, kJ = 4, kF = 10, kN = 13, kSize = 16 };
    alignas(16) double a[kSize];
  };
  std::vector<Composite> MA;  // (nbody)
  // (nv*nv) row-major reduced mass matrix. Empty for an open tree of more than
  // kDenseTreeCoordinates: those are solved by the articulated-body recursion alone (memory and work
  // O(n)); mass_matrix_tip_to_base needs it (has_dense_matrices()).
  std::vector<double> Mz;
  std::vector<double> Qz;     // (nv)
  std::vector<double> Qjoint; // (nv) joint forces
  // ---- articulated-body dynamics (mb_articulated.cpp; trees without loop closure)
  std::vector<Mat6> IA;        // (nbody) articulated inertia of the subtree about O (before its joint)
  std::vector<Vec6> PA;        // (nbody) articulated residual wrench of the subtree about O
  std::vector<Vec6> Y;         // (nbody) Zdot - D (Y[0] = 0)
  std::vector<Vec6> Ut;        // (nv) columns of U D^-1, U = IA B
  std::vector<double> aw;      // (nv) D^-1 (tau + B^T PA)
  std::vector<int> child_start, children;  // (nbody + 1), (njoint) children of each body
  // ---- loop closure
  std::vector<double> phi;     // (nc)
  std::vector<double> phidot;  // (nc)
  std::vector<double> bias;    // (nc) Phidot_z zdot
  std::vector<double> Phi_z;   // (nc*nv) row-major
  // ---- linear algebra
  std::vector<double> A;       // (nv*nv, or empty as Mz) matrix being factorised
  std::vector<double> rhs;     // (nv)
  std::vector<double> tmp;     // (nv)
  std::vector<double> tmp_c;   // (nc)
  std::vector<double> MinvPt;  // (nc*nv) Lagrange multipliers: Mz^-1 Phi_z^T, row r = column r
  std::vector<double> S;       // (nc*nc) Phi_z Mz^-1 Phi_z^T
  // ---- elements
  Loads loads;
  Coupling coupling;
  ActuatorInputs inputs;
  std::vector<double> xdot;    // (nx)
  // ---- integrator stages (RK4: 4 stages; trapezoidal: previous step)
  std::vector<double> q_stage, v_stage, x_stage;  // (nq), (nv), (nx)
  std::array<std::vector<double>, 4> kq, kv, kx;  // stage derivatives
  std::vector<double> q_prev, v_prev, a_prev, x_prev, a_iter, xd_prev;
  // The trapezoidal rule's history: a of the two steps before a_prev (its predictor), how many of
  // them hold values (0 after refresh_derivatives) and the step they were taken with.
  std::vector<double> a_older, a_oldest;  // (nv)
  std::vector<double> lambda_older, lambda_oldest;  // (nc) ALI3-P's multipliers alike
  int a_history = 0;
  double a_history_h = 0.0;
  std::vector<double> q_save, v_save, a_save, x_save, lambda_save;  // last good state (step())
  // Last evaluation's failure (inside dynamics).
  Status status;
  int newton_iterations = 0;   // of the last implicit step

  bool has_dense_matrices() const { return Mz.size() == Qz.size() * Qz.size(); }
};

// Open trees up to this many velocity coordinates keep the dense Mz and A (tests, benchmarks and the
// penalty solve of small trees read them); larger trees only the O(n) buffers. Models with cut
// joints always have them (their size is limited by dsl::kMaxLoopCoordinates).
inline constexpr int kDenseTreeCoordinates = 1000;

Workspace make_workspace(const Model& m);
// Only the parts the kinematics fill (fwd_position_base_to_tip, fwd_velocity_base_to_tip) and the
// element contexts read: for a model that is built to be checked and never stepped (a 20,000-body
// chain: ~8 MB instead of ~22). A model with loops gets the whole workspace: its assembly closes them.
Workspace make_kinematics_workspace(const Model& m);

}  // namespace hudsim::physics
