// The sand work of one step (physics/sand: the particles' contact and integration, settling,
// cutting, relaxation and the mass balance) with 500, 2,000 and 5,000 active particles: a block
// of touching particles (a 2.02 r lattice) falling onto the field, timed over the 300 steps after
// it lands, next to the field (off its grid, so no particle merges: all stay awake and in contact). Also the
// sand-off case: a field with no particles and no tool near it. Prints one line per count:
//   particles=N us_per_step=X ns_per_particle_step=Y
// (thread CPU time, median of 5 runs).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <memory>
#include <vector>

#include "physics/sand/sand.h"

namespace {
using namespace hudsim;
using namespace hudsim::physics::sand;

double thread_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

std::unique_ptr<SandElement> field(int cap) {
  dsl::WorldDesc w;
  w.sand.present = true;
  w.sand.x_min = -6, w.sand.x_max = 6, w.sand.y_min = -6, w.sand.y_max = 6;
  w.sand.particle_cap = cap;
  dsl::SandPileDesc p;
  p.name = "pile", p.x = 4, p.y = 4, p.size_x = 3, p.size_y = 3, p.height = 0.8;
  w.sand.piles.push_back(p);
  return make_free_field(w, 1.3e-3, "bench.world");
}

void step(SandElement& e, double t) { step_free_field(e, t, 1.3e-3); }

// A block of n particles, 20 per row and column layer footprint, dropped from just above the ground.
double time_block(int n) {
  std::vector<double> runs;
  for (int rep = 0; rep < 5; ++rep) {
    auto e = field(n);
    const double r = e->model().radius, s = 2.02 * r;
    const int side = 20;
    for (int k = 0; k < n; ++k) {
      const int i = k % side, j = (k / side) % side, l = k / (side * side);
      e->add_particle(physics::Vec3(8.0 + i * s + 0.001 * (l % 3), -2.0 + j * s, r + 0.01 + l * s), physics::Vec3::Zero());
    }
    double t = 0.0;
    for (int k = 0; k < 60; ++k) step(*e, t += 1.3e-3);  // land and settle into contact
    const double t0 = thread_seconds();
    const int steps = 300;
    for (int k = 0; k < steps; ++k) step(*e, t += 1.3e-3);
    runs.push_back((thread_seconds() - t0) / steps * 1e6);
    if (static_cast<int>(e->particles().size()) != n) std::fprintf(stderr, "warning: %zu of %d particles left\n", e->particles().size(), n);
  }
  std::sort(runs.begin(), runs.end());
  return runs[runs.size() / 2];
}

double time_idle() {
  auto e = field(4000);
  double t = 0.0;
  for (int k = 0; k < 100; ++k) step(*e, t += 1.3e-3);
  std::vector<double> runs;
  for (int rep = 0; rep < 5; ++rep) {
    const double t0 = thread_seconds();
    for (int k = 0; k < 100000; ++k) step(*e, t += 1.3e-3);
    runs.push_back((thread_seconds() - t0) / 100000 * 1e6);
  }
  std::sort(runs.begin(), runs.end());
  return runs[runs.size() / 2];
}

}  // namespace

int main() {
  std::printf("particles=0 us_per_step=%.3f (sand off: a 240 x 240 cell field at rest, no tool near it)\n", time_idle());
  for (const int n : {500, 2000, 5000}) {
    const double us = time_block(n);
    std::printf("particles=%d us_per_step=%.1f ns_per_particle_step=%.0f\n", n, us, us * 1e3 / n);
  }
  return 0;
}
