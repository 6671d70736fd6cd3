#include "physics/sand/sand_model.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hudsim::physics::sand {

namespace {

ToolModel make_tool(const dsl::BucketDesc& d, BodyIndex body, const Vec3& com_B) {
  ToolModel t;
  t.present = true;
  t.body = body;
  for (int k = 0; k < 3; ++k) {
    t.inner_min_B[k] = d.inner_min[static_cast<std::size_t>(k)] - com_B[k];
    t.inner_max_B[k] = d.inner_max[static_cast<std::size_t>(k)] - com_B[k];
  }
  t.heaped_volume = d.heaped_volume;
  const Vec3 lo = t.inner_min_B, hi = t.inner_max_B;
  // Strike plane through the cutting edge (hi.x, lo.z) and the back wall's top (lo.x, hi.z).
  t.strike_n_B = Vec3(hi.z() - lo.z(), 0.0, hi.x() - lo.x()).normalized();
  t.strike_d = t.strike_n_B.dot(Vec3(hi.x(), 0.0, lo.z()));
  // The opening's length L; the 2:1 heap's apex stands L / 4 above the strike plane.
  const double L = std::hypot(hi.x() - lo.x(), hi.z() - lo.z());
  t.heap_margin = 0.25 * L + 0.1;
  const int nedge = 9, nx = 4, ny = 5;
  const double width = hi.y() - lo.y();
  t.edge_width = width / nedge;
  for (int k = 0; k < nedge; ++k) t.edge_points_B.emplace_back(hi.x(), lo.y() + (k + 0.5) * t.edge_width, lo.z());
  t.support_area = (hi.x() - lo.x()) * width / (nx * ny);
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      t.support_points_B.emplace_back(lo.x() + (i + 0.5) * (hi.x() - lo.x()) / nx, lo.y() + (j + 0.5) * width / ny, lo.z());
  return t;
}

}  // namespace

SandModel make_sand_model(const dsl::SandFieldDesc& d, const dsl::WorldDesc& world, const dsl::BucketDesc* tool,
                          BodyIndex tool_body, const Vec3& tool_com_B, double h,
                          std::shared_ptr<const vehicle::Terrain> terrain) {
  SandModel m;
  m.cell = d.cell;
  m.inv_cell = 1.0 / d.cell;
  m.x0 = d.x_min, m.y0 = d.y_min;
  m.nx = std::max(1, static_cast<int>(std::ceil((d.x_max - d.x_min) / d.cell - 1e-9)));
  m.ny = std::max(1, static_cast<int>(std::ceil((d.y_max - d.y_min) / d.cell - 1e-9)));
  if (static_cast<double>(m.nx) * m.ny > 4e6)
    throw std::invalid_argument(fmt::format("sand: {} x {} cells; at most 4 million", m.nx, m.ny));
  m.terrain = std::move(terrain);
  m.density = d.density;
  m.quantum = d.quantum;
  m.quanta_per_m = d.density * d.cell * d.cell / d.quantum;
  m.tan_repose = std::tan(d.repose);
  m.mu_internal = d.internal_friction;
  m.mu_wall = d.wall_friction;
  m.cutting_factor = d.cutting_factor;
  m.bearing_stiffness = d.bearing_stiffness;
  m.bearing_damping = d.bearing_damping;
  m.radius = d.particle_radius;
  const double mass = d.particle_mass > 0 ? d.particle_mass : d.density * std::pow(2.0 * d.particle_radius, 3);
  m.particle_quanta = std::max<std::int32_t>(1, static_cast<std::int32_t>(std::llround(mass / d.quantum)));
  m.particle_mass = m.particle_quanta * m.quantum;
  m.particle_cap = d.particle_cap;
  m.h = h;
  m.gravity = world.gravity;
  // Penalty spheres integrated by semi-implicit Euler (sand_particles.h): one contact oscillates at
  // w = sqrt(k / m) with w h = 0.35; a column of contacts stays below the explicit limit w h = 2.
  const double wh = 0.35;
  m.k_contact = m.particle_mass * wh * wh / (h * h);
  m.c_contact = 2.0 * 0.3 * std::sqrt(m.k_contact * 0.5 * m.particle_mass);
  m.base.resize(m.cells());
  m.in_zone.assign(m.cells(), 0);
  const dsl::ZoneDesc* zone = nullptr;
  for (const auto& z : world.zones)
    if (z.name == d.delivery) zone = &z;
  if (zone) {
    m.has_zone = true;
    m.zone_x0 = zone->x - zone->size_x / 2, m.zone_x1 = zone->x + zone->size_x / 2;
    m.zone_y0 = zone->y - zone->size_y / 2, m.zone_y1 = zone->y + zone->size_y / 2;
  }
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i) {
      const double x = m.x0 + (i + 0.5) * m.cell, y = m.y0 + (j + 0.5) * m.cell;
      const std::size_t c = static_cast<std::size_t>(m.cell_index(i, j));
      m.base[c] = m.terrain->height(x, y);
      m.in_zone[c] = m.in_zone_xy(x, y) ? 1 : 0;
    }
  if (tool && tool->present) m.tool = make_tool(*tool, tool_body, tool_com_B);
  return m;
}

}  // namespace hudsim::physics::sand
