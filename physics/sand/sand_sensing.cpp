#include "physics/sand/sand_sensing.h"

#include <algorithm>
#include <cmath>

namespace hudsim::physics::sand {

namespace {
SandTotals totals_from(const SandModel& m, Quanta field_total, Quanta moved, Quanta spilled, const ParticleState& s,
                       const DigState& d, Quanta initial) {
  SandTotals t;
  t.quantum = m.quantum;
  t.initial = initial;
  t.moved = moved;
  t.spilled = spilled;
  t.in_field = field_total - moved - spilled;
  t.in_bucket = d.reservoir;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.asleep[i] || s.in_tool[i]) t.in_bucket += s.q[i];
    else t.in_particles += s.q[i];
  }
  t.particles = static_cast<std::int64_t>(s.size());
  t.capped = d.capped;
  return t;
}
}  // namespace

SandTotals count_totals(const SandModel& m, const FieldState& f, const ParticleState& s, const DigState& d, Quanta initial) {
  return totals_from(m, f.total, f.total_moved, f.total_spilled, s, d, initial);
}

SandTotals recount_totals(const SandModel& m, const FieldState& f, const ParticleState& s, const DigState& d,
                          Quanta initial) {
  Quanta total = 0, moved = 0, spilled = 0;
  for (std::size_t c = 0; c < f.q.size(); ++c) total += f.q[c], moved += f.moved[c], spilled += f.spilled[c];
  SandTotals t = totals_from(m, total, moved, spilled, s, d, initial);
  Quanta p = 0;
  for (const std::int32_t q : s.q) p += q;
  // The running sums must agree with the recount.
  if (total != f.total || moved != f.total_moved || spilled != f.total_spilled || p != s.total) t.initial = -1;
  return t;
}

bool scale_load(const ScaleModel& s, std::span<const BodyKinematics> bodies, std::span<const double> signals, double& W) {
  const BodyKinematics& parent = bodies[static_cast<std::size_t>(s.boom_parent.value)];
  const BodyKinematics& child = bodies[static_cast<std::size_t>(s.boom_child.value)];
  const Vec3 P = child.point_position(s.pivot_B);
  const Vec3 a = parent.R_WB * s.axis_parent_B;
  const Vec3 T = bodies[static_cast<std::size_t>(s.carrier_body.value)].point_position(s.carrier_B);
  const double dzT = a.cross(T - P).z();
  if (std::abs(dzT) < 1e-3) return false;
  double work = 0.0;  // sum F dl/dtheta
  for (const auto& c : s.cylinders) {
    const Vec3 b = bodies[static_cast<std::size_t>(c.base_body.value)].point_position(c.base_B);
    const Vec3 e = bodies[static_cast<std::size_t>(c.eye_body.value)].point_position(c.eye_B);
    const Vec3 u = (e - b).normalized();
    // The end on the boom moves with theta; the other end is on the boom's parent.
    const double dl = c.eye_body == s.boom_child ? u.dot(a.cross(e - P)) : -u.dot(a.cross(b - P));
    const double F = signals[static_cast<std::size_t>(c.signal_pa)] * c.area_a - signals[static_cast<std::size_t>(c.signal_pb)] * c.area_b;
    work += F * dl;
  }
  W = work / dzT;
  return std::isfinite(W);
}

void update_scale(const ScaleModel& s, std::span<const BodyKinematics> bodies, std::span<const double> z,
                  std::span<const double> zdot, std::span<const double> signals, bool empty, ScaleState& st) {
  if (!s.present) return;
  double W = 0.0;
  if (!scale_load(s, bodies, signals, W)) return;
  const double theta = z[static_cast<std::size_t>(s.boom_q)];
  const double span = (s.theta_max - s.theta_min) / ScaleModel::kBins;
  const double fb = std::clamp((theta - s.theta_min) / span, 0.0, ScaleModel::kBins - 1e-9);
  const int bin = static_cast<int>(fb);
  const double rate = zdot[static_cast<std::size_t>(s.boom_v)];
  if (empty && rate > 0.05 && rate < 0.5) {  // a calibration lift: the empty bucket rising clear of the ground
    const std::size_t k = static_cast<std::size_t>(bin);
    if (!st.calibrated[k]) st.w_empty[k] = W, st.theta_empty[k] = theta, st.calibrated[k] = 1;
    else st.w_empty[k] += 0.01 * (W - st.w_empty[k]), st.theta_empty[k] += 0.01 * (theta - st.theta_empty[k]);
  }
  // The empty load at theta: linear between calibrated bins, the nearest one beyond them.
  int lo = -1, hi = -1;
  for (int k = bin; k >= 0; --k)
    if (st.calibrated[static_cast<std::size_t>(k)]) { lo = k; break; }
  for (int k = bin; k < ScaleModel::kBins; ++k)
    if (st.calibrated[static_cast<std::size_t>(k)]) { hi = k; break; }
  if (lo < 0 && hi < 0) { st.estimate = 0.0; return; }
  double w0;
  if (lo < 0) w0 = st.w_empty[static_cast<std::size_t>(hi)];
  else if (hi < 0 || hi == lo) w0 = st.w_empty[static_cast<std::size_t>(lo)];
  else {
    const double t0 = st.theta_empty[static_cast<std::size_t>(lo)], t1 = st.theta_empty[static_cast<std::size_t>(hi)];
    const double t = std::abs(t1 - t0) > 1e-6 ? (theta - t0) / (t1 - t0) : 0.0;
    w0 = st.w_empty[static_cast<std::size_t>(lo)] + std::clamp(t, 0.0, 1.0) * (st.w_empty[static_cast<std::size_t>(hi)] - st.w_empty[static_cast<std::size_t>(lo)]);
  }
  st.estimate = (W - w0) / s.gravity;
}

}  // namespace hudsim::physics::sand
