#include "physics/multibody/mb_assembly.h"

#include <Eigen/Dense>
#include <Eigen/SVD>
#include <cmath>
#include <fmt/format.h>

#include "physics/multibody/mb_kinematics.h"
#include "physics/multibody/mb_loop_closure.h"

namespace hudsim::physics {

namespace {
using MatX = Eigen::MatrixXd;
using VecX = Eigen::VectorXd;

void closure_at(const Model& m, const State& s, Workspace& ws) {
  fwd_position_base_to_tip(m, s.q.data(), ws);
  fwd_velocity_base_to_tip(m, s.v.data(), ws);
  closure_terms(m, ws);
}
MatX jacobian(const Model& m, const Workspace& ws) {
  return Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      ws.Phi_z.data(), m.constraint_count(), m.nv);
}
// Weighted least-norm correction dz = -W J^T (J W J^T + mu I)^-1 r  (W = 0 on locked coordinates).
VecX least_norm(const Model& m, const MatX& J, const VecX& r) {
  VecX w = VecX::Ones(m.nv);
  for (const Joint& jt : m.joints)
    if (jt.locked_for_assembly) w.segment(jt.v_start, jt.nv).setZero();
  const MatX JW = J * w.asDiagonal();
  MatX S = JW * J.transpose();
  const double mu = 1e-12 * (1.0 + S.diagonal().cwiseAbs().maxCoeff());
  S.diagonal().array() += mu;
  const VecX y = S.ldlt().solve(r);
  return -(JW.transpose() * y);
}
}  // namespace

AssemblyResult assemble(const Model& m, State& s, Workspace& ws, double tolerance, int max_iterations) {
  AssemblyResult res;
  if (m.constraint_count() == 0) return res;
  const int nc = m.constraint_count();
  double err = 0.0;
  for (int it = 0; it < max_iterations; ++it) {
    closure_at(m, s, ws);
    err = closure_error(m, ws);
    res.iterations = it;
    if (err <= tolerance) break;
    const MatX J = jacobian(m, ws);
    const VecX r = Eigen::Map<const VecX>(ws.phi.data(), nc);
    VecX dz = least_norm(m, J, r);
    // limit the step (rotations of more than ~0.5 rad per iteration diverge on poor guesses)
    const double n = dz.cwiseAbs().maxCoeff();
    if (n > 0.5) dz *= 0.5 / n;
    advance_positions(m, s.q.data(), dz.data());
    normalize_positions(m, s.q.data());
  }
  closure_at(m, s, ws);
  err = closure_error(m, ws);
  res.closure_error = err;
  if (!(err <= std::max(tolerance * 100.0, 1e-9))) {
    int worst = 0;
    for (int r = 0; r < nc; ++r)
      if (std::abs(ws.phi[r]) > std::abs(ws.phi[worst])) worst = r;
    res.ok = false;
    res.cut_joint = m.cuts[m.rows[worst].cut].name;
    res.message = fmt::format(
        "no consistent assembly: the loop closed by cut joint '{}' cannot be closed (max |Phi| = {:.3g} after {} "
        "iterations); check the link lengths and the locked initial coordinates",
        m.cuts[m.rows[worst].cut].name, err, max_iterations);
    return res;
  }
  // Velocities: project onto Phi_z zdot = 0 (locked coordinates keep their velocities).
  const MatX J = jacobian(m, ws);
  const VecX v = Eigen::Map<const VecX>(s.v.data(), m.nv);
  const VecX dv = least_norm(m, J, J * v);
  for (int i = 0; i < m.nv; ++i) s.v[i] += dv[i];
  s.derivatives_valid = false;
  return res;
}

int constraint_rank(const Model& m, const State& s, Workspace& ws) {
  if (m.constraint_count() == 0 || m.nv == 0) return 0;
  closure_at(m, s, ws);
  const MatX J = jacobian(m, ws);
  Eigen::JacobiSVD<MatX> svd(J);
  const VecX sv = svd.singularValues();
  if (sv.size() == 0 || sv(0) == 0.0) return 0;
  int r = 0;
  for (int i = 0; i < sv.size(); ++i)
    if (sv(i) > 1e-9 * sv(0)) ++r;
  return r;
}

int degrees_of_freedom(const Model& m, const State& s, Workspace& ws) { return m.nv - constraint_rank(m, s, ws); }

}  // namespace hudsim::physics
