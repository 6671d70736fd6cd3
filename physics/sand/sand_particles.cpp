#include "physics/sand/sand_particles.h"

#include <algorithm>
#include <cmath>

namespace hudsim::physics::sand {

namespace {

constexpr double kWakeCos = 0.990268;   // cos 8 deg: the tool turned this far against gravity wakes its load
constexpr double kWakeAccel = 6.0;      // m/s^2: the tool accelerating harder wakes its load

// Builds the contact grid over particles [0, n) (see ParticleWorkspace) and gathers them in cell
// order. False if a position is not finite (then there is no grid).
bool build_grid(const SandModel& m, const ParticleState& s, ParticleWorkspace& w) {
  const std::size_t n = s.size();
  w.in_grid = 0;
  Vec3 lo = s.p[0], hi = s.p[0];
  for (std::size_t i = 1; i < n; ++i) lo = lo.cwiseMin(s.p[i]), hi = hi.cwiseMax(s.p[i]);
  if (!lo.allFinite() || !hi.allFinite()) return false;
  w.in_grid = n;
  const std::int64_t limit = std::min<std::int64_t>(w.max_cells, std::max<std::int64_t>(4096, 4 * static_cast<std::int64_t>(n)));
  double size = 2.0 * m.radius;
  const Vec3 extent = hi - lo;
  std::int64_t nx, ny, nz;
  for (;;) {
    nx = static_cast<std::int64_t>(extent.x() / size) + 3;
    ny = static_cast<std::int64_t>(extent.y() / size) + 3;
    nz = static_cast<std::int64_t>(extent.z() / size) + 3;
    if (nx * ny * nz <= limit) break;
    size *= 1.25;
  }
  w.inv_cell = 1.0 / size;
  w.origin = lo - Vec3::Constant(size);
  w.nx = static_cast<std::int32_t>(nx), w.ny = static_cast<std::int32_t>(ny), w.nz = static_cast<std::int32_t>(nz);
  const std::int32_t ncell = w.nx * w.ny * w.nz;
  w.ncell = ncell;
  // Sort keys: the awake particles' cells [0, ncell), then the sleeping ones' [ncell, 2 ncell).
  const std::int32_t nkey = 2 * ncell;
  std::fill(w.cell_start.begin(), w.cell_start.begin() + nkey + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 u = (s.p[i] - w.origin) * w.inv_cell;
    const auto ix = std::clamp(static_cast<std::int32_t>(u.x()), 1, w.nx - 2);
    const auto iy = std::clamp(static_cast<std::int32_t>(u.y()), 1, w.ny - 2);
    const auto iz = std::clamp(static_cast<std::int32_t>(u.z()), 1, w.nz - 2);
    const std::int32_t c = ix + w.nx * (iy + w.ny * iz) + (s.asleep[i] ? ncell : 0);
    w.cell[i] = c;
    ++w.cell_start[c + 1];
  }
  for (std::int32_t c = 0; c < nkey; ++c) w.cell_start[c + 1] += w.cell_start[c];
  w.awake = w.cell_start[ncell];
  // Stable fill (index order within a cell): a running cursor per cell, kept in cell_start shifted
  // by one and restored after.
  for (std::size_t i = 0; i < n; ++i) {
    const std::int32_t k = w.cell_start[w.cell[i]]++;
    w.order[k] = static_cast<std::int32_t>(i);
    w.ps[k] = s.p[i], w.vs[k] = s.v[i], w.ms[k] = s.q[i] * m.quantum;
  }
  for (std::int32_t c = nkey; c > 0; --c) w.cell_start[c] = w.cell_start[c - 1];
  w.cell_start[0] = 0;
  return true;
}

// Penalty contact along the unit normal n (from the other body to this particle) with overlap
// d > 0 and relative velocity v_rel (this particle minus the other): the force on this particle.
inline Vec3 contact_force(const SandModel& m, double d, const Vec3& n, const Vec3& v_rel, double mu, double m_eff, double h) {
  const double vn = v_rel.dot(n);
  const double fn = std::max(0.0, m.k_contact * d - m.c_contact * vn);
  Vec3 f = fn * n;
  const Vec3 vt = v_rel - vn * n;
  const double s = vt.norm();
  if (s > 1e-12 && fn > 0.0) {
    const double c = std::min(mu * fn / std::max(s, m.v_friction), 0.25 * m_eff / h);  // viscous slope capped
    f -= c * vt;
  }
  return f;
}

}  // namespace

ParticleState make_particle_state(const SandModel& m) {
  ParticleState s;
  const std::size_t cap = static_cast<std::size_t>(m.particle_cap);
  s.p.reserve(cap), s.v.reserve(cap), s.q.reserve(cap), s.asleep.reserve(cap), s.in_tool.reserve(cap);
  s.rest.reserve(cap), s.p_B.reserve(cap), s.g_B.reserve(cap);
  return s;
}

ParticleWorkspace make_particle_workspace(const SandModel& m) {
  ParticleWorkspace w;
  const std::size_t cap = static_cast<std::size_t>(m.particle_cap);
  w.max_cells = static_cast<std::int32_t>(std::max<std::size_t>(4096, 4 * cap));
  w.cell_start.assign(2 * static_cast<std::size_t>(w.max_cells) + 1, 0);
  w.cell.assign(cap, 0);
  w.order.assign(cap, 0);
  w.ps.assign(cap, Vec3::Zero());
  w.vs.assign(cap, Vec3::Zero());
  w.ms.assign(cap, 0.0);
  w.f.assign(cap, Vec3::Zero());
  return w;
}

void spawn_particle(ParticleState& s, const Vec3& p, const Vec3& v, std::int32_t q) {
  s.p.push_back(p);
  s.v.push_back(v);
  s.q.push_back(q);
  s.asleep.push_back(0);
  s.in_tool.push_back(1);
  s.rest.push_back(0);
  s.p_B.push_back(Vec3::Zero());
  s.g_B.push_back(Vec3::Zero());
  s.total += q;
}

void remove_particle(ParticleState& s, std::size_t i) {
  s.total -= s.q[i];
  const std::size_t last = s.size() - 1;
  if (i != last) {
    s.p[i] = s.p[last], s.v[i] = s.v[last], s.q[i] = s.q[last], s.asleep[i] = s.asleep[last];
    s.in_tool[i] = s.in_tool[last], s.rest[i] = s.rest[last], s.p_B[i] = s.p_B[last], s.g_B[i] = s.g_B[last];
  }
  s.p.pop_back(), s.v.pop_back(), s.q.pop_back(), s.asleep.pop_back();
  s.in_tool.pop_back(), s.rest.pop_back(), s.p_B.pop_back(), s.g_B.pop_back();
}

bool space_free(const SandModel&, const ParticleState& s, const ParticleWorkspace& w, const Vec3& p, double clearance) {
  const double c2 = clearance * clearance;
  const std::size_t in_grid = std::min(w.in_grid, s.size());
  const Vec3 u = (p - w.origin) * w.inv_cell;
  const double fx = std::floor(u.x()), fy = std::floor(u.y()), fz = std::floor(u.z());
  if (in_grid > 0 && fx + 1 >= 0 && fx - 1 <= w.nx - 1) {
    // The 27 cells around p's (the particles moved by at most a few mm since the grid was built,
    // and clearance <= 2 r <= a cell): 9 runs of three cells adjacent in x.
    const auto x0 = static_cast<std::int32_t>(std::clamp(fx - 1, 0.0, w.nx - 1.0));
    const auto x1 = static_cast<std::int32_t>(std::clamp(fx + 1, 0.0, w.nx - 1.0));
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy) {
        const double iy = fy + dy, iz = fz + dz;
        if (iy < 0 || iz < 0 || iy >= w.ny || iz >= w.nz) continue;
        const std::int32_t row = w.nx * (static_cast<std::int32_t>(iy) + w.ny * static_cast<std::int32_t>(iz));
        for (const std::int32_t half : {0, w.ncell})  // awake, then sleeping
          for (std::int32_t k = w.cell_start[half + row + x0]; k < w.cell_start[half + row + x1 + 1]; ++k) {
            const std::size_t j = static_cast<std::size_t>(w.order[k]);
            if (j < in_grid && (s.p[j] - p).squaredNorm() < c2) return false;
          }
      }
  }
  for (std::size_t j = in_grid; j < s.size(); ++j)
    if ((s.p[j] - p).squaredNorm() < c2) return false;
  return true;
}

