#include "physics/multibody/mb_state.h"

#include <fmt/format.h>

#include <stdexcept>

#include "dsl/desc_mechanism.h"
#include "physics/multibody/mb_articulated.h"

namespace hudsim::physics {

State make_state(const Model& m) {
  State s;
  s.q = m.q0;
  s.v = m.v0;
  s.a.assign(m.nv, 0.0);
  s.x.assign(m.nx, 0.0);
  for (std::size_t e = 0; e < m.elements.size(); ++e) {
    const std::size_t n = m.elements[e]->state_count();
    m.elements[e]->initial_state(std::span<double>(s.x.data() + m.element_state_start[e], n));
  }
  s.lambda.assign(m.constraint_count(), 0.0);
  return s;
}

namespace {

// What the kinematics fill: body poses and velocities, joint frames, joint vectors b.
void size_kinematics(const Model& m, Workspace& ws) {
  const std::size_t nb = m.bodies.size(), nj = m.joints.size(), nv = m.nv;
  ws.body.assign(nb, BodyKinematics{});
  ws.p_WFo.assign(nj, Vec3::Zero());
  ws.R_WF.assign(nj, Mat3::Identity());
  ws.b.assign(nv, Vec6::Zero());
  ws.Z.assign(nb, Vec6::Zero());
  ws.D.assign(nb, Vec6::Zero());
}

}  // namespace

Workspace make_workspace(const Model& m) {
  Workspace ws;
  const std::size_t nb = m.bodies.size();
  const std::size_t nv = m.nv, nq = m.nq, nc = m.rows.size(), nx = m.nx;
  size_kinematics(m, ws);
  ws.MA.assign(nb, Workspace::Composite{});
  // Dense matrices: models with loops (limited by dsl::kMaxLoopCoordinates) and small trees.
  const bool dense = !m.rows.empty() || m.nv <= kDenseTreeCoordinates;
  if (!m.rows.empty() && m.nv > dsl::kMaxLoopCoordinates)
    throw std::invalid_argument(fmt::format(
        "the mechanism has cut joints and {} velocity coordinates; closed loops are solved with dense matrices, "
        "limit {} coordinates",
        m.nv, dsl::kMaxLoopCoordinates));
  ws.Mz.assign(dense ? nv * nv : 0, 0.0);
  ws.Qz.assign(nv, 0.0);
  ws.Qjoint.assign(nv, 0.0);
  ws.phi.assign(nc, 0.0);
  ws.phidot.assign(nc, 0.0);
  ws.bias.assign(nc, 0.0);
  ws.Phi_z.assign(nc * nv, 0.0);
  ws.A.assign(dense ? nv * nv : 0, 0.0);
  ws.rhs.assign(nv, 0.0);
  ws.tmp.assign(nv, 0.0);
  ws.tmp_c.assign(nc, 0.0);
  ws.MinvPt.assign(nc * nv, 0.0);
  ws.S.assign(nc * nc, 0.0);
  ws.loads.resize(nb, nv);
  ws.xdot.assign(nx, 0.0);
  ws.q_stage.assign(nq, 0.0);
  ws.v_stage.assign(nv, 0.0);
  ws.x_stage.assign(nx, 0.0);
  for (int k = 0; k < 4; ++k) {
    ws.kq[k].assign(nq, 0.0);
    ws.kv[k].assign(nv, 0.0);
    ws.kx[k].assign(nx, 0.0);
  }
  ws.q_prev.assign(nq, 0.0);
  ws.v_prev.assign(nv, 0.0);
  ws.a_prev.assign(nv, 0.0);
  ws.x_prev.assign(nx, 0.0);
  ws.a_iter.assign(nv, 0.0);
  ws.a_older.assign(nv, 0.0);
  ws.a_oldest.assign(nv, 0.0);
  ws.lambda_older.assign(nc, 0.0);
  ws.lambda_oldest.assign(nc, 0.0);
  ws.q_save.assign(nq, 0.0);
  ws.v_save.assign(nv, 0.0);
  ws.a_save.assign(nv, 0.0);
  ws.x_save.assign(nx, 0.0);
  ws.lambda_save.assign(nc, 0.0);
  ws.xd_prev.assign(nx, 0.0);
  articulated_workspace(m, ws);
  return ws;
}

Workspace make_kinematics_workspace(const Model& m) {
  if (m.constraint_count() > 0) return make_workspace(m);  // the assembly solves the loops densely
  Workspace ws;
  size_kinematics(m, ws);
  return ws;
}

std::string describe(const Model& m, const Status& s) {
  const char* what = "ok";
  switch (s.code) {
    case Status::kOk: return "ok";
    case Status::kNonFinite: what = "non-finite value (NaN or infinity)"; break;
    case Status::kDiverged: what = "divergence (velocity beyond the model's limit)"; break;
    case Status::kNewtonFailed: what = "Newton iterations did not converge"; break;
    case Status::kSingular: what = "singular mass matrix"; break;
    case Status::kElementFailed: what = "element failed"; break;
  }
  std::string where;
  if (s.joint >= 0 && s.joint < static_cast<int>(m.joints.size()))
    where += fmt::format(" at joint '{}'", m.joints[s.joint].name);
  if (s.body >= 0 && s.body < m.body_count()) where += fmt::format(" (body '{}')", m.bodies[s.body].name);
  if (s.element >= 0 && s.element < static_cast<int>(m.elements.size()))
    where += fmt::format(" in element '{}'", m.elements[s.element]->name());
  if (s.code == Status::kElementFailed && s.element >= 0 && s.element < static_cast<int>(m.elements.size()))
    where += fmt::format(": {}", m.elements[s.element]->step_failure());
  std::string help;
  if (s.code == Status::kSingular) {
    if (s.joint >= 0)
      help = fmt::format(
          "; the bodies that joint moves have no mass or inertia along one of its coordinates (give them a "
          "positive inertia about its axis, or lock the coordinate with a fixed joint)");
    else
      help = "; the loop-closure equations are degenerate here (check the cut joints' frames)";
    if (!m.rows.empty() && m.loop.method != LoopMethod::kAli3p)
      help += ", or close the loops by ALI3-P (integrator = trapezoidal, loop_closure = ali3p), which also "
              "solves mass matrices that are singular only off the constraints";
  }
  return fmt::format("t = {:.6g} s: {}{}{}", s.t, what, where, help);
}

}  // namespace hudsim::physics
