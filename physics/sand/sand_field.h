// The height field: quanta per cell, the surface height, and slope relaxation to the angle of repose.
//
// A cell holds q quanta of sand above the rigid ground: its surface is base + q / quanta_per_m.
// Two tags per cell say how many of its quanta came to rest there from particles: `moved` (a
// deposit in the delivery zone) and `spilled` (a deposit elsewhere). Sand deposited last lies on
// top, so digging and slumping take tagged quanta first (spilled, then moved, then the pile's own).
//
// Relaxation: cells whose height changed are kept on an active list; one pass per step visits it
// in list order and moves, from each cell to each of its 4 neighbours lower by more than
// tan(repose) cell, a quarter of the excess in whole quanta (a quarter keeps the explicit diffusion
// stable with four neighbours). Cells that moved nothing leave the list: a pile at rest costs nothing.
#pragma once

#include <cstdint>
#include <vector>

#include "physics/sand/sand_model.h"

namespace hudsim::physics::sand {

struct FieldState {
  std::vector<std::int32_t> q;        // (ncell) quanta
  std::vector<std::int32_t> moved;    // (ncell) of them deposited in the delivery zone
  std::vector<std::int32_t> spilled;  // (ncell) of them deposited outside it
  Quanta total = 0, total_moved = 0, total_spilled = 0;  // sums, kept exact incrementally
  double max_surface = -1e300;        // an upper bound of the surface height (for the sand-off test)
  // Relaxation work lists (allocated once, ncell each).
  std::vector<std::int32_t> active, next;
  std::vector<std::uint8_t> is_active;  // (ncell)
};

FieldState make_field_state(const SandModel& m, const dsl::SandFieldDesc& desc, const std::string& world_file);

// Surface height of cell c.
inline double cell_height(const SandModel& m, const FieldState& f, int c) {
  return m.base[static_cast<std::size_t>(c)] + f.q[static_cast<std::size_t>(c)] / m.quanta_per_m;
}
// The cell containing (x, y), or -1 outside the grid.
inline int cell_at(const SandModel& m, double x, double y) {
  const double fx = (x - m.x0) * m.inv_cell, fy = (y - m.y0) * m.inv_cell;
  if (!(fx >= 0.0 && fy >= 0.0)) return -1;
  const int i = static_cast<int>(fx), j = static_cast<int>(fy);
  if (i >= m.nx || j >= m.ny) return -1;
  return m.cell_index(i, j);
}
// Surface height at (x, y): bilinear between cell centres; the rigid ground outside the grid.
double surface_height(const SandModel& m, const FieldState& f, double x, double y);

void mark_active(FieldState& f, int c);
// Removes up to `want` quanta from cell c (tagged quanta first); returns the quanta taken.
std::int32_t take_from_cell(const SandModel& m, FieldState& f, int c, std::int32_t want);
// Adds a deposit of q quanta to cell c, tagged moved (c in the delivery zone) or spilled.
void deposit_in_cell(const SandModel& m, FieldState& f, int c, std::int32_t q);
// One relaxation pass over the active cells; returns the quanta moved.
Quanta relax_field(const SandModel& m, FieldState& f);

}  // namespace hudsim::physics::sand
