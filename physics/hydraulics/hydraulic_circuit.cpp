#include "physics/hydraulics/hydraulic_circuit.h"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

namespace hudsim::physics::hydraulics {
namespace {

constexpr int kMaxNewton = 12;
constexpr double kNewtonTolerance = 1.0e-3;  // Pa

// In-place LU with partial pivoting of a row-major n x n matrix, then solve for rhs (overwritten).
// Returns false when singular.
bool lu_solve(double* a, int* piv, double* rhs, std::size_t n) {
  for (std::size_t k = 0; k < n; ++k) {
    std::size_t p = k;
    double best = std::abs(a[k * n + k]);
    for (std::size_t i = k + 1; i < n; ++i) {
      const double v = std::abs(a[i * n + k]);
      if (v > best) best = v, p = i;
    }
    if (!(best > 0.0)) return false;
    piv[k] = static_cast<int>(p);
    if (p != k) {
      for (std::size_t j = 0; j < n; ++j) std::swap(a[k * n + j], a[p * n + j]);
      std::swap(rhs[k], rhs[p]);
    }
    const double inv = 1.0 / a[k * n + k];
    for (std::size_t i = k + 1; i < n; ++i) {
      const double f = a[i * n + k] * inv;
      if (f == 0.0) continue;
      a[i * n + k] = f;
      for (std::size_t j = k + 1; j < n; ++j) a[i * n + j] -= f * a[k * n + j];
      rhs[i] -= f * rhs[k];
    }
  }
  for (std::size_t k = n; k-- > 0;) {
    double s = rhs[k];
    for (std::size_t j = k + 1; j < n; ++j) s -= a[k * n + j] * rhs[j];
    rhs[k] = s / a[k * n + k];
  }
  return true;
}

}  // namespace

HydraulicCircuit::HydraulicCircuit(HydraulicsModel model, std::string name)
    : model_(std::move(model)), name_(std::move(name)) {
  const std::size_t nv = model_.volume_count, nn = model_.node_name.size();
  ws_p_n_.assign(nv, 0.0);
  ws_cap_.assign(nv, 0.0);
  ws_vol_.assign(nv, 0.0);
  ws_p_sub_.assign(nv, 0.0);
  ws_qf_sum_.assign(nv, 0.0);
  ws_branch_q_sum_.assign(model_.branch.size(), 0.0);
  ws_qf_.assign(nv, 0.0);
  ws_dv_.assign(nv, 0.0);
  ws_res_.assign(nv, 0.0);
  ws_jac_.assign(nv * nv, 0.0);
  ws_piv_.assign(nv, 0);
  ws_p_.assign(nn, 0.0);
  for (std::size_t i = nv; i < nn; ++i) ws_p_[i] = model_.node_fixed_pressure[i];
  ws_p_pred_ = ws_p_;
  ws_opening_.assign(model_.branch.size(), 0.0);
  ws_branch_q_.assign(model_.branch.size(), 0.0);
  ws_pump_q_.assign(model_.pump.size(), 0.0);
  ws_spool_end_.assign(model_.valve.size(), 0.0);
  const std::size_t nc = model_.cylinder.size();
  ws_s_n_.assign(nc, 0.0);
  energy_strokes_.assign(nc, 0.0);
  ws_v_n_.assign(nc, 0.0);
  ws_s_.assign(nc, 0.0);
  ws_v_.assign(nc, 0.0);
  ws_force_.assign(nc, 0.0);
  ws_friction_.assign(nc, 0.0);
}

void HydraulicCircuit::initial_state(std::span<double> x) const {
  for (std::size_t i = 0; i < model_.volume_count; ++i) x[i] = model_.volume_initial_pressure[i];
  for (std::size_t v = 0; v < model_.valve.size(); ++v) x[model_.spool_state(v)] = model_.valve[v].initial_spool;
  for (int k = 0; k < 3; ++k) x[model_.energy_state() + k] = 0.0;
}

void HydraulicCircuit::cylinder_kinematics(const ElementContext& ctx, std::size_t c, double& s, double& sdot) const {
  const auto& cyl = model_.cylinder[c];
  const BodyKinematics& a = ctx.bodies[static_cast<std::size_t>(cyl.body_a.value)];
  const BodyKinematics& b = ctx.bodies[static_cast<std::size_t>(cyl.body_b.value)];
  const Vec3 p_WA = a.point_position(cyl.p_AcmA_A);
  const Vec3 p_WB = b.point_position(cyl.p_BcmB_B);
  const Vec3 p_AB_W = p_WB - p_WA;
  const double length = p_AB_W.norm();
  const Vec3 e_AB_W = length > 0.0 ? Vec3(p_AB_W / length) : Vec3::UnitX();
  s = length - cyl.closed_length;
  sdot = (b.point_velocity(p_WB) - a.point_velocity(p_WA)).dot(e_AB_W);
}

double HydraulicCircuit::node_volume(std::size_t i, std::span<const double> s) const {
  double v = model_.volume_base[i];
  for (std::size_t c = 0; c < model_.cylinder.size(); ++c) {
    const auto& cyl = model_.cylinder[c];
    const double sc = std::clamp(s[c], 0.0, cyl.stroke);
    if (cyl.node_a == static_cast<int>(i)) v += cyl.dead_a + cyl.area_a * sc;
    if (cyl.node_b == static_cast<int>(i)) v += cyl.dead_b + cyl.area_b * (cyl.stroke - sc);
  }
  return v;
}

double HydraulicCircuit::spool_reference(const ElementContext& ctx, std::size_t v) const {
  const auto& valve = model_.valve[v];
  double input = 0.0;
  if (ctx.inputs) {
    using In = dsl::HydraulicDirectionalValveDesc::Input;
    if (valve.input == In::kLoaderLift) input = ctx.inputs->loader_lift;
    if (valve.input == In::kLoaderTilt) input = ctx.inputs->loader_tilt;
    if (valve.input == In::kChannel) input = ctx.inputs->channel[static_cast<std::size_t>(valve.channel)];
  } else {
    return valve.initial_spool;  // no driver: hold the authored spool position
  }
  if (valve.input == dsl::HydraulicDirectionalValveDesc::Input::kNone) return valve.initial_spool;
  return std::clamp(valve.gain * input, -1.0, 1.0);
}

double HydraulicCircuit::pump_speed(const ElementContext& ctx, std::size_t k) const {
  const auto& p = model_.pump[k];
  if (p.driven_by_engine && ctx.coupling) return ctx.coupling->engine_speed * p.gear_ratio;
  return p.constant_speed;
}

void HydraulicCircuit::branch_flow(std::size_t bi, double dp, double& q, double& dq) const {
  const auto& b = model_.branch[bi];
  q = 0.0;
  dq = 0.0;
  switch (b.kind) {
    case BranchKind::kOrifice: {
      if (b.cv > 0.0) {
        const FlowAndSlope f = turbulent_flow(dp, model_.transition_pressure);
        q = b.cv * f.q;
        dq = b.cv * f.dq_dp;
      }
      q += b.laminar * dp;
      dq += b.laminar;
      break;
    }
    case BranchKind::kLeak:
      q = b.laminar * dp;
      dq = b.laminar;
      break;
    case BranchKind::kValveEdge: {
      const double x = ws_opening_[bi];
      if (x > 0.0) {
        const FlowAndSlope f = turbulent_flow(dp, model_.transition_pressure);
        q = b.cv * x * f.q;
        dq = b.cv * x * f.dq_dp;
      }
      break;
    }
    case BranchKind::kRelief:
      if (dp > b.crack) {
        q = b.laminar * (dp - b.crack);
        dq = b.laminar;
      }
      break;
    case BranchKind::kCheck: {
      if (dp > b.crack) {
        const double u = (dp - b.crack) / b.open_range;
        const FlowAndSlope f = turbulent_flow(dp, model_.transition_pressure);
        if (u < 1.0) {
          q = b.cv * u * f.q;
          dq = b.cv * (u * f.dq_dp + f.q / b.open_range);
        } else {
          q = b.cv * f.q;
          dq = b.cv * f.dq_dp;
        }
      }
      break;
    }
  }
}

// Implicit Euler for the volume pressures with the predicted swept volume ws_dv_:
//   C_i (p_i - p_n,i) = h (sum of branch and pump inflows at p) - dV_i.
double HydraulicCircuit::newton_iteration(double h, const double* p_base, double damping) {
  const std::size_t nv = model_.volume_count;
  for (std::size_t i = 0; i < nv; ++i) {
    const auto& law = model_.volume_bulk[i];
    for (std::size_t j = 0; j < nv; ++j) ws_jac_[i * nv + j] = 0.0;
    if (law.constant()) {
      ws_res_[i] = ws_cap_[i] * (ws_p_[i] - p_base[i]) + ws_dv_[i];
      ws_jac_[i * nv + i] = ws_cap_[i];
    } else {  // V (G(p) - G(p_n)): exact swallowed volume with a pressure-dependent modulus
      ws_res_[i] = ws_vol_[i] * (law.swallowed(ws_p_[i]) - law.swallowed(p_base[i])) + ws_dv_[i];
      ws_jac_[i * nv + i] = ws_vol_[i] / law(ws_p_[i]);
    }
  }
  for (std::size_t k = 0; k < model_.pump.size(); ++k) {
    const auto& p = model_.pump[k];
    if (static_cast<std::size_t>(p.outlet) < nv) ws_res_[p.outlet] -= h * ws_pump_q_[k];
    if (static_cast<std::size_t>(p.inlet) < nv) ws_res_[p.inlet] += h * ws_pump_q_[k];
  }
  for (std::size_t bi = 0; bi < model_.branch.size(); ++bi) {
    const auto& b = model_.branch[bi];
    double q, dq;
    branch_flow(bi, ws_p_[b.from] - ws_p_[b.to], q, dq);
    const std::size_t f = static_cast<std::size_t>(b.from), t = static_cast<std::size_t>(b.to);
    if (f < nv) {
      ws_res_[f] += h * q;
      ws_jac_[f * nv + f] += h * dq;
      if (t < nv) ws_jac_[f * nv + t] -= h * dq;
    }
    if (t < nv) {
      ws_res_[t] -= h * q;
      ws_jac_[t * nv + t] += h * dq;
      if (f < nv) ws_jac_[t * nv + f] -= h * dq;
    }
  }
  for (std::size_t i = 0; i < nv; ++i) ws_res_[i] = -ws_res_[i];
  if (!lu_solve(ws_jac_.data(), ws_piv_.data(), ws_res_.data(), nv))
    throw HydraulicsError(fmt::format("hydraulics '{}': singular pressure Jacobian", name_));
  // The size of the full update, where the cavitation floor does not hold the pressure.
  double change = 0.0;
  for (std::size_t i = 0; i < nv; ++i) {
    const double p_full = std::max(ws_p_[i] + ws_res_[i], model_.cavitation_pressure);
    change = std::max(change, std::abs(p_full - ws_p_[i]));
    ws_p_[i] = damping == 1.0 ? p_full : std::max(ws_p_[i] + damping * ws_res_[i], model_.cavitation_pressure);
  }
  return change;
}

bool HydraulicCircuit::solve_pressures(double h, const double* p_base) {
  constexpr int kMaxDamped = 4 * kMaxNewton;
  const std::size_t nv = model_.volume_count;
  for (std::size_t i = 0; i < nv; ++i) ws_p_[i] = p_base[i];
  int it = 0;
  bool converged = nv == 0;
  for (; it < kMaxNewton && !converged; ++it) converged = newton_iteration(h, p_base, 1.0) < kNewtonTolerance;
  // Bounded retry: halved updates damp the two-cycles a kinked valve law can trap full Newton in.
  double change = 0.0;
  for (int k = 0; k < kMaxDamped && !converged; ++k, ++it) {
    change = newton_iteration(h, p_base, 0.5);
    converged = change < kNewtonTolerance;
  }
  ws_newton_iterations_ = it;
  for (std::size_t i = 0; i < ws_p_.size(); ++i) ws_p_pred_[i] = ws_p_[i];
  // Net valve and pump inflow of every volume at the solution (kept for the step).
  for (std::size_t i = 0; i < nv; ++i) ws_qf_[i] = 0.0;
  for (std::size_t bi = 0; bi < model_.branch.size(); ++bi) ws_branch_q_[bi] = 0.0;
  add_inflows(ws_qf_, 1);
  if (!converged && failure_.empty()) {
    std::size_t worst = 0;  // the volume with the largest residual update
    for (std::size_t i = 1; i < nv; ++i)
      if (std::abs(ws_res_[i]) > std::abs(ws_res_[worst])) worst = i;
    failure_ = fmt::format(
        "hydraulics '{}': the pressure solve did not converge at t = {} s (update {:.3g} Pa at volume '{}' after {} "
        "Newton iterations)",
        name_, ws_t_n_, change, model_.node_name[worst], it);
  }
  return converged;
}

void HydraulicCircuit::add_inflows(std::vector<double>& qf, int n) {
  const std::size_t nv = model_.volume_count;
  for (std::size_t j = 0; j < model_.pump.size(); ++j) {
    const auto& p = model_.pump[j];
    if (static_cast<std::size_t>(p.outlet) < nv) qf[p.outlet] += ws_pump_q_[j];
    if (static_cast<std::size_t>(p.inlet) < nv) qf[p.inlet] -= ws_pump_q_[j];
  }
  for (std::size_t bi = 0; bi < model_.branch.size(); ++bi) {
    const auto& b = model_.branch[bi];
    double q, dq;
    branch_flow(bi, ws_p_[b.from] - ws_p_[b.to], q, dq);
    ws_branch_q_[bi] += q / n;
    if (static_cast<std::size_t>(b.from) < nv) qf[b.from] -= q;
    if (static_cast<std::size_t>(b.to) < nv) qf[b.to] += q;
  }
}

// Baseline for comparison: explicit Euler on Eq 10 in n sub-steps with the kinematics frozen at t_n
// (the swept volume spread evenly). Qf is the mean net inflow over the sub-steps.
void HydraulicCircuit::substep_pressures_explicitly(double h) {
  const std::size_t nv = model_.volume_count;
  const int n = explicit_substeps_;
  const double dt = h / n;
  for (std::size_t i = 0; i < nv; ++i) ws_p_[i] = ws_p_n_[i], ws_qf_[i] = 0.0;
  for (std::size_t bi = 0; bi < model_.branch.size(); ++bi) ws_branch_q_[bi] = 0.0;
  for (int k = 0; k < n; ++k) {
    for (std::size_t i = 0; i < nv; ++i) ws_res_[i] = 0.0;
    add_inflows(ws_res_, n);
    for (std::size_t i = 0; i < nv; ++i) {
      ws_qf_[i] += ws_res_[i] / n;
      ws_p_[i] = std::max(ws_p_[i] + (dt * ws_res_[i] - ws_dv_[i] / n) / ws_cap_[i], model_.cavitation_pressure);
    }
  }
  ws_newton_iterations_ = 0;
  for (std::size_t i = 0; i < ws_p_.size(); ++i) ws_p_pred_[i] = ws_p_[i];
}

void HydraulicCircuit::check_context(const ElementContext& ctx) const {
  for (const auto& cyl : model_.cylinder)
    if (static_cast<std::size_t>(cyl.body_a.value) >= ctx.bodies.size() ||
        static_cast<std::size_t>(cyl.body_b.value) >= ctx.bodies.size())
      throw HydraulicsError(fmt::format("hydraulics '{}': cylinder '{}' is attached to body {} / {}, but the model "
                                        "has {} bodies",
                                        name_, cyl.name, cyl.body_a.value, cyl.body_b.value, ctx.bodies.size()));
}

void HydraulicCircuit::begin_step(const ElementContext& ctx, double h, std::span<double> x) {
  const std::size_t nv = model_.volume_count;
  if (!(h > 0.0) || !std::isfinite(h))
    throw HydraulicsError(fmt::format("hydraulics '{}': step size must be positive, got {}", name_, h));
  check_context(ctx);
  failure_.clear();
  ws_t_n_ = ctx.t;
  ws_h_ = h;
  for (std::size_t c = 0; c < model_.cylinder.size(); ++c) cylinder_kinematics(ctx, c, ws_s_n_[c], ws_v_n_[c]);

  // Spools (Eq 12), exact for U_ref held over the step; flows use the mean opening over the step.
  for (std::size_t v = 0; v < model_.valve.size(); ++v) {
    const auto& valve = model_.valve[v];
    const double u_ref = spool_reference(ctx, v);
    const double u_n = x[model_.spool_state(v)];
    const double decay = std::exp(-h / valve.tau);
    ws_spool_end_[v] = u_ref + (u_n - u_ref) * decay;
    const double u_mean = u_ref + (u_n - u_ref) * valve.tau / h * (1.0 - decay);
    const double lap = valve.underlap;
    const double open[4] = {std::clamp(u_mean + lap, 0.0, 1.0), std::clamp(u_mean + lap, 0.0, 1.0),
                            std::clamp(-u_mean + lap, 0.0, 1.0), std::clamp(-u_mean + lap, 0.0, 1.0)};
    for (int k = 0; k < 4; ++k) ws_opening_[valve.first_branch + k] = open[k] + valve.leakage;
    if (valve.open_centre)
      ws_opening_[valve.first_branch + 4] =
          std::clamp(1.0 - std::abs(u_mean) / valve.open_centre_closing, 0.0, 1.0) + valve.leakage;
  }
  for (std::size_t k = 0; k < model_.pump.size(); ++k) {
    const auto& p = model_.pump[k];
    ws_pump_q_[k] = p.displacement / (2.0 * std::numbers::pi) * std::max(pump_speed(ctx, k), 0.0) * p.eta_v;
  }

  // Capacitances and the predicted swept volume at t_n.
  for (std::size_t i = 0; i < nv; ++i) {
    ws_p_n_[i] = x[i];
    ws_vol_[i] = node_volume(i, ws_s_n_);
    ws_cap_[i] = ws_vol_[i] / model_.volume_bulk[i](x[i]);
    ws_dv_[i] = 0.0;
  }
  for (std::size_t c = 0; c < model_.cylinder.size(); ++c) {
    const auto& cyl = model_.cylinder[c];
    ws_dv_[cyl.node_a] += cyl.area_a * ws_v_n_[c] * h;
    ws_dv_[cyl.node_b] -= cyl.area_b * ws_v_n_[c] * h;
  }
  if (explicit_substeps_ > 0) {
    substep_pressures_explicitly(h);
  } else if (implicit_substeps_ <= 1) {
    solve_pressures(h, ws_p_n_.data());
  } else {
    // Implicit Euler in n sub-steps (the swept volume spread evenly); Qf and the branch flows are
    // the means over the sub-steps, so the step stays volume-consistent.
    const int n = implicit_substeps_;
    for (std::size_t i = 0; i < nv; ++i) ws_dv_[i] /= n, ws_p_sub_[i] = ws_p_n_[i], ws_qf_sum_[i] = 0.0;
    for (std::size_t bi = 0; bi < model_.branch.size(); ++bi) ws_branch_q_sum_[bi] = 0.0;
    int iterations = 0;
    for (int k = 0; k < n; ++k) {
      solve_pressures(h / n, ws_p_sub_.data());
      iterations += ws_newton_iterations_;
      for (std::size_t i = 0; i < nv; ++i) ws_p_sub_[i] = ws_p_[i], ws_qf_sum_[i] += ws_qf_[i] / n;
      for (std::size_t bi = 0; bi < model_.branch.size(); ++bi) ws_branch_q_sum_[bi] += ws_branch_q_[bi] / n;
    }
    for (std::size_t i = 0; i < nv; ++i) ws_qf_[i] = ws_qf_sum_[i];
    for (std::size_t bi = 0; bi < model_.branch.size(); ++bi) ws_branch_q_[bi] = ws_branch_q_sum_[bi];
    ws_newton_iterations_ = iterations;
  }
  ws_in_step_ = failure_.empty();  // a failed step is not integrated (the solver restores the state)
}

double HydraulicCircuit::cylinder_force(std::size_t c, double s, double v, double p_a, double p_b,
                                        double* friction) const {
  const auto& cyl = model_.cylinder[c];
  const double f_mu = cyl.friction(v);
  double f = p_a * cyl.area_a - p_b * cyl.area_b - f_mu;  // Eq (13)
  // Cushions: damping that ramps up within cushion_length of an end while moving towards it.
  if (cyl.cushion_length > 0.0) {
    if (v < 0.0 && s < cyl.cushion_length)
      f -= cyl.cushion_damping * std::min(1.0, (cyl.cushion_length - s) / cyl.cushion_length) * v;
    if (v > 0.0 && s > cyl.stroke - cyl.cushion_length)
      f -= cyl.cushion_damping * std::min(1.0, (s - cyl.stroke + cyl.cushion_length) / cyl.cushion_length) * v;
  }
  // Hard stops beyond the stroke (push only).
  if (s < 0.0) f += std::max(0.0, -cyl.stop_stiffness * s - cyl.stop_damping * v);
  if (s > cyl.stroke) f -= std::max(0.0, cyl.stop_stiffness * (s - cyl.stroke) + cyl.stop_damping * v);
  if (friction) *friction = f_mu;
  return f;
}

void HydraulicCircuit::stage_pressures(const ElementContext& ctx, std::span<const double> x) {
  const std::size_t nv = model_.volume_count;
  for (std::size_t c = 0; c < model_.cylinder.size(); ++c) cylinder_kinematics(ctx, c, ws_s_[c], ws_v_[c]);

  // Stage pressures: p_n + (Qf (t - t_n) - swept volume since t_n) / C; outside a step: the states.
  const double dt = ctx.t - ws_t_n_;
  if (ws_in_step_ && dt >= -1e-9 * ws_h_ && dt <= ws_h_ * (1.0 + 1e-9)) {
    for (std::size_t i = 0; i < nv; ++i) ws_dv_[i] = -ws_qf_[i] * dt;
    for (std::size_t c = 0; c < model_.cylinder.size(); ++c) {
      const auto& cyl = model_.cylinder[c];
      const double ds = std::clamp(ws_s_[c], 0.0, cyl.stroke) - std::clamp(ws_s_n_[c], 0.0, cyl.stroke);
      ws_dv_[cyl.node_a] += cyl.area_a * ds;
      ws_dv_[cyl.node_b] -= cyl.area_b * ds;
    }
    for (std::size_t i = 0; i < nv; ++i)
      ws_p_[i] = std::max(ws_p_n_[i] - ws_dv_[i] / ws_cap_[i], model_.cavitation_pressure);
  } else {
    for (std::size_t i = 0; i < nv; ++i) ws_p_[i] = x[i];
  }
}

void HydraulicCircuit::couple(const ElementContext& ctx, std::span<const double> x) {
  if (!ctx.coupling) return;
  bool driven = false;
  for (const auto& p : model_.pump) driven = driven || p.driven_by_engine;
  if (!driven) return;
  check_context(ctx);
  stage_pressures(ctx, x);
  for (const auto& p : model_.pump) {
    if (!p.driven_by_engine) continue;
    const double dp = ws_p_[p.outlet] - ws_p_[p.inlet];
    ctx.coupling->engine_load_torque += p.gear_ratio * p.displacement / (2.0 * std::numbers::pi) * dp / p.eta_hm;
  }
}

void HydraulicCircuit::evaluate(const ElementContext& ctx, std::span<const double> x, std::span<double> xdot,
                                Loads& loads) {
  for (double& d : xdot) d = 0.0;
  check_context(ctx);
  stage_pressures(ctx, x);
  for (std::size_t c = 0; c < model_.cylinder.size(); ++c) {
    const auto& cyl = model_.cylinder[c];
    const double f = cylinder_force(c, ws_s_[c], ws_v_[c], ws_p_[cyl.node_a], ws_p_[cyl.node_b], &ws_friction_[c]);
    ws_force_[c] = f;
    const BodyKinematics& a = ctx.bodies[static_cast<std::size_t>(cyl.body_a.value)];
    const BodyKinematics& b = ctx.bodies[static_cast<std::size_t>(cyl.body_b.value)];
    const Vec3 p_WA = a.point_position(cyl.p_AcmA_A);
    const Vec3 p_WB = b.point_position(cyl.p_BcmB_B);
    const Vec3 p_AB_W = p_WB - p_WA;
    const double length = p_AB_W.norm();
    const Vec3 e_AB_W = length > 0.0 ? Vec3(p_AB_W / length) : Vec3::UnitX();
    // F > 0 pushes the ends apart: on a along -e, on b along +e.
    loads.add_force_between(cyl.body_a, p_WA, cyl.body_b, p_WB, -f * e_AB_W);
  }
}

void HydraulicCircuit::end_step(const ElementContext& ctx, double h, std::span<double> x) {
  const std::size_t nv = model_.volume_count;
  if (!ws_in_step_) return;
  for (std::size_t c = 0; c < model_.cylinder.size(); ++c) cylinder_kinematics(ctx, c, ws_s_[c], ws_v_[c]);
  // Actual swept volume of the step; p_{n+1} = p_n + (h Qf - dV) / C.
  for (std::size_t i = 0; i < nv; ++i) ws_dv_[i] = 0.0;
  for (std::size_t c = 0; c < model_.cylinder.size(); ++c) {
    const auto& cyl = model_.cylinder[c];
    const double ds = std::clamp(ws_s_[c], 0.0, cyl.stroke) - std::clamp(ws_s_n_[c], 0.0, cyl.stroke);
    ws_dv_[cyl.node_a] += cyl.area_a * ds;
    ws_dv_[cyl.node_b] -= cyl.area_b * ds;
  }
  double piston_work = 0.0;
  for (std::size_t i = 0; i < nv; ++i) {
    const double p_next = std::max(end_pressure(i, h * ws_qf_[i] - ws_dv_[i]), model_.cavitation_pressure);
    piston_work += 0.5 * (ws_p_n_[i] + p_next) * ws_dv_[i];
    x[i] = p_next;
  }
  for (std::size_t v = 0; v < model_.valve.size(); ++v) x[model_.spool_state(v)] = ws_spool_end_[v];

  // Energy accounting of the step, with the flows and pressures of the implicit solve.
  double pump_work = 0.0, loss = 0.0;
  for (std::size_t k = 0; k < model_.pump.size(); ++k) {
    const auto& p = model_.pump[k];
    pump_work += h * ws_pump_q_[k] * (ws_p_pred_[p.outlet] - ws_p_pred_[p.inlet]);
  }
  for (std::size_t bi = 0; bi < model_.branch.size(); ++bi) {
    const auto& b = model_.branch[bi];
    loss += h * ws_branch_q_[bi] * (ws_p_pred_[b.from] - ws_p_pred_[b.to]);
  }
  x[model_.energy_state()] += pump_work;
  x[model_.energy_state() + 1] += loss;
  x[model_.energy_state() + 2] += piston_work;
  ws_in_step_ = false;
  check_finite(x, ctx.t);
}

// Pressure after a net inflow dv (m^3) into volume i over the step: V (G(p) - G(p_n)) = dv.
double HydraulicCircuit::end_pressure(std::size_t i, double dv) const {
  const auto& law = model_.volume_bulk[i];
  double p = ws_p_n_[i] + dv / ws_cap_[i];
  if (law.constant()) return p;
  const double target = law.swallowed(ws_p_n_[i]) + dv / ws_vol_[i];
  p = std::max(p, model_.cavitation_pressure);
  for (int it = 0; it < 30; ++it) {
    const double r = law.swallowed(p) - target;
    const double dp = -r * law(p);
    p = std::max(p + dp, model_.cavitation_pressure);
    if (std::abs(dp) < kNewtonTolerance) break;
  }
  return p;
}

void HydraulicCircuit::check_finite(std::span<const double> x, double t) const {
  for (std::size_t i = 0; i < model_.volume_count; ++i)
    if (!std::isfinite(x[i]))
      throw HydraulicsError(fmt::format("hydraulics '{}': pressure of volume '{}' is not finite at t = {} s",
                                        name_, model_.node_name[i], t));
  for (std::size_t v = 0; v < model_.valve.size(); ++v)
    if (!std::isfinite(x[model_.spool_state(v)]))
      throw HydraulicsError(fmt::format("hydraulics '{}': spool of valve '{}' is not finite at t = {} s", name_,
                                        model_.valve[v].name, t));
}

void HydraulicCircuit::describe_signals(std::vector<ElementSignal>& out) const {
  const std::string base = name_ + ".";
  for (std::size_t i = 0; i < model_.volume_count; ++i)
    out.push_back({base + model_.node_name[i] + ".pressure", "Pa", "gauge pressure of the control volume"});
  for (const auto& v : model_.valve) out.push_back({base + v.name + ".spool", "1", "relative spool position U"});
  for (const auto& b : model_.branch) {
    const char* doc = b.kind == BranchKind::kRelief ? "relief-valve flow" : "volume flow, positive from -> to";
    out.push_back({base + b.name + ".flow", "m^3/s", doc});
  }
  for (const auto& p : model_.pump) {
    out.push_back({base + p.name + ".flow", "m^3/s", "pump delivery"});
    out.push_back({base + p.name + ".pressure", "Pa", "outlet minus inlet pressure"});
  }
  for (const auto& c : model_.cylinder) {
    out.push_back({base + c.name + ".stroke", "m", "piston stroke from fully retracted"});
    out.push_back({base + c.name + ".velocity", "m/s", "extension rate"});
    out.push_back({base + c.name + ".force", "N", "Eq 13 force incl. friction and end stops, + pushes apart"});
    out.push_back({base + c.name + ".friction", "N", "seal friction F_mu"});
    out.push_back({base + c.name + ".pressure_a", "Pa", "piston-side pressure"});
    out.push_back({base + c.name + ".pressure_b", "Pa", "rod-side pressure"});
  }
}

void HydraulicCircuit::write_signals(const ElementContext& ctx, std::span<const double> x, std::span<double> out) const {
  std::size_t k = 0;
  const std::size_t nv = model_.volume_count;
  auto pressure = [&](int node) {
    return static_cast<std::size_t>(node) < nv ? x[node] : model_.node_fixed_pressure[node];
  };
  for (std::size_t i = 0; i < nv; ++i) out[k++] = x[i];
  for (std::size_t v = 0; v < model_.valve.size(); ++v) out[k++] = x[model_.spool_state(v)];
  for (std::size_t bi = 0; bi < model_.branch.size(); ++bi) out[k++] = ws_branch_q_[bi];
  for (std::size_t p = 0; p < model_.pump.size(); ++p) {
    out[k++] = ws_pump_q_[p];
    out[k++] = pressure(model_.pump[p].outlet) - pressure(model_.pump[p].inlet);
  }
  for (std::size_t c = 0; c < model_.cylinder.size(); ++c) {
    const auto& cyl = model_.cylinder[c];
    double s, v, fr;
    cylinder_kinematics(ctx, c, s, v);
    const double f = cylinder_force(c, s, v, x[cyl.node_a], x[cyl.node_b], &fr);
    out[k++] = s;
    out[k++] = v;
    out[k++] = f;
    out[k++] = fr;
    out[k++] = x[cyl.node_a];
    out[k++] = x[cyl.node_b];
  }
}

double HydraulicCircuit::stored_energy(const ElementContext& ctx, std::span<const double> x) const {
  // V W(p) per volume (BulkModulusLaw::stored, closed form) at the cylinders' present strokes.
  for (std::size_t c = 0; c < model_.cylinder.size(); ++c) {
    double v;
    cylinder_kinematics(ctx, c, energy_strokes_[c], v);
  }
  double e = 0.0;
  for (std::size_t i = 0; i < model_.volume_count; ++i)
    e += node_volume(i, energy_strokes_) * model_.volume_bulk[i].stored(x[i]);
  return e;
}

}  // namespace hudsim::physics::hydraulics
