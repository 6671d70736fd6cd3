// Digging: the tool (the bucket) against the field.
//
// Resistance (every stage of the multibody step, dig_forces): force points on the tool.
//  - Along the cutting edge, each edge point d below the field's surface just ahead of it meets the
//    cutting resistance of the fundamental earthmoving equation's gravity term,
//    F = N_gamma rho g d^2 w (w the edge length per point; N_gamma, the world's `cutting_factor`,
//    1.5 for a loose, cohesionless heap), opposed to the point's velocity (viscous below 5 cm/s so the force vanishes at rest).
//  - Under the floor and the side walls' bottoms, points d below the surface are carried by a
//    bearing penalty (`bearing_stiffness` per point area) with damping (`bearing_damping`), and dragged by Coulomb friction.
//  The forces act on the tool; the field is world-fixed (their reaction goes to the ground), so
//  digging loads the cylinders, the engine and the tires through the mechanism.
//
// Cutting (once per step, after the integration, cut_field): sand of every cell whose column
// passes through the tool's inner box above the box's lower boundary leaves the cell (whole quanta)
// into the tool's reservoir (at most a few particles' worth); whole particles are spawned from the
// reservoir inside the tool, with the local tool velocity: at the cut point if free, else at the
// lowest free one of a few places drawn (a fixed pseudo-random sequence) over the inner volume and
// its heap: cut sand is pushed back into the bucket and heaps over its mouth. A full bucket (no free place) or the particle cap stop the cutting: the
// sand stays in the field and the cap counter counts the refusals. Leftover quanta (less than a
// particle) join the last particle in the tool once the tool stops cutting.
#pragma once

#include <cstdint>

#include "physics/sand/sand_field.h"
#include "physics/sand/sand_model.h"
#include "physics/sand/sand_particles.h"

namespace hudsim::physics::sand {

struct DigState {
  Quanta reservoir = 0;          // cut from the field, not yet a particle (counted in the tool)
  Vec3 last_cut_B = Vec3::Zero();  // where the last sand was cut (tool frame)
  std::int64_t capped = 0;       // spawns refused by the particle cap
  Quanta cut_this_step = 0;
  std::uint64_t lcg = 0x9E3779B97F4A7C15ull;  // spawn-place sequence (deterministic)
};

// Adds the resistance of the field on the tool at the current kinematics.
void dig_forces(const SandModel& m, const FieldState& f, const BodyKinematics& tool, Loads& loads);

// Moves the field's sand inside the tool into particles (see the top of this file).
void cut_field(const SandModel& m, FieldState& f, const BodyKinematics& tool, ParticleState& s,
               const ParticleWorkspace& w, DigState& d);

// Whether the tool's lowest point is above every sand surface (the field work is skipped).
bool tool_clear_of_field(const SandModel& m, const FieldState& f, const BodyKinematics& tool);

}  // namespace hudsim::physics::sand
