#include "physics/sand/sand_sensing.h"

#include <algorithm>
#include <cmath>

namespace hudsim::physics::sand {

namespace {
SandTotals totals_from(const SandModel& m, Quanta field_total, Quanta moved, Quanta spilled, const ParticleState& s,
                       const DigState& d, Quanta initial) {
  SandTotals t;
  t.quantum = m.quantum;
  t.initial = initial;
  t.moved = moved;
  t.spilled = spilled;
  t.in_field = field_total - moved - spilled;
  t.in_bucket = d.reservoir;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.asleep[i] || s.in_tool[i]) t.in_bucket += s.q[i];
    else t.in_particles += s.q[i];
  }
  t.particles = static_cast<std::int64_t>(s.size());
  t.capped = d.capped;
  return t;
}
}  // namespace

SandTotals count_totals(const SandModel& m, const FieldState& f, const ParticleState& s, const DigState& d, Quanta initial) {
  return totals_from(m, f.total, f.total_moved, f.total_spilled, s, d, initial);
}

SandTotals recount_totals(const SandModel& m, const FieldState& f, const ParticleState& s, const DigState& d,
                          Quanta initial) {
  Quanta total = 0, moved = 0, spilled = 0;
  for (std::size_t c = 0; c < f.q.size(); ++c) total += f.q[c], moved += f.moved[c], spilled += f.spilled[c];
  SandTotals t = totals_from(m, total, moved, spilled, s, d, initial);
  Quanta p = 0;
  for (const std::int32_t q : s.q) p += q;
  // The running sums must agree with the recount.
  if (total != f.total || moved != f.total_moved || spilled != f.total_spilled || p != s.total) t.initial = -1;
  return t;
}

}  // namespace hudsim::physics::sand