bool step_particles(const SandModel& m, const FieldState& fs, const BodyKinematics* tool, double h, ParticleState& s,
                    ParticleWorkspace& w, ToolLoad& load) {
  load = ToolLoad{};
  const std::size_t n = s.size();
  if (n == 0) {
    w.in_grid = 0;
    if (tool) s.tool_v_prev = tool->point_velocity(tool->p_WBcm);
    return true;
  }
  const double r = m.radius;
  const Vec3 g_W(0.0, 0.0, -m.gravity);
  // 1. Sleeping particles ride with the tool; a turned or hard-accelerating tool wakes them.
  if (tool) {
    const Vec3 v_cm = tool->point_velocity(tool->p_WBcm);
    const bool jolt = (v_cm - s.tool_v_prev).norm() > kWakeAccel * h;
    s.tool_v_prev = v_cm;
    const Vec3 down_B = tool->R_WB.transpose() * Vec3(0.0, 0.0, -1.0);
    for (std::size_t i = 0; i < n; ++i) {
      if (!s.asleep[i]) continue;
      s.p[i] = tool->point_position(s.p_B[i]);
      s.v[i] = tool->point_velocity(s.p[i]);
      if (jolt || down_B.dot(s.g_B[i]) < kWakeCos) s.asleep[i] = 0, s.rest[i] = 0;
    }
  }
  if (!build_grid(m, s, w)) return false;
  for (std::size_t k = 0; k < n; ++k) w.f[k] = static_cast<std::int32_t>(k) < w.awake ? Vec3(w.ms[k] * g_W) : Vec3::Zero();
  // 2. Particle-particle contact. The awake particles come first in the sorted order, each cell's
  // sleeping ones in a second grid of the same cells: awake pairs over the half shell in the first
  // (the ranges after k: the rest of its cell and the next cell in x, then the three-cell rows
  // (dy, dz) = (+1, 0), (-1, +1), (0, +1), (+1, +1)), each awake particle against the sleeping ones
  // over the full shell in the second (9 three-cell rows); sleeping pairs are never visited (they
  // ride rigidly with the tool).
  const double d0 = 2.0 * r, d02 = d0 * d0;
  const std::int32_t row_y = w.nx, row_z = w.nx * w.ny;
  const std::int32_t half_rows[4] = {row_y, row_z - row_y, row_z, row_z + row_y};
  const std::int32_t full_rows[9] = {-row_z - row_y, -row_z, -row_z + row_y, -row_y, 0,
                                     row_y,          row_z - row_y, row_z,   row_z + row_y};
  const bool any_asleep = w.awake < static_cast<std::int32_t>(n);
  for (std::int32_t k = 0; k < w.awake; ++k) {
    const Vec3 pi = w.ps[k];
    const Vec3 vi = w.vs[k];
    const double mi = w.ms[k];
    const std::int32_t c = w.cell[static_cast<std::size_t>(w.order[k])];
    Vec3 fi = Vec3::Zero();
    auto pair = [&](std::int32_t j) {
      const Vec3 dp = pi - w.ps[j];
      const double dist2 = dp.squaredNorm();
      if (dist2 >= d02 || dist2 < 1e-18) return;
      const double dist = std::sqrt(dist2);
      const double mj = w.ms[j];
      const Vec3 nrm = dp / dist;
      const Vec3 f = contact_force(m, d0 - dist, nrm, vi - w.vs[j], m.mu_internal, mi * mj / (mi + mj), h);
      fi += f;
      // A sleeping particle is part of the tool: the tool takes the reaction.
      if (j >= w.awake) load.add(-f, w.ps[j] + r * nrm);
      else w.f[j] -= f;
    };
    for (std::int32_t j = k + 1, e = w.cell_start[c + 2]; j < e; ++j) pair(j);
    for (const std::int32_t dr : half_rows)
      for (std::int32_t j = w.cell_start[c + dr - 1], e = w.cell_start[c + dr + 2]; j < e; ++j) pair(j);
    if (any_asleep) {
      const std::int32_t cs = c + w.ncell;
      for (const std::int32_t dr : full_rows)
        for (std::int32_t j = w.cell_start[cs + dr - 1], e = w.cell_start[cs + dr + 2]; j < e; ++j) pair(j);
    }
    w.f[k] += fi;
  }
  // Back to particle order: the forces of the pairs (ps, no longer needed, holds them meanwhile).
  for (std::size_t k = 0; k < n; ++k) w.ps[k] = w.f[k];
  for (std::size_t k = 0; k < n; ++k) w.f[static_cast<std::size_t>(w.order[k])] = w.ps[k];
  // 3. The tool's inner walls (two-sided plates: floor -z, back -x, sides +-y) and 4. the field.
  for (std::size_t i = 0; i < n; ++i) {
    if (s.asleep[i]) continue;
    const double mi = s.q[i] * m.quantum;
    if (tool) {
      const ToolModel& t = m.tool;
      const Vec3 pB = tool->R_WB.transpose() * (s.p[i] - tool->p_WBcm);
      if (pB.x() > t.inner_min_B.x() - r && pB.x() < t.inner_max_B.x() + r && pB.y() > t.inner_min_B.y() - r &&
          pB.y() < t.inner_max_B.y() + r && pB.z() > t.inner_min_B.z() - r && pB.z() < t.inner_max_B.z() + r) {
        for (int wall = 0; wall < 4; ++wall) {
          // axis and plane of the wall, inner normal sign
          const int ax = wall == 0 ? 2 : wall == 1 ? 0 : 1;
          const double plane = wall == 0 ? t.inner_min_B.z() : wall == 1 ? t.inner_min_B.x()
                               : wall == 2 ? t.inner_min_B.y() : t.inner_max_B.y();
          const double sign = wall == 3 ? -1.0 : 1.0;
          const double sd = sign * (pB[ax] - plane);
          if (std::abs(sd) >= r) continue;
          // within the plate's extent along the other two axes
          bool inside = true;
          for (int o = 0; o < 3; ++o)
            if (o != ax && (pB[o] < t.inner_min_B[o] || pB[o] > t.inner_max_B[o])) inside = false;
          if (!inside) continue;
          Vec3 n_B = Vec3::Zero();
          n_B[ax] = sd >= 0.0 ? sign : -sign;
          const Vec3 n_W = tool->R_WB * n_B;
          const Vec3 pc = s.p[i] - n_W * std::abs(sd);
          const Vec3 f = contact_force(m, r - std::abs(sd), n_W, s.v[i] - tool->point_velocity(pc), m.mu_wall, mi, h);
          w.f[i] += f;
          load.add(-f, pc);
        }
      }
    }
    const double H = surface_height(m, fs, s.p[i].x(), s.p[i].y());
    const double d = H + r - s.p[i].z();
    if (d > 0.0) {
      if (d > r) {  // buried (the field rose under it): put it on the surface
        s.p[i].z() = H;
        s.v[i].z() = std::max(0.0, s.v[i].z());
      }
      w.f[i] += contact_force(m, std::min(d, r), Vec3::UnitZ(), s.v[i], m.mu_internal, mi, h);
    }
  }
  // 5. Semi-implicit Euler; sleeping particles load the tool with their weight.
  bool finite = true;
  for (std::size_t i = 0; i < n; ++i) {
    const double mi = s.q[i] * m.quantum;
    if (s.asleep[i]) {
      load.add(mi * g_W, s.p[i]);
      continue;
    }
    s.v[i] += (h / mi) * w.f[i];
    s.p[i] += h * s.v[i];
    finite = finite && s.p[i].allFinite() && s.v[i].allFinite();
  }
  return finite && load.f_W.allFinite();
}

