#include "physics/multibody/mb_step.h"

#include <algorithm>
#include <cmath>

#include "physics/multibody/mb_forces.h"
#include "physics/multibody/mb_integrators.h"
#include "physics/multibody/mb_kinematics.h"

namespace hudsim::physics {

namespace {
int joint_of_q(const Model& m, int i) {
  for (int j = 0; j < static_cast<int>(m.joints.size()); ++j)
    if (i >= m.joints[j].q_start && i < m.joints[j].q_start + m.joints[j].nq) return j;
  return -1;
}
int element_of_x(const Model& m, int i) {
  int e = -1;
  for (int k = 0; k < static_cast<int>(m.element_state_start.size()); ++k)
    if (i >= m.element_state_start[k]) e = k;
  return e;
}
// begin_step (after a coupling pass at the start state) or end_step of every element; returns the
// first element that reports step_failure(), or -1.
int element_hooks(const Model& m, State& s, Workspace& ws, bool begin) {
  fwd_position_base_to_tip(m, s.q.data(), ws);
  fwd_velocity_base_to_tip(m, s.v.data(), ws);
  const ElementContext ctx = element_context(m, s.t, s.q.data(), s.v.data(), ws);
  if (begin) couple_elements(m, ctx, s.x.data(), ws);
  for (std::size_t e = 0; e < m.elements.size(); ++e) {
    const std::size_t n = m.elements[e]->state_count();
    const std::span<double> x(s.x.data() + m.element_state_start[e], n);
    if (begin) m.elements[e]->begin_step(ctx, m.h, x);
    else m.elements[e]->end_step(ctx, m.h, x);
  }
  for (std::size_t e = 0; e < m.elements.size(); ++e)
    if (!m.elements[e]->step_failure().empty()) return static_cast<int>(e);
  return -1;
}
}  // namespace

Status check_state(const Model& m, const State& s) {
  for (int i = 0; i < m.nq; ++i)
    if (!std::isfinite(s.q[i])) {
      const int j = joint_of_q(m, i);
      return Status{Status::kNonFinite, j >= 0 ? j + 1 : -1, j, -1, s.t};
    }
  for (int i = 0; i < m.nv; ++i) {
    if (!std::isfinite(s.v[i])) return Status{Status::kNonFinite, m.v_body[i], m.v_body[i] - 1, -1, s.t};
    if (std::abs(s.v[i]) > m.divergence_speed) return Status{Status::kDiverged, m.v_body[i], m.v_body[i] - 1, -1, s.t};
  }
  for (int i = 0; i < m.nx; ++i)
    if (!std::isfinite(s.x[i])) return Status{Status::kNonFinite, -1, -1, element_of_x(m, i), s.t};
  return Status{};
}

Status step(const Model& m, State& s, Workspace& ws) {
  // keep the last good state (the integrators overwrite s)
  std::copy(s.q.begin(), s.q.end(), ws.q_save.begin());
  std::copy(s.v.begin(), s.v.end(), ws.v_save.begin());
  std::copy(s.x.begin(), s.x.end(), ws.x_save.begin());
  std::copy(s.a.begin(), s.a.end(), ws.a_save.begin());
  std::copy(s.lambda.begin(), s.lambda.end(), ws.lambda_save.begin());
  int failed = -1;
  if (!m.elements.empty()) {
    failed = element_hooks(m, s, ws, true);
    s.derivatives_valid = false;
  }
  ws.status = Status{};
  bool ok;
  if (failed >= 0) {
    ok = false;
    ws.status = Status{Status::kElementFailed, -1, -1, failed, s.t};
  } else if (m.integrator == Integrator::kRk4) {
    ok = integrate_rk4(m, s, ws, m.h);
  } else {
    ok = integrate_trapezoidal(m, s, ws, m.h);
    // Newton failed (e.g. at a singular position of a loop): retry with 2, 4, then 8 sub-steps.
    for (int n = 2; !ok && ws.status.code == Status::kNewtonFailed && n <= 8; n *= 2) {
      std::copy(ws.q_save.begin(), ws.q_save.end(), s.q.begin());
      std::copy(ws.v_save.begin(), ws.v_save.end(), s.v.begin());
      std::copy(ws.x_save.begin(), ws.x_save.end(), s.x.begin());
      std::copy(ws.a_save.begin(), ws.a_save.end(), s.a.begin());
      std::copy(ws.lambda_save.begin(), ws.lambda_save.end(), s.lambda.begin());
      s.derivatives_valid = false;
      ws.status = Status{};
      ok = true;
      const double t0 = s.t;
      for (int k = 0; k < n && ok; ++k) {
        ok = integrate_trapezoidal(m, s, ws, m.h / n);
        s.t += m.h / n;
      }
      s.t = t0;
      if (ok) break;
    }
  }
  Status st = ok ? check_state(m, s) : ws.status;
  const double t0 = s.t;
  if (st.ok()) {
    s.t += m.h;
    if (!m.elements.empty()) {
      failed = element_hooks(m, s, ws, false);
      st = failed >= 0 ? Status{Status::kElementFailed, -1, -1, failed, s.t} : check_state(m, s);
    }
    if (st.ok()) {
      ++s.steps;
      return st;
    }
  }
  s.t = t0;
  st.t = t0 + m.h;
  // restore the last good state
  std::copy(ws.q_save.begin(), ws.q_save.end(), s.q.begin());
  std::copy(ws.v_save.begin(), ws.v_save.end(), s.v.begin());
  std::copy(ws.x_save.begin(), ws.x_save.end(), s.x.begin());
  std::copy(ws.a_save.begin(), ws.a_save.end(), s.a.begin());
  std::copy(ws.lambda_save.begin(), ws.lambda_save.end(), s.lambda.begin());
  s.derivatives_valid = false;
  return st;
}

Status simulate_until(const Model& m, State& s, Workspace& ws, double t_end) {
  while (s.t < t_end - 0.5 * m.h) {
    const Status st = step(m, s, ws);
    if (!st.ok()) return st;
  }
  return Status{};
}

}  // namespace hudsim::physics
