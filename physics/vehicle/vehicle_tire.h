// One tire: disc contact with a Terrain (paper Fig. 4) and the lumped LuGre friction of its patch
// (vehicle_lugre.h, paper Eqs 20-22).
//
// Contact. The tire is a row of `discs` discs across its width. The lowest point of each disc
// (in the wheel plane, against the ground normal under the wheel centre) that is below the ground
// adds a penalty normal force k_disc penetration + c_disc penetration rate (push only). The contact
// point is the normal-force centroid, the ground normal the force-weighted mean normal; the
// longitudinal direction ex = a x n (a: spin axis), the lateral ey = n x ex; the loaded radius is
// the distance from the wheel centre to the contact point in the wheel plane.
//
// Friction. The slip velocity (ground relative to tread) and the rolling speed R |omega| drive
// lugre_evaluate() with the surface friction of the terrain under the contact point; the tangential
// force is mu F_n. Airborne or on a frictionless surface the bristles relax with a 20 ms time
// constant (implicit in h) and carry no force.
#pragma once

#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "dsl/desc_vehicle.h"
#include "physics/physics_element.h"
#include "physics/vehicle/vehicle_lugre.h"
#include "physics/vehicle/vehicle_terrain.h"

namespace hudsim::physics::vehicle {

struct Tire {
  std::string name;
  BodyIndex body;               // carrier
  Vec3 p_BC_B;                  // centre in carrier frame (from the carrier's centre of mass)
  Vec3 a_B;                     // spin axis, unit
  double radius, width;
  int discs;
  double k_disc, c_disc;        // per-disc penalty stiffness and damping
  double rolling_resistance;    // coefficient: rolling-resistance torque = f F_n r
  LuGreParams lugre;
};

// Validates a wheel description (std::invalid_argument starting with `where`) and builds its tire.
Tire make_tire(const dsl::WheelDesc& w, BodyIndex carrier, const std::string& where);

// What one tire sees and produces at one evaluation.
struct TireEval {
  double normal_force = 0.0;      // N
  Vec3 p_WC = Vec3::Zero();       // contact point (normal-force centroid on the ground)
  Vec3 n_W = Vec3::UnitZ();       // ground normal
  Vec3 ex_W = Vec3::UnitX();      // longitudinal (rolling) direction
  Vec3 ey_W = Vec3::UnitY();      // lateral direction
  Vec3 f_W = Vec3::Zero();        // total contact force on the tire
  double fx = 0.0, fy = 0.0;      // tangential force components, N
  double vr_x = 0.0, vr_y = 0.0;  // slip velocities (ground relative to tread), m/s
  double v_x = 0.0;               // contact-point speed of the carrier along ex, m/s
  double radius = 0.0;            // loaded radius, m
  double spin_torque = 0.0;       // torque of the tire force about the spin axis, N m
  double damping = 0.0;           // d(spin torque)/d(omega), N m s (>= 0, for the implicit scaling)
  double zdot_x = 0.0, zdot_y = 0.0;
  double friction = 1.0, rolling_resistance = 1.0;
};

// The tire on carrier kinematics B spinning at omega (rad/s) with bristle deflections (z_x, z_y);
// h > 0 gives the linearly implicit bristle rates. No side effects, no allocation.
TireEval evaluate_tire(const Tire& tire, const Terrain& terrain, const BodyKinematics& B, double omega, double z_x,
                       double z_y, double h);

// Energy in the tire's vertical penalty springs and its bristle springs (J).
double tire_stored_energy(const Tire& tire, const Terrain& terrain, const BodyKinematics& B, double z_x, double z_y);

}  // namespace hudsim::physics::vehicle