Quanta settle_particles(const SandModel& m, FieldState& f, const BodyKinematics* tool, ParticleState& s) {
  Quanta merged = 0;
  const double r = m.radius;
  for (std::size_t i = 0; i < s.size();) {
    if (s.asleep[i]) {
      ++i;
      continue;
    }
    bool in_tool = false;
    Vec3 v_rel = s.v[i];
    Vec3 pB = Vec3::Zero();
    if (tool) {
      pB = tool->R_WB.transpose() * (s.p[i] - tool->p_WBcm);
      in_tool = inside_tool(m.tool, pB, r);
      if (in_tool) v_rel -= tool->point_velocity(s.p[i]);
    }
    s.in_tool[i] = in_tool ? 1 : 0;
    s.rest[i] = v_rel.norm() < m.v_rest ? static_cast<std::uint16_t>(std::min<int>(s.rest[i] + 1, 60000)) : 0;
    if (s.rest[i] < m.rest_steps) {
      ++i;
      continue;
    }
    if (in_tool) {
      s.asleep[i] = 1;
      s.p_B[i] = pB;
      s.g_B[i] = tool->R_WB.transpose() * Vec3(0.0, 0.0, -1.0);
      ++i;
      continue;
    }
    // On the field (touching its surface) and over the grid: merge into the cell below.
    const int c = cell_at(m, s.p[i].x(), s.p[i].y());
    if (c >= 0 && s.p[i].z() - r <= surface_height(m, f, s.p[i].x(), s.p[i].y()) + 0.2 * r) {
      deposit_in_cell(m, f, c, s.q[i]);
      merged += s.q[i];
      remove_particle(s, i);  // the last particle moves to i: visit i again
      continue;
    }
    ++i;
  }
  return merged;
}

}  // namespace hudsim::physics::sand
