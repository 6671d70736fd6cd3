// Implicit trapezoidal rule in relative coordinates. Unknown: zddot_{n+1} = a; then
//   zdot_{n+1} = zdot_n + h/2 (a_n + a),  z_{n+1} = z_n "+" h/2 (zdot_n + zdot_{n+1})
// (Euler parameters advanced by the exact finite rotation of the mean angular velocity).
// Penalty closure: Newton on (Mz + a Phi_z^T Phi_z) a = Q~ with that matrix as tangent.
// ALI3-P: Newton on  Mz a - Qz + Phi_z^T (alpha Phi + lambda) = 0, tangent Mz + h^2/4 alpha Phi_z^T Phi_z,
// lambda <- lambda + alpha Phi per iteration; then mass-orthogonal projections
//   T zdot* = Mz zdot,   T zddot* = Mz zddot - h^2/4 alpha Phi_z^T (Phidot_z zdot*)
// (T = Mz + h^2/4 alpha Phi_z^T Phi_z is positive definite even for redundant constraints).
// The multiplier update contracts the error of lambda along each constraint direction by
// 1 / (1 + h^2/4 alpha mu), mu a generalised eigenvalue of (Phi_z^T Phi_z, Mz). Near a singular
// position mu -> 0 for the directions that degenerate (N-four-bar: mu ~ 3e-6, rate 0.97), and the
// iteration stalls (the missing geometric stiffness h^2/4 d(Phi_z^T lambda)/dz ~ 1e-4 Mz is not
// the cause). The converged solution (Phi = 0) does not depend on alpha, so when an increment
// is not below a quarter of the previous one the step raises alpha tenfold (method of multipliers
// with an increasing penalty; at most 1e4 alpha). It costs nothing per iteration (T is refactored
// anyway); away from singular positions it acts only in the first step, where lambda starts at 0.
// The projections keep the model's alpha.
// Start: the step needs a_n consistent with the constraints. refresh_derivatives takes it (and
// the multipliers) from the acceleration-level augmented Lagrangian (ali3p_start_dynamics) for
// ALI3-P, from the Lagrange solve for kLagrange: a penalty solve with ALI3-P's large alpha is
// badly conditioned and made the whole run first order.
// Stop test (penalty, Lagrange and ALI3-P alike):
//   h^2/4 |da| <= max(newton_tolerance (h |v| + h^2/4 |a|), 1e-4 h^2/12 |a - a_n|) + 64 eps (1 + |q|)
// (max norms; the last term is the round-off floor of the corrections). Relative to the step's
// own displacement, the error the iterations leave adds up to newton_tolerance times the distance
// travelled, at any step; an absolute bound adds up with the number of steps (it stalled the
// error at ~1e-10 rad per step). The second bound is the rule's own local error, h^3/12 |a'| with
// a' ~ (a - a_n) / h: a correction below 1e-4 of what the rule misses in the step cannot change
// the order, and at coarse steps (h = 1.3 ms) it often ends the iterations after the first
// correction of the extrapolated guess. At fine steps the truncation error falls as h^3 and the
// displacement bound takes over, so the convergence tests keep ratio 4.0 down to 3e-9 rad. The
// share is what conservation allows: the iteration's residual is not structure-preserving, and
// the stiff flyball's axial angular momentum drifts 6.9e-6 (relative, 5 s) at a share of 1e-3,
// 1.9e-6 at 2e-4, below 1e-6 at 1e-4 (mb_validation_test.cpp).
// Speed: the iterations start from a (and ALI3-P's lambda) extrapolated quadratically from the
// last three steps, whose error ~h^3 a^(3) is often below the stop test already after the first
// correction (four-bar at 1.3 ms: 2.09 penalty, 2.41 ALI3-P iterations per step; 2.83 and 2.58
// with the displacement bound alone, 3.5 and 3.0 with a_n as the guess); open trees (no closure rows) evaluate each iteration by
// the O(n) articulated-body recursion, not Mz and its LDL^T (13-body chain: half the time). A
// stop test from the contraction rate (Hairer & Wanner's theta / (1 - theta) |da|) was tried and
// dropped: the rate of the first two increments is not the rate of the error (ALI3-P's
// multipliers converge behind a), and at the same tolerance the four-bar's crank ended 1e-4 rad
// from the converged run after 10 s, against 1e-7 with this test.
#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "physics/multibody/mb_dynamics.h"
#include "physics/multibody/mb_integrators.h"
#include "physics/multibody/mb_kinematics.h"
#include "physics/multibody/mb_ldlt.h"
#include "physics/multibody/mb_loop_closure.h"

