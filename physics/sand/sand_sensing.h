// Sensing the sand: the exact mass balance, the bucket's true payload, the delivery and spill
// meters (the loader scale's payload estimate: sand_scale.h).
//
// Every quantum of sand is in exactly one place (SandTotals, integer quanta, exact):
//   in_field      the field's cells, less what came to rest there from particles (moved, spilled):
//                 the piles' own sand still lying where it was
//   in_bucket     the particles inside the tool's inner volume or its heap (sand_model.h,
//                 inside_tool) plus the tool's cut reservoir (less than three particles)
//   in_particles  every other particle: falling, sliding, or resting where it cannot merge (off the grid)
//   moved         sand come to rest in the field inside the delivery zone (particles merged into
//                 a cell whose centre lies in the zone), less what was dug or slumped away again
//                 (digging and slumping take deposited sand first, sand_field.h)
//   spilled       sand come to rest in the field outside the delivery zone after leaving the tool
//                 or a pile, with the same bookkeeping
// and in_field + in_bucket + in_particles + moved + spilled == initial, always: the element checks
// it every step (the full recount in debug builds) and fails the step otherwise.
// `moved` and `spilled` follow the sand: a delivered heap slumping across the zone's edge stays
// delivered; digging delivered sand up again takes it off the meter.
//
// The payload estimate, the loader scale (ScaleModel, ScaleState): sand_scale.h.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "physics/sand/sand_digging.h"
#include "physics/sand/sand_field.h"
#include "physics/sand/sand_model.h"
#include "physics/sand/sand_particles.h"
#include "physics/sand/sand_scale.h"

namespace hudsim::physics::sand {

struct SandTotals {
  Quanta initial = 0, in_field = 0, in_bucket = 0, in_particles = 0, moved = 0, spilled = 0;
  std::int64_t particles = 0, capped = 0;
  double quantum = 0.001;  // kg per quantum
  bool balanced() const { return in_field + in_bucket + in_particles + moved + spilled == initial; }
  double kg(Quanta q) const { return static_cast<double>(q) * quantum; }
};

// From the running sums (O(particles)).
SandTotals count_totals(const SandModel& m, const FieldState& f, const ParticleState& s, const DigState& d, Quanta initial);
// From scratch: every cell and particle summed again (the debug check; tests).
SandTotals recount_totals(const SandModel& m, const FieldState& f, const ParticleState& s, const DigState& d,
                          Quanta initial);

}  // namespace hudsim::physics::sand
