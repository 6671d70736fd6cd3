// Sand particles: spheres of one radius with a whole number of mass quanta each, in contact with
// each other (a dense grid of cells sorted by cell, ParticleWorkspace), with the tool's inner walls and floor,
// and with the field's surface (or the rigid ground off the grid).
//
// Integration: once per step, in the element's begin_step(), semi-implicit (symplectic) Euler
// v += h F / m, p += h v at the machine's step h. The penalty law is chosen from the particle mass
// and h (SandModel): k = m (0.35 / h)^2, so one contact oscillates at w h = 0.35, far below the
// explicit limit w h = 2, and a column of ~10 stacked contacts (w h ~ 0.35 sqrt(10) ~ 1.1) still
// stays below it; the normal damping is 30 % of critical, and the regularized Coulomb friction's
// viscous slope is capped at m / (4 h) so it never over-corrects in one step. Forces on the tool
// are held constant over the step the particles take (the element applies them in every stage
// of the multibody step): the impulse on the particles and on the tool is equal and opposite.
//
// Sleeping: a particle at rest relative to the tool for rest_steps steps inside its inner volume
// is carried rigidly in the tool's frame (no contact work; its weight loads the tool) until the
// tool turns it more than 8 degrees against gravity or accelerates hard. A particle at rest on
// the field merges back into the cell under it (sand_element.cpp).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "physics/sand/sand_field.h"
#include "physics/sand/sand_model.h"

namespace hudsim::physics::sand {

struct ParticleState {
  std::vector<Vec3> p;               // (n) world position of the centre
  std::vector<Vec3> v;               // (n) world velocity
  std::vector<std::int32_t> q;       // (n) mass quanta
  std::vector<std::uint8_t> asleep;  // (n) 1: at rest in the tool, carried at p_B
  std::vector<std::uint8_t> in_tool; // (n) 1: inside the tool's inner volume (last check)
  std::vector<std::uint16_t> rest;   // (n) consecutive steps at rest
  std::vector<Vec3> p_B;             // (n) position in the tool's frame while asleep
  std::vector<Vec3> g_B;             // (n) gravity direction in the tool's frame when it fell asleep
  Quanta total = 0;                  // sum of q, exact
  Vec3 tool_v_prev = Vec3::Zero();   // the tool's centre-of-mass velocity a step ago
  std::size_t size() const { return p.size(); }
  bool empty() const { return p.empty(); }
};

// Work arrays allocated once for the particle cap.
// Contact search: a dense grid of cubic cells over the particles' bounding box (one empty cell of
// padding on every side), cells of 2 r (the contact distance), enlarged when the box would need
// more than max_cells (particles spread far apart: larger cells stay correct, they only hold more
// candidates). Particles are counting-sorted by cell (stable: index order within a cell, so the
// pair order and the sums are deterministic) and their positions, velocities and masses gathered
// in that order, so a cell's particles are contiguous in memory and three cells adjacent in x are
// one contiguous range: the half shell of a particle is 5 ranges, with no hashing and no
// collisions to reject. Sleeping particles (carried by the tool) are sorted into a second grid of
// the same cells after the awake ones, so that pairs of them are never visited. Building it is
// O(n + cells), cells <= max(4096, 4 n).
struct ParticleWorkspace {
  std::vector<Vec3> f;                  // (cap) force of the step, in sorted order
  std::vector<std::int32_t> cell_start; // (2 max_cells + 1) first sorted index of each cell (awake, sleeping)
  std::vector<std::int32_t> cell;       // (cap) cell of each particle (by particle index)
  std::vector<std::int32_t> order;      // (cap) particle index at each sorted position
  std::vector<Vec3> ps, vs;             // (cap) positions and velocities in sorted order
  std::vector<double> ms;               // (cap) masses in sorted order
  std::int32_t max_cells = 0;           // what cell_start holds
  Vec3 origin = Vec3::Zero();           // corner of cell (0, 0, 0) (the padding cell)
  double inv_cell = 0.0;                // 1 / the cell size
  std::int32_t nx = 0, ny = 0, nz = 0;  // grid size, padding included
  std::int32_t ncell = 0;               // nx ny nz: cell_start holds the awake particles' cells, then the sleeping ones'
  std::int32_t awake = 0;               // awake particles: sorted positions [0, awake)
  std::size_t in_grid = 0;              // particles in the grid (indices below it)
};

// The wrench of the particles on the tool over a step, about the world origin.
struct ToolLoad {
  Vec3 f_W = Vec3::Zero();
  Vec3 n_O_W = Vec3::Zero();
  void add(const Vec3& f, const Vec3& p) { f_W += f, n_O_W += p.cross(f); }
};

ParticleState make_particle_state(const SandModel& m);
ParticleWorkspace make_particle_workspace(const SandModel& m);

// Adds a particle (the caller checks the cap).
void spawn_particle(ParticleState& s, const Vec3& p, const Vec3& v, std::int32_t q);
// Removes particle i (the last takes its place).
void remove_particle(ParticleState& s, std::size_t i);
// Whether no particle's centre lies within `clearance` (at most 2 r) of p (the grid plus the
// particles added since it was built).
bool space_free(const SandModel& m, const ParticleState& s, const ParticleWorkspace& w, const Vec3& p, double clearance);

// One step h of every particle: wakes/carries the sleeping ones with the tool, contact forces,
// semi-implicit Euler. `tool` is null without a tool. Returns false on a non-finite state.
bool step_particles(const SandModel& m, const FieldState& f, const BodyKinematics* tool, double h, ParticleState& s,
                    ParticleWorkspace& w, ToolLoad& load);

// After the step: rest counters, sleep in the tool, in_tool flags; merges particles at rest on the
// field into it (deposits tagged by the delivery zone). Returns the quanta merged.
Quanta settle_particles(const SandModel& m, FieldState& f, const BodyKinematics* tool, ParticleState& s);

}  // namespace hudsim::physics::sand