namespace hudsim::physics {

bool refresh_derivatives(const Model& m, State& s, Workspace& ws) {
  // ALI3-P: consistent accelerations and their multipliers (ali3p_start_dynamics), so that the
  // first step starts from the solution of the constrained equations, not from a penalty solve.
  if (!forward_dynamics(m, s.t, s.q.data(), s.v.data(), s.x.data(), s.a.data(), ws)) return false;
  if (m.loop.method == LoopMethod::kAli3p)
    std::copy(ws.tmp_c.begin(), ws.tmp_c.begin() + m.dynamic_row_count(), s.lambda.begin());
  std::copy(ws.xdot.begin(), ws.xdot.end(), ws.xd_prev.begin());
  ws.a_history = 0;
  s.derivatives_valid = true;
  return true;
}

namespace {

// (q, v, x) at the end of the step for the acceleration guess a.
void predict(const Model& m, const State& s0q, Workspace& ws, const double* a, double h, State& s) {
  const int nv = m.nv;
  for (int i = 0; i < nv; ++i) {
    s.v[i] = ws.v_prev[i] + 0.5 * h * (ws.a_prev[i] + a[i]);
    ws.tmp[i] = 0.5 * h * (ws.v_prev[i] + s.v[i]);
  }
  std::copy(ws.q_prev.begin(), ws.q_prev.end(), s.q.begin());
  advance_positions(m, s.q.data(), ws.tmp.data());
  for (int i = 0; i < m.nx; ++i) s.x[i] = ws.x_prev[i] + 0.5 * h * (ws.xd_prev[i] + ws.xdot[i]);
}

double max_abs_diff(int n, const double* a, const double* b) {
  double d = 0.0;
  for (int i = 0; i < n; ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}
// Share of the step's truncation error the iterations may leave (stop test, see the header).
constexpr double kTruncationShare = 1e-4;
double max_abs(int n, const double* a) {
  double d = 0.0;
  for (int i = 0; i < n; ++i) d = std::max(d, std::abs(a[i]));
  return d;
}

// The scale of the stop test: the step's displacement h |v| + h^2/4 |a| (max norms).
double step_scale(const Model& m, const State& s, const double* a, double h) {
  return h * max_abs(m.nv, s.v.data()) + 0.25 * h * h * max_abs(m.nv, a);
}

}  // namespace

bool integrate_trapezoidal(const Model& m, State& s, Workspace& ws, double h) {
  const int nv = m.nv, nc = m.dynamic_row_count();
  if (!s.derivatives_valid && !refresh_derivatives(m, s, ws)) return false;
  std::copy(s.q.begin(), s.q.end(), ws.q_prev.begin());
  std::copy(s.v.begin(), s.v.end(), ws.v_prev.begin());
  std::copy(s.a.begin(), s.a.end(), ws.a_prev.begin());
  std::copy(s.x.begin(), s.x.end(), ws.x_prev.begin());
  std::copy(ws.xd_prev.begin(), ws.xd_prev.end(), ws.xdot.begin());
  double* a = s.a.data();
  const bool ali3p = m.loop.method == LoopMethod::kAli3p && nc > 0;
  // Guess: a_n extrapolated from the previous steps (taken with the same h), quadratically once two
  // are known: the first increment is then ~h^3 a^(3) instead of ~h a' (a_n) or ~h^2 a'' (linear),
  // which saves one or two iterations on smooth motion. ALI3-P extrapolates its multipliers alike.
  if (ws.a_history > 0 && ws.a_history_h != h) ws.a_history = 0;
  for (int i = 0; i < nv; ++i) {
    const double an = a[i];
    if (ws.a_history >= 2) a[i] = 3.0 * (an - ws.a_older[i]) + ws.a_oldest[i];
    else if (ws.a_history == 1) a[i] = 2.0 * an - ws.a_older[i];
    ws.a_oldest[i] = ws.a_older[i];
    ws.a_older[i] = an;
  }
  if (ali3p) {
    for (int c = 0; c < nc; ++c) {
      const double ln = s.lambda[c];
      if (ws.a_history >= 2) s.lambda[c] = 3.0 * (ln - ws.lambda_older[c]) + ws.lambda_oldest[c];
      else if (ws.a_history == 1) s.lambda[c] = 2.0 * ln - ws.lambda_older[c];
      ws.lambda_oldest[c] = ws.lambda_older[c];
      ws.lambda_older[c] = ln;
    }
  }
  const double t1 = s.t + h;
  const double h2_4 = 0.25 * h * h;
  const double alpha = m.loop.alpha;
  double alpha_it = alpha;      // penalty of this iteration (raised when the iteration stalls)
  double alpha_solved = alpha;  // penalty of the previous iteration's solve (its lambda update)
  double prev_step = 0.0;       // ALI3-P: the previous increment (raising alpha)
  double prev_increment = 0.0;  // the previous increment (the noise test)
  const bool penalty = !ali3p && nc > 0 && m.loop.method == LoopMethod::kPenalty;
  const double penalty_noise =
      penalty ? 1e3 * DBL_EPSILON * alpha / (m.loop.mass_scale > 0.0 ? m.loop.mass_scale : 1.0) : 0.0;
  const double tol = m.newton_tolerance;  // relative (Model::newton_tolerance)
  // Round-off floor of the corrections: the positions and closure values the iterations see carry
  // errors of a few ulps, which the constraint terms amplify to ~10 ulps of a radian (metre) in
  // h^2/4 da; below it the increments are noise (measured: 1-4e-15 on both test four-bars).
  const double roundoff = 64.0 * DBL_EPSILON * (1.0 + max_abs(m.nq, s.q.data()));
  bool converged = false;
  int it = 0;
  for (; it < m.max_newton_iterations; ++it) {
    predict(m, s, ws, a, h, s);
    double step_size;
    if (!ali3p) {
      // forward_dynamics: open trees take the O(n) articulated-body recursion, no Mz or LDL^T
      std::copy(a, a + nv, ws.a_iter.begin());
      if (!forward_dynamics(m, t1, s.q.data(), s.v.data(), s.x.data(), ws.a_iter.data(), ws)) return false;
      step_size = h2_4 * max_abs_diff(nv, a, ws.a_iter.data());
      std::copy(ws.a_iter.begin(), ws.a_iter.end(), a);
    } else {
      if (!evaluate_terms(m, t1, s.q.data(), s.v.data(), s.x.data(), ws)) return false;
      // lambda_{i+1} = lambda_i + alpha Phi_{i+1} (Phi after the previous Newton correction)
      if (it > 0)
        for (int c = 0; c < nc; ++c) s.lambda[c] += alpha_solved * ws.phi[c];
      alpha_solved = alpha_it;
      // residual r = Mz a - Qz + Phi_z^T (alpha Phi + lambda);  T da = -r
      for (int i = 0; i < nv; ++i) {
        double r = -ws.Qz[i];
        const double* Mi = ws.Mz.data() + i * nv;
        for (int k = 0; k < nv; ++k) r += Mi[k] * a[k];
        ws.rhs[i] = -r;
      }
      for (int c = 0; c < nc; ++c) ws.tmp_c[c] = alpha_it * ws.phi[c] + s.lambda[c];
      add_constraint_force(m, -1.0, ws.Phi_z.data(), ws.tmp_c.data(), ws.rhs.data());
      std::copy(ws.Mz.begin(), ws.Mz.end(), ws.A.begin());
      add_constraint_stiffness(m, h2_4 * alpha_it, ws.Phi_z.data(), ws.A.data());
      const int bad = ldlt_factor(ws.A.data(), nv, ws.tmp.data());
      if (bad >= 0) {
        ws.status = Status{Status::kSingular, m.v_body[bad], m.v_body[bad] - 1, -1, t1};
        return false;
      }
      ldlt_solve(ws.A.data(), nv, ws.rhs.data());
      double dmax = 0.0;
      for (int i = 0; i < nv; ++i) {
        a[i] += ws.rhs[i];
        dmax = std::max(dmax, std::abs(ws.rhs[i]));
      }
      step_size = h2_4 * dmax;
      // linear convergence slower than 1/4 well above round-off: the multiplier update stalls (see
      // the header)
      if (it > 0 && step_size > 0.25 * prev_step && step_size > 64.0 * roundoff)
        alpha_it = std::min(10.0 * alpha_it, 1e4 * alpha);
      prev_step = step_size;
    }
    if (!std::isfinite(step_size)) break;
    const double scale = step_scale(m, s, a, h);
    // Round-off of the solves: penalty's alpha Phi_z^T Phi_z makes it ~eps alpha / m_loop of a
    // (3e8 eps by default), and ALI3-P's raised penalty near singular positions (1e4 alpha) ~1e-13
    // rad per step. Once the increments stop contracting below 1e-6 (penalty) or 1e-8 (ALI3-P)
    // of the step's displacement they are that noise, and further iterations change nothing.
    // Near a turning point (v ~ 0) the displacement is tiny while penalty's round-off stays
    // ~eps alpha / m_loop of the accelerations the constraint forces balance: measured 1e-12 in
    // h^2/4 a on the spatial crank-rocker (mb_integrators_test.cpp), so its increments are also
    // taken as noise below 1e3 eps alpha / m_loop of h^2/4 |a| (6.7e-5 at the default alpha).
    const double noise_level = penalty ? 1e-6 : ali3p ? 1e-8 : 0.0;
    const bool noise = it >= 2 && step_size >= 0.5 * prev_increment &&
                       (step_size <= noise_level * scale || step_size <= penalty_noise * h2_4 * max_abs(nv, a));
    prev_increment = step_size;
    // The step's own truncation error, h^3/12 |a'| ~ h^2/12 |a_{n+1} - a_n|: a correction below
    // kTruncationShare of it changes the solution by a fraction of what the rule itself misses.
    const double truncation = kTruncationShare * (h * h / 12.0) * max_abs_diff(nv, a, ws.a_prev.data());
    if (step_size <= std::max(tol * scale, truncation) + roundoff || noise) {
      converged = true;
      ++it;
      break;
    }
  }
  ws.newton_iterations = it;
  if (!converged) {
    // name the coordinate that moved most in the last iteration
    ws.status = Status{Status::kNewtonFailed, -1, -1, -1, t1};
    return false;
  }
  predict(m, s, ws, a, h, s);
  if (ali3p) {
    // Mass-orthogonal projections at the converged positions. The velocity projection needs
    // Phi_z only (positions): the velocity pass waits for the projected velocities.
    fwd_position_base_to_tip(m, s.q.data(), ws);
    closure_terms(m, ws, ClosureRows::kDynamic);
    std::copy(ws.Mz.begin(), ws.Mz.end(), ws.A.begin());
    add_constraint_stiffness(m, h2_4 * alpha, ws.Phi_z.data(), ws.A.data());
    const int bad = ldlt_factor(ws.A.data(), nv, ws.tmp.data());
    if (bad >= 0) {
      ws.status = Status{Status::kSingular, m.v_body[bad], m.v_body[bad] - 1, -1, t1};
      return false;
    }
    for (int i = 0; i < nv; ++i) {
      double r = 0.0;
      const double* Mi = ws.Mz.data() + i * nv;
      for (int k = 0; k < nv; ++k) r += Mi[k] * s.v[k];
      ws.rhs[i] = r;
    }
    ldlt_solve(ws.A.data(), nv, ws.rhs.data());
    std::copy(ws.rhs.begin(), ws.rhs.end(), s.v.begin());
    fwd_velocity_base_to_tip(m, s.v.data(), ws);
    closure_terms(m, ws, ClosureRows::kDynamic);
    for (int i = 0; i < nv; ++i) {
      double r = 0.0;
      const double* Mi = ws.Mz.data() + i * nv;
      for (int k = 0; k < nv; ++k) r += Mi[k] * a[k];
      ws.rhs[i] = r;
    }
    add_constraint_force(m, -h2_4 * alpha, ws.Phi_z.data(), ws.bias.data(), ws.rhs.data());
    ldlt_solve(ws.A.data(), nv, ws.rhs.data());
    std::copy(ws.rhs.begin(), ws.rhs.end(), s.a.begin());
  }
  normalize_positions(m, s.q.data());
  std::copy(ws.xdot.begin(), ws.xdot.end(), ws.xd_prev.begin());
  s.derivatives_valid = true;
  ws.a_history = std::min(ws.a_history + 1, 2);  // a_older holds a_n of this step
  ws.a_history_h = h;
  return true;
}

}  // namespace hudsim::physics
