#include "physics/vehicle/vehicle_tire.h"

#include <stdexcept>

namespace hudsim::physics::vehicle {

namespace {
void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}
Vec3 to_vec(const std::array<double, 3>& a) { return Vec3(a[0], a[1], a[2]); }
}  // namespace

Tire make_tire(const dsl::WheelDesc& w, BodyIndex carrier, const std::string& ww) {
  Tire t;
  t.name = w.name;
  t.body = carrier;
  require(t.body.valid() && t.body.value != 0, ww + ": the carrier must be a moving body");
  t.p_BC_B = to_vec(w.center);
  t.a_B = to_vec(w.axis);
  require(t.a_B.norm() > 0.0, ww + ": spin axis is zero");
  t.a_B.normalize();
  require(w.radius > 0.0 && w.width >= 0.0 && w.inertia > 0.0 && w.discs >= 1,
          ww + ": radius, inertia and disc count must be positive, width not negative");
  require(w.vertical_stiffness > 0.0 && w.vertical_damping >= 0.0, ww + ": vertical stiffness must be positive");
  require(w.rolling_resistance >= 0.0 && w.brake_torque >= 0.0 && w.parking_torque >= 0.0,
          ww + ": rolling resistance and brake torques must not be negative");
  require(w.sigma0 > 0.0 && w.sigma1 >= 0.0 && w.sigma2 >= 0.0 && w.mu_c > 0.0 && w.mu_s >= w.mu_c && w.v_s > 0.0 &&
              w.contact_length > 0.0 && w.lateral_stiffness_scale > 0.0,
          ww + ": LuGre needs sigma0 > 0, sigma1, sigma2 >= 0, 0 < mu_c <= mu_s, v_s > 0, L > 0");
  t.radius = w.radius;
  t.width = w.width;
  t.discs = w.discs;
  t.k_disc = w.vertical_stiffness / w.discs;
  t.c_disc = w.vertical_damping / w.discs;
  t.rolling_resistance = w.rolling_resistance;
  t.lugre.sigma0 = w.sigma0;
  t.lugre.sigma0_lateral = w.sigma0 * w.lateral_stiffness_scale;
  t.lugre.sigma1 = w.sigma1;
  t.lugre.sigma2 = w.sigma2;
  t.lugre.mu_c = w.mu_c;
  t.lugre.mu_s = w.mu_s;
  t.lugre.v_s = w.v_s;
  t.lugre.kappa = w.kappa < 0.0 ? 2.0 / w.contact_length : w.kappa;
  return t;
}

