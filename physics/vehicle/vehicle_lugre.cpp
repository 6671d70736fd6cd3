// Steady states of the lumped and the distributed LuGre models.
//
// Distributed model (Canudas-de-Wit & Tsiotras 1999), bristle z(zeta, t) along the patch
// 0 <= zeta <= L, tread entering with z = 0 and travelling at R |omega|:
//   dz/dt + R|omega| dz/dzeta = v_r - c z,  c = sigma0 |v_r| / g.
// Steady state: z(zeta) = (v_r / c) (1 - exp(-c zeta / (R|omega|))), mean over the patch
//   zbar = (v_r / c) (1 - (Z/L) (1 - exp(-L/Z))),  Z = R|omega| / c.
// The lumped model's steady state is zbar = v_r / (c + kappa R|omega|). For small slip (Z >> L)
// the distributed mean expands to zbar = v_r L / (2 R|omega|) (1 + O(L/Z)), which the lumped one
// matches with kappa = 2 / L: both give the brush slip stiffness sigma0 L / 2 per unit normal force.
#include "physics/vehicle/vehicle_lugre.h"

namespace hudsim::physics::vehicle {

double lugre_steady_mu(const LuGreParams& p, double vr_x, double roll_speed, double friction) {
  const double g = stribeck(p, vr_x, friction);
  if (!(g > 0.0)) return 0.0;  // frictionless: no tangential force
  const double denom = p.sigma0 * std::abs(vr_x) / g + p.kappa * std::abs(roll_speed);
  if (denom <= 0.0) return 0.0;  // no slip and no rolling: the deflection is not determined by v_r
  return p.sigma0 * vr_x / denom + p.sigma2 * vr_x;
}

double lugre_distributed_steady_mu(const LuGreParams& p, double vr_x, double roll_speed, double contact_length,
                                   double friction) {
  const double g = stribeck(p, vr_x, friction);
  if (!(g > 0.0)) return 0.0;  // frictionless: no tangential force
  const double c = p.sigma0 * std::abs(vr_x) / g;
  if (c <= 0.0) return 0.0;
  const double roll = std::abs(roll_speed);
  double mean_factor = 1.0;  // locked wheel: the whole patch is at its sliding deflection
  if (roll > 0.0) {
    const double Z = roll / c, L = contact_length;
    mean_factor = 1.0 - (Z / L) * (-std::expm1(-L / Z));
  }
  return p.sigma0 * (vr_x / c) * mean_factor + p.sigma2 * vr_x;
}

}  // namespace hudsim::physics::vehicle
