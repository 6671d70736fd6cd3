// Sensing the sand: the exact mass balance, the bucket's true payload, the delivery and spill
// meters, and the loader scale's payload estimate.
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
// The payload estimate (BucketScale): as a loader scale, from the lift cylinders' pressures
// F = sum (p_a A_a - p_b A_b) and the loader geometry: by virtual work about the boom pivot P at
// a fixed tilt, a load W at the carrier pin T (the parallel linkage translates the tool with T)
// balances F dl/dtheta = W dz_T/dtheta, so W = F (u . (a x (e - P))) / ((a x (T - P)) . z) with u
// the cylinder's axis, e its eye on the boom and a the boom's axis. The empty loader's own W is
// calibrated per boom-angle bin with the empty bucket held still (an automatic zero whenever the
// bucket is empty and the boom at rest, as the operator's calibration lift); the estimate is
// (W - W_empty(theta)) / g. Seal friction is not in the pressures: the estimate errs by it.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "physics/sand/sand_digging.h"
#include "physics/sand/sand_field.h"
#include "physics/sand/sand_model.h"
#include "physics/sand/sand_particles.h"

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

// The loader scale (see the top of this file). Geometry in body frames (from the centre of mass).
struct ScaleModel {
  bool present = false;
  struct Cylinder {
    BodyIndex base_body, eye_body;
    Vec3 base_B = Vec3::Zero(), eye_B = Vec3::Zero();
    double area_a = 0.0, area_b = 0.0;
    int signal_pa = -1, signal_pb = -1;  // indices into the machine's element signals
  };
  std::vector<Cylinder> cylinders;
  BodyIndex boom_parent, boom_child;     // the boom joint's bodies
  Vec3 pivot_B = Vec3::Zero();           // the boom pivot on its child (centre-of-mass frame)
  Vec3 axis_parent_B = Vec3::UnitZ();    // the boom axis on the parent
  int boom_q = -1, boom_v = -1;          // the boom coordinate and velocity
  BodyIndex carrier_body;                // the carrier joint's child
  Vec3 carrier_B = Vec3::Zero();         // the carrier pin on it
  double gravity = 9.81;
  static constexpr int kBins = 24;
  double theta_min = -0.5, theta_max = 1.6;  // rad, the bins' span
};

struct ScaleState {
  std::array<double, ScaleModel::kBins> w_empty{};      // N, the empty loader's W in each bin
  std::array<double, ScaleModel::kBins> theta_empty{};  // rad, where it was sampled
  std::array<std::uint8_t, ScaleModel::kBins> calibrated{};
  double estimate = 0.0;  // kg
};

// The equivalent load W (N) at the carrier pin from the cylinder forces; false when degenerate.
bool scale_load(const ScaleModel& s, std::span<const BodyKinematics> bodies, std::span<const double> signals, double& W);
// Updates the calibration (empty and at rest) and the estimate.
void update_scale(const ScaleModel& s, std::span<const BodyKinematics> bodies, std::span<const double> z,
                  std::span<const double> zdot, std::span<const double> signals, bool empty, ScaleState& st);

}  // namespace hudsim::physics::sand
