#include "physics/multibody/mb_forces.h"

#include <cmath>

namespace hudsim::physics {

ElementContext element_context(const Model& m, double t, const double* q, const double* v, Workspace& ws) {
  ElementContext ctx;
  ctx.t = t;
  ctx.bodies = std::span<const BodyKinematics>(ws.body.data(), ws.body.size());
  ctx.z = std::span<const double>(q, static_cast<std::size_t>(m.nq));
  ctx.zdot = std::span<const double>(v, static_cast<std::size_t>(m.nv));
  ctx.inputs = &ws.inputs;
  ctx.coupling = &ws.coupling;
  return ctx;
}

void couple_elements(const Model& m, const ElementContext& ctx, const double* x, Workspace& ws) {
  ws.coupling.reset();
  for (std::size_t e = 0; e < m.elements.size(); ++e) {
    const std::size_t n = m.elements[e]->state_count();
    m.elements[e]->couple(ctx, std::span<const double>(x + m.element_state_start[e], n));
  }
}

bool applied_loads(const Model& m, double t, const double* q, const double* v, const double* x, Workspace& ws) {
  // A model without applied loads (gravity is applied per body in the mass-matrix pass) keeps
  // the zeros make_workspace() wrote: nothing here would change them.
  if (m.springs.empty() && m.point_loads.empty() && m.joint_forces.empty() && m.elements.empty()) return true;
  ws.loads.clear();
  for (int i = 0; i < m.nv; ++i) ws.Qjoint[i] = 0.0;
  for (const Spring& s : m.springs) {
    const BodyKinematics& A = ws.body[s.body_a];
    const BodyKinematics& B = ws.body[s.body_b];
    const Vec3 pA = A.point_position(s.p_AcmA_A), pB = B.point_position(s.p_BcmB_B);
    const Vec3 d = pB - pA;
    const double L = d.norm();
    if (!(L > 1e-12)) continue;  // coincident attachment points: no direction
    const Vec3 e = d / L;
    const double Ldot = e.dot(B.point_velocity(pB) - A.point_velocity(pA));
    const double F = s.stiffness * (L - s.rest_length) + s.damping * Ldot;
    ws.loads.add_force_between(BodyIndex{s.body_a}, pA, BodyIndex{s.body_b}, pB, F * e);
  }
  for (const PointLoad& l : m.point_loads) {
    const Vec3 p = ws.body[l.body].point_position(l.p_BcmP_B);
    ws.loads.add_force_at(BodyIndex{l.body}, l.f_W, p);
    ws.loads.add_torque(BodyIndex{l.body}, l.t_W);
  }
  for (const JointForce& f : m.joint_forces) ws.Qjoint[f.v_index] += f.value;
  if (!m.elements.empty()) {
    const ElementContext ctx = element_context(m, t, q, v, ws);
    couple_elements(m, ctx, x, ws);
    for (std::size_t e = 0; e < m.elements.size(); ++e) {
      ForceElement& el = *m.elements[e];
      const std::size_t n = el.state_count();
      const std::size_t s0 = static_cast<std::size_t>(m.element_state_start[e]);
      el.evaluate(ctx, std::span<const double>(x + s0, n), std::span<double>(ws.xdot.data() + s0, n), ws.loads);
      for (std::size_t i = 0; i < n; ++i)
        if (!std::isfinite(ws.xdot[s0 + i])) {
          ws.status = Status{Status::kNonFinite, -1, -1, static_cast<int>(e), t};
          return false;
        }
    }
    const auto jf = ws.loads.joint_forces();
    for (int i = 0; i < m.nv; ++i) ws.Qjoint[i] += jf[static_cast<std::size_t>(i)];
  }
  return true;
}

}  // namespace hudsim::physics
