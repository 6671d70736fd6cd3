#include "physics/sand/sand_particles.h"

#include <algorithm>
#include <cmath>

namespace hudsim::physics::sand {

namespace {

constexpr double kWakeCos = 0.990268;   // cos 8 deg: the tool turned this far against gravity wakes its load
constexpr double kWakeAccel = 6.0;      // m/s^2: the tool accelerating harder wakes its load

inline std::int64_t grid_coord(double x, double inv) { return static_cast<std::int64_t>(std::floor(x * inv)); }
inline std::uint32_t hash3(std::int64_t i, std::int64_t j, std::int64_t k, std::uint32_t mask) {
  std::uint64_t h = static_cast<std::uint64_t>(static_cast<std::uint32_t>(i)) * 0x9E3779B97F4A7C15ull;
  h ^= static_cast<std::uint64_t>(static_cast<std::uint32_t>(j)) * 0xC2B2AE3D27D4EB4Full;
  h ^= static_cast<std::uint64_t>(static_cast<std::uint32_t>(k)) * 0x165667B19E3779F9ull;
  return static_cast<std::uint32_t>(h >> 32) & mask;
}

// Calls f(j) for every hashed particle j whose grid cell is one of the 27 around cell c (each
// once: a bin may hold several cells, so the cell itself is compared).
template <class F>
inline void for_neighbours(const ParticleWorkspace& w, const std::array<std::int32_t, 3>& c, F&& f) {
  for (int a = -1; a <= 1; ++a)
    for (int b = -1; b <= 1; ++b)
      for (int d = -1; d <= 1; ++d) {
        const std::array<std::int32_t, 3> n{c[0] + a, c[1] + b, c[2] + d};
        const std::uint32_t h = hash3(n[0], n[1], n[2], w.bin_mask);
        for (std::int32_t k = w.bin_start[h]; k < w.bin_start[h + 1]; ++k) {
          const std::size_t j = static_cast<std::size_t>(w.bin_item[static_cast<std::size_t>(k)]);
          const auto& cj = w.cell_of[j];
          if (cj[0] == n[0] && cj[1] == n[1] && cj[2] == n[2]) f(j);
        }
      }
}

// Calls f(j) for every hashed particle j in cell c itself and in the 13 cells after it (in the
// lexicographic order of the offsets): over all particles, every pair of neighbour cells is
// visited once (the half shell); the caller takes j > i within cell c.
template <class F>
inline void for_half_shell(const ParticleWorkspace& w, const std::array<std::int32_t, 3>& c, F&& f) {
  for (int a = -1; a <= 1; ++a)
    for (int b = -1; b <= 1; ++b)
      for (int d = -1; d <= 1; ++d) {
        if (a < 0 || (a == 0 && (b < 0 || (b == 0 && d < 0)))) continue;
        const std::array<std::int32_t, 3> n{c[0] + a, c[1] + b, c[2] + d};
        const std::uint32_t h = hash3(n[0], n[1], n[2], w.bin_mask);
        for (std::int32_t k = w.bin_start[h]; k < w.bin_start[h + 1]; ++k) {
          const std::size_t j = static_cast<std::size_t>(w.bin_item[static_cast<std::size_t>(k)]);
          const auto& cj = w.cell_of[j];
          if (cj[0] == n[0] && cj[1] == n[1] && cj[2] == n[2]) f(j, a == 0 && b == 0 && d == 0);
        }
      }
}

inline std::array<std::int32_t, 3> cell_of(const Vec3& p, double inv) {
  return {static_cast<std::int32_t>(grid_coord(p.x(), inv)), static_cast<std::int32_t>(grid_coord(p.y(), inv)),
          static_cast<std::int32_t>(grid_coord(p.z(), inv))};
}

void build_hash(const SandModel& m, const ParticleState& s, ParticleWorkspace& w) {
  const double inv = 0.5 / m.radius;
  const std::size_t n = s.size();
  std::fill(w.bin_start.begin(), w.bin_start.end(), 0);
  for (std::size_t i = 0; i < n; ++i) {
    w.cell_of[i] = cell_of(s.p[i], inv);
    w.bin_of[i] = hash3(w.cell_of[i][0], w.cell_of[i][1], w.cell_of[i][2], w.bin_mask);
    ++w.bin_start[w.bin_of[i] + 1];
  }
  for (std::size_t b = 1; b < w.bin_start.size(); ++b) w.bin_start[b] += w.bin_start[b - 1];
  // Fill in index order (deterministic): a running cursor per bin, kept in bin_start shifted by one.
  for (std::size_t i = 0; i < n; ++i) w.bin_item[static_cast<std::size_t>(w.bin_start[w.bin_of[i]]++)] = static_cast<std::int32_t>(i);
  for (std::size_t b = w.bin_start.size() - 1; b > 0; --b) w.bin_start[b] = w.bin_start[b - 1];
  w.bin_start[0] = 0;
  w.hashed = n;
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
  std::uint32_t nbin = 64;
  while (nbin < 2 * cap) nbin *= 2;
  w.bin_mask = nbin - 1;
  w.bin_start.assign(nbin + 1, 0);
  w.bin_item.assign(cap, 0);
  w.bin_of.assign(cap, 0);
  w.f.assign(cap, Vec3::Zero());
  w.cell_of.assign(cap, {0, 0, 0});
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

bool space_free(const SandModel& m, const ParticleState& s, const ParticleWorkspace& w, const Vec3& p, double clearance) {
  const double c2 = clearance * clearance;
  const std::size_t hashed = std::min(w.hashed, s.size());
  bool free = true;
  for_neighbours(w, cell_of(p, 0.5 / m.radius), [&](std::size_t j) {
    if (j < hashed && (s.p[j] - p).squaredNorm() < c2) free = false;
  });
  if (!free) return false;
  for (std::size_t j = hashed; j < s.size(); ++j)
    if ((s.p[j] - p).squaredNorm() < c2) return false;
  return true;
}

bool step_particles(const SandModel& m, const FieldState& fs, const BodyKinematics* tool, double h, ParticleState& s,
                    ParticleWorkspace& w, ToolLoad& load) {
  load = ToolLoad{};
  const std::size_t n = s.size();
  if (n == 0) {
    w.hashed = 0;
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
  build_hash(m, s, w);
  for (std::size_t i = 0; i < n; ++i) w.f[i] = s.asleep[i] ? Vec3::Zero() : Vec3(s.q[i] * m.quantum * g_W);
  // 2. Particle-particle contact over the half shell: each pair with an awake particle once.
  const double d0 = 2.0 * r, d02 = d0 * d0;
  for (std::size_t i = 0; i < n; ++i) {
    const bool sleep_i = s.asleep[i];
    const Vec3 pi = s.p[i];
    const Vec3 vi = s.v[i];
    const double mi = s.q[i] * m.quantum;
    Vec3 fi = Vec3::Zero();
    for_half_shell(w, w.cell_of[i], [&](std::size_t j, bool same_cell) {
      if ((same_cell && j <= i) || (sleep_i && s.asleep[j])) return;
      const Vec3 dp = pi - s.p[j];
      const double dist2 = dp.squaredNorm();
      if (dist2 >= d02 || dist2 < 1e-18) return;
      const double dist = std::sqrt(dist2);
      const double mj = s.q[j] * m.quantum;
      const Vec3 nrm = dp / dist;
      const Vec3 f = contact_force(m, d0 - dist, nrm, vi - s.v[j], m.mu_internal, mi * mj / (mi + mj), h);
      // A sleeping particle is part of the tool: the tool takes its share.
      if (sleep_i) load.add(f, pi - r * nrm);
      else fi += f;
      if (s.asleep[j]) load.add(-f, s.p[j] + r * nrm);
      else w.f[j] -= f;
    });
    w.f[i] += fi;
  }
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
