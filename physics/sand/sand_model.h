// The sand field's immutable model (MuJoCo's mjModel role): the grid, the bulk material, the
// particles' size and contact law, the delivery zone and the tool (the bucket) that digs it.
// Built once from the world's and the machine's typed descriptions (dsl/desc_world.h,
// dsl/desc_bucket.h); the mutable state is SandState (sand_field.h, sand_particles.h).
//
// Mass is accounted in integer quanta (SandModel::quantum kg each, 1 g by default): every cell and
// every particle holds a whole number of quanta and sand moves only in whole quanta, so the total
// never drifts (sand_sensing.h).
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "dsl/desc_bucket.h"
#include "dsl/desc_world.h"
#include "physics/physics_element.h"
#include "physics/vehicle/vehicle_terrain.h"

namespace hudsim::physics::sand {

using Quanta = std::int64_t;

// The tool: a box-shaped inner volume on one body (the body's centre-of-mass frame B).
struct ToolModel {
  bool present = false;
  BodyIndex body;
  Vec3 inner_min_B = Vec3::Zero(), inner_max_B = Vec3::Zero();  // inner box, from the centre of mass
  double heaped_volume = 0.0;   // m^3, rated
  double heap_margin = 0.35;    // m: sand up to this far above the strike plane counts as in the bucket
  // The strike plane through the cutting edge and the back wall's top (outward unit normal, offset).
  Vec3 strike_n_B = Vec3::UnitZ();
  double strike_d = 0.0;
  // Digging force points (body frame B): along the cutting edge, under the floor, along the sides.
  std::vector<Vec3> edge_points_B;     // (nedge) on the cutting edge
  std::vector<Vec3> support_points_B;  // (nsupport) under the floor and the side walls' bottoms
  double edge_width = 0.0;             // m of edge per edge point
  double support_area = 0.0;           // m^2 per support point
};

struct SandModel {
  // ---- grid: nx x ny cells of `cell` m, cell (i, j) centred at (x0 + (i + 0.5) cell, y0 + (j + 0.5) cell)
  int nx = 0, ny = 0;
  double x0 = 0.0, y0 = 0.0, cell = 0.05, inv_cell = 20.0;
  std::vector<double> base;          // (nx ny) rigid ground height at the cell centres, m
  std::vector<std::uint8_t> in_zone; // (nx ny) 1: the cell centre lies in the delivery zone
  // ---- bulk material
  double density = 1600.0;           // kg/m^3
  double quantum = 0.001;            // kg per quantum
  double quanta_per_m = 0.0;         // quanta per metre of column in one cell: density cell^2 / quantum
  double tan_repose = 0.67;
  double mu_internal = 0.7, mu_wall = 0.5;
  // ---- digging resistance (sand_digging.h)
  double cutting_factor = 1.5;       // N_gamma
  double bearing_stiffness = 5.0e6;  // N/m^3
  double bearing_damping = 2.0e4;    // N s/m^3
  // ---- particles (spheres): penalty contact chosen from the particle mass and the step (see sand_particles.h)
  double radius = 0.06;
  std::int32_t particle_quanta = 0;  // quanta of a dug particle
  double particle_mass = 0.0;        // kg
  int particle_cap = 4000;
  double h = 1.3e-3;                 // s, the step the contact law is tuned to
  double k_contact = 0.0;            // N/m, normal stiffness
  double c_contact = 0.0;            // N s/m, normal damping
  double v_friction = 0.05;          // m/s, regularization of Coulomb friction
  double v_rest = 0.08;              // m/s: slower than this counts as at rest
  int rest_steps = 40;               // at rest this many steps: merge into the field (or sleep in the tool)
  double gravity = 9.81;             // m/s^2 along -z
  // ---- delivery zone (world rectangle), for particles resting off the grid
  bool has_zone = false;
  double zone_x0 = 0, zone_x1 = 0, zone_y0 = 0, zone_y1 = 0;
  ToolModel tool;
  std::shared_ptr<const vehicle::Terrain> terrain;  // rigid ground outside the grid

  std::size_t cells() const { return static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny); }
  int cell_index(int i, int j) const { return j * nx + i; }
  bool in_zone_xy(double x, double y) const { return has_zone && x >= zone_x0 && x <= zone_x1 && y >= zone_y0 && y <= zone_y1; }
};

// Builds the model; throws std::invalid_argument naming the world file (file:line:col) for a pile
// it cannot build (an unreadable height map). `tool` may be absent (a world without a digger).
SandModel make_sand_model(const dsl::SandFieldDesc& field, const dsl::WorldDesc& world, const dsl::BucketDesc* tool,
                          BodyIndex tool_body, const Vec3& tool_com_B, double h,
                          std::shared_ptr<const vehicle::Terrain> terrain);

}  // namespace hudsim::physics::sand

namespace hudsim::physics::sand {

// Whether a point of the tool's frame (p_B from the centre of mass) lies in the tool's inner volume
// or in the heap above its mouth: between the side walls, in front of the back wall, above the
// floor (each by a particle radius r), and at most heap_margin above the strike plane.
inline bool inside_tool(const ToolModel& t, const Vec3& p_B, double r) {
  if (p_B.y() < t.inner_min_B.y() || p_B.y() > t.inner_max_B.y()) return false;
  if (p_B.x() < t.inner_min_B.x() - r || p_B.x() > t.inner_max_B.x() + r) return false;
  if (p_B.z() < t.inner_min_B.z() - r || p_B.z() > t.inner_max_B.z() + t.heap_margin) return false;
  return p_B.dot(t.strike_n_B) - t.strike_d <= t.heap_margin;
}

}  // namespace hudsim::physics::sand
