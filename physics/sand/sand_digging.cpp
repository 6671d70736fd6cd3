#include "physics/sand/sand_digging.h"

#include <algorithm>
#include <cmath>

namespace hudsim::physics::sand {

namespace {

constexpr double kVReg = 0.05;             // m/s, regularization of velocity-opposed forces
constexpr int kSpawnTries = 4;             // spawns tried per step
constexpr int kSpawnCandidates = 8;        // places drawn per spawn when the cut point is taken

// The world AABB of the tool's inner box (inflated by `grow`).
void tool_box_bounds(const ToolModel& t, const BodyKinematics& k, double grow, Vec3& lo, Vec3& hi) {
  lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (int c = 0; c < 8; ++c) {
    const Vec3 p_B((c & 1) ? t.inner_max_B.x() : t.inner_min_B.x(), (c & 2) ? t.inner_max_B.y() : t.inner_min_B.y(),
                   (c & 4) ? t.inner_max_B.z() : t.inner_min_B.z());
    const Vec3 p = k.point_position(p_B);
    lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  }
  lo.array() -= grow, hi.array() += grow;
}

}  // namespace

bool tool_clear_of_field(const SandModel& m, const FieldState& f, const BodyKinematics& tool) {
  Vec3 lo, hi;
  tool_box_bounds(m.tool, tool, 0.1, lo, hi);
  if (lo.z() > f.max_surface) return true;
  // off the grid's rectangle
  return hi.x() < m.x0 || hi.y() < m.y0 || lo.x() > m.x0 + m.nx * m.cell || lo.y() > m.y0 + m.ny * m.cell;
}

void dig_forces(const SandModel& m, const FieldState& f, const BodyKinematics& k, Loads& loads) {
  const ToolModel& t = m.tool;
  if (tool_clear_of_field(m, f, k)) return;
  const Vec3 ahead_W = k.R_WB.col(0) * (2.0 * m.cell);
  const double rho_g = m.density * m.gravity;
  for (const Vec3& e_B : t.edge_points_B) {
    const Vec3 p = k.point_position(e_B);
    const Vec3 q = p + ahead_W;
    const double d = surface_height(m, f, q.x(), q.y()) - p.z();
    if (d <= 0.0) continue;
    const Vec3 v = k.point_velocity(p);
    const double F = m.cutting_factor * rho_g * d * d * t.edge_width;
    loads.add_force_at(t.body, -F / std::max(v.norm(), kVReg) * v, p);
  }
  const double kb = m.bearing_stiffness * t.support_area, cb = m.bearing_damping * t.support_area;
  for (const Vec3& s_B : t.support_points_B) {
    const Vec3 p = k.point_position(s_B);
    const double d = surface_height(m, f, p.x(), p.y()) - p.z();
    if (d <= 0.0) continue;
    const Vec3 v = k.point_velocity(p);
    const double fn = std::max(0.0, kb * d - cb * v.z());
    const Vec3 vt(v.x(), v.y(), 0.0);
    loads.add_force_at(t.body, Vec3(0, 0, fn) - (m.mu_internal * fn / std::max(vt.norm(), kVReg)) * vt, p);
  }
}

void cut_field(const SandModel& m, FieldState& f, const BodyKinematics& k, ParticleState& s, const ParticleWorkspace& w,
               DigState& d) {
  const ToolModel& t = m.tool;
  d.cut_this_step = 0;
  const Quanta room_max = 3 * static_cast<Quanta>(m.particle_quanta);
  const bool at_cap = static_cast<int>(s.size()) >= m.particle_cap;
  if (!tool_clear_of_field(m, f, k) && d.reservoir < room_max && !at_cap) {
    Vec3 lo, hi;
    tool_box_bounds(t, k, 0.0, lo, hi);
    const int i0 = std::max(0, static_cast<int>(std::floor((lo.x() - m.x0) * m.inv_cell - 0.5)));
    const int j0 = std::max(0, static_cast<int>(std::floor((lo.y() - m.y0) * m.inv_cell - 0.5)));
    const int i1 = std::min(m.nx - 1, static_cast<int>(std::ceil((hi.x() - m.x0) * m.inv_cell)));
    const int j1 = std::min(m.ny - 1, static_cast<int>(std::ceil((hi.y() - m.y0) * m.inv_cell)));
    const Mat3 R_BW = k.R_WB.transpose();
    const Vec3 b = R_BW.col(2);  // world z in the tool frame
    for (int j = j0; j <= j1 && d.reservoir < room_max; ++j)
      for (int i = i0; i <= i1 && d.reservoir < room_max; ++i) {
        const int c = m.cell_index(i, j);
        if (f.q[static_cast<std::size_t>(c)] == 0) continue;
        // Sand wholly below the box cannot be inside it (the clipped segment starts at or above lo.z).
        if (cell_height(m, f, c) <= lo.z()) continue;
        const double xc = m.x0 + (i + 0.5) * m.cell, yc = m.y0 + (j + 0.5) * m.cell;
        // The vertical line through the cell centre in the tool frame: a + z b; clip to the box.
        const Vec3 a = R_BW * (Vec3(xc, yc, 0.0) - k.p_WBcm);
        double zlo = -1e300, zhi = 1e300;
        bool hit = true;
        for (int ax = 0; ax < 3 && hit; ++ax) {
          if (std::abs(b[ax]) < 1e-9) {
            hit = a[ax] >= t.inner_min_B[ax] && a[ax] <= t.inner_max_B[ax];
            continue;
          }
          double z0 = (t.inner_min_B[ax] - a[ax]) / b[ax], z1 = (t.inner_max_B[ax] - a[ax]) / b[ax];
          if (z0 > z1) std::swap(z0, z1);
          zlo = std::max(zlo, z0), zhi = std::min(zhi, z1);
          hit = zlo < zhi;
        }
        if (!hit) continue;
        const double H = cell_height(m, f, c);
        if (H <= zlo) continue;
        const double dz = std::min(H, zhi) - zlo;
        const Quanta want = std::min<Quanta>(static_cast<Quanta>(dz * m.quanta_per_m), room_max - d.reservoir);
        if (want <= 0) continue;
        const std::int32_t got = take_from_cell(m, f, c, static_cast<std::int32_t>(want));
        d.reservoir += got;
        d.cut_this_step += got;
        d.last_cut_B = a + 0.5 * (zlo + std::min(H, zhi)) * b;
      }
  }
  // Spawn whole particles where the sand was cut, inside the box, where there is room.
  const double r = m.radius;
  for (int tries = 0; tries < kSpawnTries && d.reservoir >= m.particle_quanta; ++tries) {
    if (static_cast<int>(s.size()) >= m.particle_cap) {
      ++d.capped;
      break;
    }
    Vec3 c_B = d.last_cut_B;
    for (int ax = 0; ax < 3; ++ax) c_B[ax] = std::clamp(c_B[ax], t.inner_min_B[ax] + r, t.inner_max_B[ax] - r);
    bool placed = false;
    Vec3 best = k.point_position(c_B);
    if (space_free(m, s, w, best, 1.9 * r)) {
      placed = true;
    } else {
      const Vec3 lo = t.inner_min_B + Vec3::Constant(r);
      const Vec3 span = t.inner_max_B - t.inner_min_B - Vec3(2 * r, 2 * r, 2 * r - t.heap_margin);
      for (int c = 0; c < kSpawnCandidates; ++c) {
        Vec3 p_B;
        for (int ax = 0; ax < 3; ++ax) {
          d.lcg = d.lcg * 6364136223846793005ull + 1442695040888963407ull;
          p_B[ax] = lo[ax] + span[ax] * static_cast<double>(d.lcg >> 11) * (1.0 / 9007199254740992.0);
        }
        if (!inside_tool(t, p_B, 0.0)) continue;
        const Vec3 p = k.point_position(p_B);
        if ((!placed || p.z() < best.z()) && space_free(m, s, w, p, 1.9 * r)) best = p, placed = true;
      }
    }
    if (placed) {
      spawn_particle(s, best, k.point_velocity(best), m.particle_quanta);
      d.reservoir -= m.particle_quanta;
    }
    if (!placed) break;
  }
  // Leftover less than a particle joins the last particle in the tool once the cutting stops.
  if (d.cut_this_step == 0 && d.reservoir > 0 && d.reservoir < m.particle_quanta)
    for (std::size_t i = s.size(); i-- > 0;)
      if (s.in_tool[i]) {
        s.q[i] += static_cast<std::int32_t>(d.reservoir);
        s.total += d.reservoir;
        d.reservoir = 0;
        break;
      }
}

}  // namespace hudsim::physics::sand