TireEval evaluate_tire(const Tire& wh, const Terrain& terrain, const BodyKinematics& B, double omega, double z_x,
                       double z_y, double h) {
  const Vec3 p_WW = B.point_position(wh.p_BC_B);  // wheel centre
  const Vec3 a_W = B.R_WB * wh.a_B;
  TireEval out;
  Vec3 sum_p = Vec3::Zero(), sum_n = Vec3::Zero();
  // Direction from the discs' centres to their lowest points: in the wheel plane, against the
  // ground normal under the wheel centre (one query per wheel).
  const Vec3 n0 = terrain.normal(p_WW.x(), p_WW.y());
  Vec3 d = -(n0 - n0.dot(a_W) * a_W);
  const double dn = d.norm();
  if (dn >= 1e-6) d /= dn;
  for (int j = 0; j < wh.discs && dn >= 1e-6; ++j) {  // dn < 1e-6: the wheel lies flat, no rolling contact
    const double s = wh.discs == 1 ? 0.0 : wh.width * ((j + 0.5) / wh.discs - 0.5);
    const Vec3 p_WL = p_WW + s * a_W + wh.radius * d;  // lowest point of disc j
    double ground;
    Vec3 n;
    terrain.sample(p_WL.x(), p_WL.y(), ground, n);
    const double penetration = (ground - p_WL.z()) * n.z();
    if (penetration <= 0.0) continue;
    const double rate = -n.dot(B.point_velocity(p_WL));
    const double fn = wh.k_disc * penetration + wh.c_disc * rate;
    if (fn <= 0.0) continue;
    out.normal_force += fn;
    sum_p += fn * (p_WL + penetration * n);
    sum_n += fn * n;
  }
  out.zdot_x = out.zdot_y = 0.0;
  if (out.normal_force <= 0.0) {
    // Airborne: the bristles relax with a 20 ms time constant (implicit in h).
    out.zdot_x = -kBristleRelaxRate * z_x / (1.0 + h * kBristleRelaxRate);
    out.zdot_y = -kBristleRelaxRate * z_y / (1.0 + h * kBristleRelaxRate);
    out.normal_force = 0.0;
    out.radius = wh.radius;
    return out;
  }
  const double fn = out.normal_force;
  out.p_WC = sum_p / fn;
  out.n_W = sum_n.normalized();
  out.ex_W = a_W.cross(out.n_W).normalized();
  out.ey_W = out.n_W.cross(out.ex_W);
  const Vec3 r_WC = out.p_WC - p_WW;  // from the wheel centre to the contact point
  out.radius = (r_WC - r_WC.dot(a_W) * a_W).norm();
  const Vec3 v_carrier = B.point_velocity(out.p_WC);
  const Vec3 v_tread = v_carrier + omega * a_W.cross(r_WC);
  out.v_x = out.ex_W.dot(v_carrier);
  out.vr_x = -out.ex_W.dot(v_tread);
  out.vr_y = -out.ey_W.dot(v_tread);
  const SurfaceMaterial m = terrain.material(out.p_WC.x(), out.p_WC.y());
  out.friction = m.friction;
  out.rolling_resistance = m.rolling_resistance;
  const LuGreOutput l =
      lugre_evaluate(wh.lugre, {out.vr_x, out.vr_y, out.radius * std::abs(omega), m.friction}, z_x, z_y, h);
  out.zdot_x = l.zdot_x;
  out.zdot_y = l.zdot_y;
  out.fx = l.mu_x * fn;
  out.fy = l.mu_y * fn;
  out.f_W = fn * out.n_W + out.fx * out.ex_W + out.fy * out.ey_W;
  out.spin_torque = a_W.dot(r_WC.cross(out.f_W));
  // d(spin torque)/d(omega); a frictionless surface (lugre_frictionless) transmits nothing.
  out.damping = m.friction > 0.0 ? out.radius * out.radius * (wh.lugre.sigma1 / (1.0 + h * l.a) + wh.lugre.sigma2) * fn
                                 : 0.0;
  return out;
}

double tire_stored_energy(const Tire& wh, const Terrain& terrain, const BodyKinematics& B, double z_x, double z_y) {
  const Vec3 p_WW = B.point_position(wh.p_BC_B);
  const Vec3 a_W = B.R_WB * wh.a_B;
  double e = 0.0, fn = 0.0;
  for (int j = 0; j < wh.discs; ++j) {
    const double s = wh.discs == 1 ? 0.0 : wh.width * ((j + 0.5) / wh.discs - 0.5);
    const Vec3 p_WD = p_WW + s * a_W;
    const Vec3 n0 = terrain.normal(p_WD.x(), p_WD.y());
    Vec3 d = -(n0 - n0.dot(a_W) * a_W);
    if (d.norm() < 1e-6) continue;
    const Vec3 p_WL = p_WD + wh.radius * d.normalized();
    double ground;
    Vec3 n;
    terrain.sample(p_WL.x(), p_WL.y(), ground, n);  // one query for both (an analytic ground evaluates once)
    const double pen = (ground - p_WL.z()) * n.z();
    if (pen > 0.0) {
      e += 0.5 * wh.k_disc * pen * pen;
      fn += wh.k_disc * pen;
    }
  }
  return e + 0.5 * fn * (wh.lugre.sigma0 * z_x * z_x + wh.lugre.sigma0_lateral * z_y * z_y);
}

}  // namespace hudsim::physics::vehicle
