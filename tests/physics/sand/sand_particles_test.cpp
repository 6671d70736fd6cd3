// Particles on the field without a tool (physics/sand/sand_particles.h): they fall, come to rest
// and merge into the field; the mass balance stays exact over an hour of steps.
#include <gtest/gtest.h>

#include <cstdio>

#include "physics/sand/sand.h"

namespace hudsim::test {
namespace {

using namespace physics::sand;

std::unique_ptr<SandElement> flat_field(int cap = 4000) {
  dsl::WorldDesc w;
  w.sand.present = true;
  w.sand.x_min = -3, w.sand.x_max = 3, w.sand.y_min = -3, w.sand.y_max = 3;
  w.sand.particle_cap = cap;
  w.zones.push_back({"dump", 1.5, 0, 3, 6});  // x in 0..3
  w.sand.delivery = "dump";
  return make_free_field(w, 1.3e-3, "test.world");
}

void step(SandElement& e, double t) { step_free_field(e, t, 1.3e-3); }

TEST(SandParticles, DroppedParticlesComeToRestAndMergeAsDeliveredOrSpilled) {
  auto e = flat_field();
  int k = 0;
  for (double x = -1.0; x <= 1.0; x += 0.25)
    for (double y = -1.0; y <= 1.0; y += 0.25) e->add_particle(physics::Vec3(x + 0.01, y, 0.5 + 0.02 * (k++ % 5)), physics::Vec3::Zero());
  const std::size_t n = e->particles().size();
  double t = 0.0;
  int steps = 0;
  while (!e->particles().empty() && steps < 20000) step(*e, t += 1.3e-3), ++steps;
  const SandTotals s = e->recount();
  std::printf("%zu particles merged in %d steps: moved %.2f kg (x > 0), spilled %.2f kg\n", n, steps, s.kg(s.moved), s.kg(s.spilled));
  EXPECT_TRUE(e->particles().empty());
  EXPECT_TRUE(s.balanced());
  EXPECT_EQ(s.moved + s.spilled, s.initial);
  EXPECT_GT(s.moved, 0);
  EXPECT_GT(s.spilled, 0);
}

// An hour of steps (2.8 million) with particles raining onto the field and merging: not a gram lost.
TEST(SandParticles, AnHourOfStepsKeepsEveryQuantum) {
  auto e = flat_field(64);
  const long steps = 2'770'000;  // 1 h / 1.3 ms
  double t = 0.0;
  long added = 0;
  for (long i = 0; i < steps; ++i) {
    if (i % 400 == 0 && e->add_particle(physics::Vec3(-2.0 + 0.37 * (added % 11), -2.0 + 0.41 * (added % 9), 0.6), physics::Vec3(0.3, 0.0, 0.0)))
      ++added;
    step(*e, t += 1.3e-3);
    ASSERT_TRUE(e->step_failure().empty()) << e->step_failure();
    ASSERT_TRUE(e->totals().balanced()) << "step " << i;
  }
  const SandTotals s = e->recount();
  std::printf("one hour: %ld particles dropped, initial %lld g, field %lld g, particles %lld g\n", added, (long long)s.initial,
              (long long)(s.in_field + s.moved + s.spilled), (long long)s.in_particles);
  EXPECT_TRUE(s.balanced());
  EXPECT_EQ(s.initial, added * e->model().particle_quanta);
}

}  // namespace
}  // namespace hudsim::test
