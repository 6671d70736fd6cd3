#include "physics/sand/sand_scale.h"

#include <algorithm>
#include <cmath>

namespace hudsim::physics::sand {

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

namespace {
void clear_pass(ScaleState& st) {
  st.in_pass = false;
  st.w_sum.fill(0.0);
  st.n.fill(0);
}
}  // namespace

void update_scale(const ScaleModel& s, std::span<const BodyKinematics> bodies, std::span<const double> z,
                  std::span<const double> zdot, std::span<const double> signals, ScaleState& st) {
  if (!s.present) return;
  const double theta = z[static_cast<std::size_t>(s.boom_q)];
  const double rate = zdot[static_cast<std::size_t>(s.boom_v)];
  const bool steady = rate >= s.rate_lo && rate <= s.rate_hi;
  const bool entered = st.has_prev && st.theta_prev < s.window_lo && theta >= s.window_lo;
  st.theta_prev = theta;
  st.has_prev = true;
  // Below the window the boom is down again (digging, dumping low): the shown weighing is old.
  if (theta < s.window_lo) st.fresh = false;
  if (!st.in_pass) {
    // A weighing lift starts where the boom crosses the window's bottom upwards, steadily.
    if (!(entered && steady)) return;
    clear_pass(st);
    st.in_pass = true;
  }
  if (!steady || theta < s.window_lo) {  // stopped, reversed, too slow or too fast: no weighing
    clear_pass(st);
    return;
  }
  if (theta < s.window_hi) {
    double W = 0.0;
    if (!scale_load(s, bodies, signals, W)) {
      clear_pass(st);
      return;
    }
    const double f = (theta - s.window_lo) / (s.window_hi - s.window_lo) * ScaleModel::kBins;
    const auto k = static_cast<std::size_t>(std::clamp(static_cast<int>(f), 0, ScaleModel::kBins - 1));
    st.w_sum[k] += W;
    ++st.n[k];
    return;
  }
  // Through the window's top: every bin sampled, the lift is complete. The mean over the bins
  // (equal boom-angle spans) is the lift's mean W over the window's angles.
  bool complete = true;
  for (const std::int32_t c : st.n) complete = complete && c > 0;
  if (complete) {
    if (!st.zeroed) {
      for (int k = 0; k < ScaleModel::kBins; ++k)
        st.w_empty[static_cast<std::size_t>(k)] = st.w_sum[static_cast<std::size_t>(k)] / st.n[static_cast<std::size_t>(k)];
      st.zeroed = true;
    } else {
      double sum = 0.0;
      for (std::size_t k = 0; k < ScaleModel::kBins; ++k) sum += st.w_sum[k] / st.n[k] - st.w_empty[k];
      st.estimate = sum / ScaleModel::kBins / s.gravity;
      st.weighed = st.fresh = true;
      ++st.weighings;
    }
  }
  clear_pass(st);
}

void request_zero(ScaleState& st) {
  st.zeroed = false;
  clear_pass(st);
}

}  // namespace hudsim::physics::sand
