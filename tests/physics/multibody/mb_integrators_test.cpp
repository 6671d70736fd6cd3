// Convergence order of every integrator and loop-closure pair, on two four-bars built for it,
// each against its own independent reference (mb_planar_four_bar_reference.h: one coordinate,
// closed-form kinematics, RK4 + Richardson at a fine step):
//   gram:  a fast crank-rocker of gram-scale links (2-50 g, inertias 4e-8..5e-6 kg m^2) with a
//          stiff spring on the coupler and a small driving torque, 0.05 s, in the world xy plane;
//   metre: a slow crank-rocker (links 0.5 / 1.7 / 1.2 m, ground 1.6 m, 2-5 kg) under gravity with
//          a soft spring, 1 s, in a plane tilted 30 degrees about x (all three point rows of the cut
//          stay in the dynamics, one of them redundant) with gravity partly across the plane.
// The error is the crank angle at the end. RK4 must gain >= 12 per halving of the step and the
// trapezoidal rule >= 3.5, until the error reaches round-off or the penalty's model error.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "physics/physics.h"
#include "tests/physics/multibody/mb_planar_four_bar_reference.h"
#include "tests/physics/multibody/mb_spatial_crank_rocker_reference.h"
#include "tests/physics/multibody/mb_test_models.h"

namespace {
using namespace hudsim::physics;
using hudsim::physics::testing::PlanarFourBar;
using hudsim::physics::testing::SpatialCrankRocker;

struct Mechanism {
  const char* name;
  PlanarFourBar ref;
  double t2_0, w2_0, duration;
  double tilt;         // rotation of the mechanism's plane about world x (rad)
  double g_normal;     // gravity component along the plane normal (m/s^2)
  double reference;    // crank angle change at the end (set by reference_solution)
};

Mechanism gram_scale() {
  Mechanism m{"gram", {}, 1.0, 12.0, 0.05, 0.0, 0.0, 0.0};
  PlanarFourBar& r = m.ref;
  r.a = 0.015, r.b = 0.05, r.c = 0.04, r.d = 0.05;
  r.mass = {0.002, 0.01, 0.05};
  r.inertia = {4e-8, 2.5e-6, 5e-6};
  r.s = {0.008, 0.02, 0.025};
  r.e = {0.0, 0.004, -0.003};
  r.gx = 0.0, r.gy = -9.81;
  r.torque = 2e-4;
  r.stiffness = 2000.0;  // N/m on ~10 g: ~450 rad/s
  r.sx = 0.0, r.sy = 0.05, r.sa = 0.03, r.se = 0.0;
  const PlanarFourBar::Kinematics k = r.kinematics(m.t2_0);
  const PlanarFourBar::Point S = r.point(k, 1, r.sa, r.se);
  r.rest = std::hypot(S.p.x - r.sx, S.p.y - r.sy) - 0.004;  // 4 mm of pretension
  return m;
}

Mechanism metre_scale() {
  Mechanism m{"metre", {}, 0.5, 2.0, 1.0, 0.5235987755982988, -4.0, 0.0};
  PlanarFourBar& r = m.ref;
  r.a = 0.5, r.b = 1.7, r.c = 1.2, r.d = 1.6;
  r.mass = {2.0, 5.0, 4.0};
  r.inertia = {2.0 * 0.25 / 12, 5.0 * 1.7 * 1.7 / 12, 4.0 * 1.44 / 12};
  r.s = {0.25, 0.85, 0.6};
  r.e = {0.0, 0.05, 0.0};
  r.gx = 0.0, r.gy = -9.81 * std::cos(m.tilt);  // the in-plane part of gravity (see below)
  r.torque = 5.0;
  r.stiffness = 200.0;
  r.sx = 0.8, r.sy = 1.5, r.sa = 1.2, r.se = 0.0;
  const PlanarFourBar::Kinematics k = r.kinematics(m.t2_0);
  const PlanarFourBar::Point S = r.point(k, 1, r.sa, r.se);
  r.rest = std::hypot(S.p.x - r.sx, S.p.y - r.sy) - 0.1;
  return m;
}

// The reference crank-angle change: RK4 at 2^k steps, Richardson between k and k + 1, refined
// until two successive estimates agree to 1e-12 rad.
void reference_solution(Mechanism& m) {
  double prev = NAN;
  for (long n = 1 << 14;; n *= 2) {
    const double t = m.ref.solve(m.t2_0, m.w2_0, m.duration, n)[0] - m.t2_0;
    if (std::abs(t - prev) < 1e-12) {
      m.reference = t;
      return;
    }
    prev = t;
    ASSERT_LT(n, 1L << 24) << m.name << ": the reference does not converge";
  }
}

Model solver_model(const Mechanism& mech, Integrator integrator, LoopMethod loop, double h) {
  ModelBuilder b = hudsim::physics::testing::planar_four_bar_builder(mech.ref, mech.t2_0, mech.w2_0, mech.tilt, mech.g_normal, mech.name);
  b.set_integrator(integrator);
  b.set_loop(loop);
  b.set_step(h);
  return b.build();
}

// Crank angle change - reference at the end of the run (signed).
double crank_deviation(const Mechanism& mech, Integrator integrator, LoopMethod loop, double h) {
  examples::Simulation sim(solver_model(mech, integrator, loop, h));
  const long n = std::lround(mech.duration / h);
  for (long i = 0; i < n; ++i) {
    const Status st = sim.step();
    if (!st.ok()) {
      ADD_FAILURE() << mech.name << ": " << describe(sim.model(), st);
      return INFINITY;
    }
  }
  const int q = sim.model().joints[sim.model().find_joint("crank_pivot")].q_start;
  return sim.state().q[q] - mech.reference;
}
double crank_error(const Mechanism& mech, Integrator integrator, LoopMethod loop, double h) {
  return std::abs(crank_deviation(mech, integrator, loop, h));
}

const char* label(Integrator i, LoopMethod l) {
  if (i == Integrator::kRk4) return l == LoopMethod::kLagrange ? "rk4+lagrange" : "rk4+penalty";
  return l == LoopMethod::kLagrange ? "trap+lagrange" : l == LoopMethod::kAli3p ? "trap+ali3p" : "trap+penalty";
}

struct Pair {
  Integrator integrator;
  LoopMethod loop;
};
constexpr Pair kPairs[] = {{Integrator::kRk4, LoopMethod::kLagrange},
                           {Integrator::kRk4, LoopMethod::kPenalty},
                           {Integrator::kTrapezoidal, LoopMethod::kAli3p},
                           {Integrator::kTrapezoidal, LoopMethod::kLagrange},
                           {Integrator::kTrapezoidal, LoopMethod::kPenalty}};

// Signed errors at h0, h0/2, h0/4, ... (n step sizes).
std::vector<double> deviations(const Mechanism& m, Pair p, double h0, int n) {
  std::vector<double> e;
  for (int k = 0; k < n; ++k) e.push_back(crank_deviation(m, p.integrator, p.loop, h0 / (1 << k)));
  std::printf("%-6s %-14s h0 %.3g:", m.name, label(p.integrator, p.loop), h0);
  for (double x : e) std::printf(" %+.3e", x);
  std::printf("\n");
  return e;
}

// The observed order. Lagrange and ALI3-P converge to the exact solution: every halving whose
// finer error is above round-off (`floor`) gains at least `ratio`. Penalty converges to its own
// model, which differs from the exact one by a constant d: the error is C h^p + d, and the
// differences between successive step sizes, C h^p (1 - 2^-p), gain the same 2^p per halving
// whatever d is (as long as they are above round-off). Returns the halvings checked.
int expect_order(const Mechanism& m, Pair p, const std::vector<double>& d, double ratio, double floor) {
  std::printf("%-7s %-14s floor %.2e, ratios:", m.name, label(p.integrator, p.loop), floor);
  std::vector<double> e;
  if (p.loop == LoopMethod::kPenalty)
    for (std::size_t k = 0; k + 1 < d.size(); ++k) e.push_back(std::abs(d[k] - d[k + 1]));
  else
    for (double x : d) e.push_back(std::abs(x));
  int checked = 0;
  for (std::size_t k = 0; k + 1 < e.size(); ++k) {
    if (e[k + 1] <= floor) break;
    ++checked;
    std::printf(" %.1f", e[k] / e[k + 1]);
    EXPECT_GE(e[k] / e[k + 1], ratio) << m.name << " " << label(p.integrator, p.loop) << ": halving " << k;
  }
  std::printf("\n");
  EXPECT_GE(checked, 3) << m.name << " " << label(p.integrator, p.loop);
  return checked;
}

// Penalty's round-off: its large factor makes the end angle sensitive to the last bits of the
// state (alpha Phi_z^T Phi_z against Mz: ~eps alpha / m_loop of the accelerations per solve, and
// the loop's own dynamics carry it to the end). Measured as the largest change of the end angle
// over the sweep when the initial crank rate is perturbed by 1e-13 rad/s; a difference of two
// runs must be 4x above it to count for the order. On the metre-scale four-bar at the default
// alpha (3e8 m_loop) it is ~5e-7 rad, 100x the penalty's model error there (~4e-9 rad: 4.3e-7 at
// alpha / 100, where the round-off is 3e-9 and the model error a constant of the step size).
double penalty_roundoff(const Mechanism& m, Pair p, const std::vector<double>& d, double h0) {
  Mechanism perturbed = m;
  perturbed.w2_0 += 1e-13;
  double spread = 0.0;
  for (std::size_t k = 0; k < d.size(); ++k)
    spread = std::max(spread, std::abs(crank_deviation(perturbed, p.integrator, p.loop, h0 / (1 << k)) - d[k]));
  return spread;
}

class Convergence : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    gram_ = new Mechanism(gram_scale());
    metre_ = new Mechanism(metre_scale());
    reference_solution(*gram_);
    reference_solution(*metre_);
  }
  static void TearDownTestSuite() {
    delete gram_;
    delete metre_;
  }
  static Mechanism* gram_;
  static Mechanism* metre_;
};
Mechanism* Convergence::gram_ = nullptr;
Mechanism* Convergence::metre_ = nullptr;

TEST_F(Convergence, TheReferenceConservesEnergyWithoutTorque) {
  for (const Mechanism* m : {gram_, metre_}) {
    PlanarFourBar r = m->ref;
    r.torque = 0.0;
    const auto y = r.solve(m->t2_0, m->w2_0, m->duration, 1 << 15);
    const double E0 = r.energy(m->t2_0, m->w2_0), E1 = r.energy(y[0], y[1]);
    EXPECT_LT(std::abs(E1 - E0), 1e-11 * std::abs(E0)) << m->name;
  }
}

// Step sizes: RK4 from where it is accurate (ratio ~18) to ~1e-9 rad, the trapezoidal rule down
// to below 1e-8 rad; every size divides the duration. Penalty pairs start at larger steps and
// take the differences, whose floor is the penalty's own: round-off of the penalty solve's
// conditioning (see mb_model.cpp), ~5e-8 rad of either sign on the gram-scale four-bar and up to
// ~2e-7 rad on the metre-scale one, where the sweep stops before it.
struct Sweep {
  double h0;
  int sizes;
};
Sweep sweep(const Mechanism& m, Pair p) {
  const bool gram = std::string(m.name) == "gram";
  const bool rk4 = p.integrator == Integrator::kRk4, penalty = p.loop == LoopMethod::kPenalty;
  if (gram) return rk4 ? Sweep{2.5e-3, penalty ? 5 : 6} : Sweep{penalty ? 2.5e-5 : 2e-5, penalty ? 5 : 6};
  // RK4 + penalty from 0.1 s (10 steps, already asymptotic: the Lagrange pair gains 17.6 from 0.1
  // to 0.05 s), so that three differences stay well above the penalty's round-off
  // The trapezoidal penalty pair from 8 ms: its differences reach the round-off floor (~5e-7 rad)
  // near h = 5e-4 s, so a sweep from 2 ms had only two halvings above it.
  return rk4 ? Sweep{penalty ? 0.1 : 5e-2, penalty ? 5 : 6} : Sweep{penalty ? 8e-3 : 2e-3, penalty ? 6 : 7};
}
double floor_of(Pair p) { return p.loop == LoopMethod::kPenalty ? 5e-8 : 2e-11; }
// The floor for a sweep: round-off (Lagrange, ALI3-P), or for penalty the larger of 5e-8 rad and
// 4x its measured round-off.
double sweep_floor(const Mechanism& m, Pair p, const std::vector<double>& d, double h0) {
  if (p.loop != LoopMethod::kPenalty) return floor_of(p);
  const double noise = penalty_roundoff(m, p, d, h0);
  std::printf("%-7s %-14s round-off (initial rate + 1e-13 rad/s): %.2e rad\n", m.name, label(p.integrator, p.loop), noise);
  return std::max(floor_of(p), 4.0 * noise);
}

TEST_F(Convergence, GramScaleEveryPairAtItsOrder) {
  for (Pair p : kPairs) {
    const Sweep w = sweep(*gram_, p);
    const std::vector<double> d = deviations(*gram_, p, w.h0, w.sizes);
    expect_order(*gram_, p, d, p.integrator == Integrator::kRk4 ? 12.0 : 3.5, sweep_floor(*gram_, p, d, w.h0));
    if (p.loop != LoopMethod::kPenalty) {
      EXPECT_LT(std::abs(d.back()), 1e-8) << label(p.integrator, p.loop);
    }
  }
}

TEST_F(Convergence, MetreScaleEveryPairAtItsOrder) {
  for (Pair p : kPairs) {
    const Sweep w = sweep(*metre_, p);
    const std::vector<double> d = deviations(*metre_, p, w.h0, w.sizes);
    expect_order(*metre_, p, d, p.integrator == Integrator::kRk4 ? 12.0 : 3.5, sweep_floor(*metre_, p, d, w.h0));
    if (p.loop != LoopMethod::kPenalty) {
      EXPECT_LT(std::abs(d.back()), 1e-8) << label(p.integrator, p.loop);
    }
  }
}

// The metre-scale crank-rocker without its torque (conservative) over 10 s at the real-time step
// h = 1.3 ms: the trapezoidal rule's energy error stays a bounded oscillation with ALI3-P and
// Lagrange closure. Measured: ALI3-P 6.6e-4 J, Lagrange 2.8e-3 J, with E0 = 55.8 J.
TEST_F(Convergence, MetreScaleTrapezoidalEnergyAtTheRealTimeStep) {
  Mechanism m = *metre_;
  m.ref.torque = 0.0;
  for (LoopMethod loop : {LoopMethod::kAli3p, LoopMethod::kLagrange}) {
    examples::Simulation sim(solver_model(m, Integrator::kTrapezoidal, loop, 1.3e-3));
    const double E0 = sim.energy();
    double dE = 0.0;
    for (int i = 0; i < 7692; ++i) {
      ASSERT_TRUE(sim.step().ok());
      if (i % 10 == 0) dE = std::max(dE, std::abs(sim.energy() - E0));
    }
    std::printf("metre  trap+%-9s h 1.3e-3, 10 s: energy error %.3e J of E0 %.4g J\n",
                loop == LoopMethod::kAli3p ? "ali3p" : "lagrange", dE, E0);
    EXPECT_LT(dE, 1e-2);
  }
}

// The targets at h = 1e-6 s on the gram-scale mechanism.
TEST_F(Convergence, GramScaleAtOneMicrosecond) {
  const double h = 1e-6;
  const struct {
    Pair pair;
    double limit;
  } targets[] = {{{Integrator::kRk4, LoopMethod::kLagrange}, 1e-8},
                 {{Integrator::kRk4, LoopMethod::kPenalty}, 1e-7},
                 {{Integrator::kTrapezoidal, LoopMethod::kAli3p}, 2e-7},
                 {{Integrator::kTrapezoidal, LoopMethod::kLagrange}, 2e-7}};
  for (const auto& t : targets) {
    const double e = crank_error(*gram_, t.pair.integrator, t.pair.loop, h);
    std::printf("gram   %-14s h 1e-06: %.3e (target %.0e)\n", label(t.pair.integrator, t.pair.loop), e, t.limit);
    EXPECT_LE(e, t.limit) << label(t.pair.integrator, t.pair.loop);
  }
}

// The spatial crank-rocker: an RSSR linkage with links 0.5 / 1.7 / 1.2 m and 1.6 m of
// ground (the crank turning about z at the origin, the rocker about an axis tilted 0.5 rad from z
// about the ground line x, the coupler with a ball at each end, cut at the rocker's ball; square
// rods of 5 cm, 2 / 5 / 4 kg; gravity -9.81 along y), against its own independent reference
// (mb_spatial_crank_rocker_reference.h: one coordinate, the rocker angle in closed form, RK4 +
// Richardson). All three point rows of the cut are in the dynamics, and the coupler's spin about
// its own axis is a free coordinate of the solver's model (nv = 5, 2 DOF) that no load drives.
// Before this changes the trapezoidal rule with ALI3-P stalled on it at 3.5e-6..8e-6 rad
// for h <= 2.5e-4 s (and failed at 1.6e-5 s), and the trapezoidal rule with penalty failed at
// h = 1.3e-3 s and 1e-3 s with the mass-scaled penalty factor (its iterations stall at round-off
// near a turning point of the crank, see mb_integrator_trapezoidal.cpp).
SpatialCrankRocker spatial_crank_rocker() {
  SpatialCrankRocker r;
  r.f2 = {0.0, std::cos(0.5), std::sin(0.5)};
  return r;
}
constexpr double kSpatialT0 = 0.5, kSpatialW0 = 2.0;

Vec3 vec(const SpatialCrankRocker::V& p) { return Vec3(p.x, p.y, p.z); }

Model spatial_model(const SpatialCrankRocker& r, Integrator integrator, LoopMethod loop, double h,
                    double w0 = kSpatialW0) {
  using hudsim::physics::testing::cut_at;
  using hudsim::physics::testing::joint_at;
  using hudsim::physics::testing::rod;
  const SpatialCrankRocker::Kinematics k = r.kinematics(kSpatialT0);
  ModelBuilder b("spatial_crank_rocker");
  const int crank = rod(b, "crank", vec(r.A), vec(k.B), r.mass[0], r.section);
  const int coupler = rod(b, "coupler", vec(k.B), vec(k.C), r.mass[1], r.section);
  const int rocker = rod(b, "rocker", vec(r.D), vec(k.C), r.mass[2], r.section);
  const Vec3 k1 = vec(r.e1).cross(vec(r.e2)), k2 = vec(r.f1).cross(vec(r.f2));
  joint_at(b, "crank_pivot", JointType::kRevolute, 0, crank, vec(r.A), k1, {}, {w0});
  // the ball's rates: the coupler's angular velocity relative to the crank in F (= world axes
  // here), without spin about the coupler's own axis
  const Vec3 w_rel = (vec(k.w2) - k1) * w0;
  joint_at(b, "ball_b", JointType::kSpherical, crank, coupler, vec(k.B), Vec3::UnitZ(), {},
           {w_rel.x(), w_rel.y(), w_rel.z()});
  joint_at(b, "rocker_pivot", JointType::kRevolute, 0, rocker, vec(r.D), k2, {}, {k.pp * w0});
  cut_at(b, "ball_c", JointType::kSpherical, coupler, rocker, vec(k.C), Vec3::UnitZ());
  if (r.torque != 0.0) b.add_joint_force("drive", "crank_pivot", 0, r.torque);
  b.set_gravity(vec(r.g));
  b.set_integrator(integrator);
  b.set_loop(loop);
  b.set_step(h);
  return b.build();
}

class SpatialCrankRockerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // driven by 5 N m on the crank over 1 s; reference refined until two estimates agree to 1e-12
    SpatialCrankRocker r = spatial_crank_rocker();
    r.torque = 5.0;
    double prev = NAN;
    for (long n = 1 << 12; n < (1L << 24); n *= 2) {
      const double t = r.solve(kSpatialT0, kSpatialW0, 1.0, n)[0];
      if (std::abs(t - prev) < 1e-12) {
        reference_ = t;
        break;
      }
      prev = t;
    }
  }
  static double reference_;
};
double SpatialCrankRockerTest::reference_ = NAN;

TEST_F(SpatialCrankRockerTest, TheReferenceConservesEnergyAndMatchesTheModelsEnergy) {
  const SpatialCrankRocker r = spatial_crank_rocker();
  const auto y = r.solve(kSpatialT0, kSpatialW0, 10.0, 1 << 16);
  const double E0 = r.energy(kSpatialT0, kSpatialW0);
  EXPECT_LT(std::abs(r.energy(y[0], y[1]) - E0), 1e-9 * E0);
  // the same initial state seen by the solver's own energy function (positions and rates)
  examples::Simulation sim(spatial_model(r, Integrator::kTrapezoidal, LoopMethod::kAli3p, 1.3e-3));
  EXPECT_NEAR(sim.energy(), E0, 1e-9 * E0);
}

TEST_F(SpatialCrankRockerTest, EveryPairAtItsOrder) {
  ASSERT_TRUE(std::isfinite(reference_));
  SpatialCrankRocker r = spatial_crank_rocker();
  r.torque = 5.0;
  struct Case {
    Pair pair;
    double h0;
    int sizes;
  } cases[] = {{{Integrator::kRk4, LoopMethod::kLagrange}, 5e-2, 6},
               {{Integrator::kRk4, LoopMethod::kPenalty}, 0.1, 5},
               {{Integrator::kTrapezoidal, LoopMethod::kAli3p}, 2e-3, 8},
               {{Integrator::kTrapezoidal, LoopMethod::kLagrange}, 2e-3, 8},
               {{Integrator::kTrapezoidal, LoopMethod::kPenalty}, 2e-3, 6}};
  auto deviation = [&](const Case& c, double h, double w0) -> double {
    examples::Simulation sim(spatial_model(r, c.pair.integrator, c.pair.loop, h, w0));
    const long n = std::lround(1.0 / h);
    for (long i = 0; i < n; ++i) {
      const Status st = sim.step();
      if (!st.ok()) {
        ADD_FAILURE() << label(c.pair.integrator, c.pair.loop) << " h " << h << ": " << describe(sim.model(), st);
        return INFINITY;
      }
    }
    const int q = sim.model().joints[sim.model().find_joint("crank_pivot")].q_start;
    return kSpatialT0 + sim.state().q[q] - reference_;
  };
  for (const Case& c : cases) {
    std::vector<double> d;
    double noise = 0.0;  // penalty: round-off, as penalty_roundoff above
    for (int k = 0; k < c.sizes; ++k) {
      const double h = c.h0 / (1 << k);
      d.push_back(deviation(c, h, kSpatialW0));
      if (c.pair.loop == LoopMethod::kPenalty)
        noise = std::max(noise, std::abs(deviation(c, h, kSpatialW0 + 1e-13) - d.back()));
    }
    std::printf("spatial %-14s h0 %.3g:", label(c.pair.integrator, c.pair.loop), c.h0);
    for (double x : d) std::printf(" %+.3e", x);
    std::printf("\n");
    Mechanism named{"spatial", {}, 0, 0, 0, 0, 0, 0};
    if (c.pair.loop == LoopMethod::kPenalty)
      std::printf("spatial %-14s round-off (initial rate + 1e-13 rad/s): %.2e rad\n", label(c.pair.integrator, c.pair.loop), noise);
    expect_order(named, c.pair, d, c.pair.integrator == Integrator::kRk4 ? 12.0 : 3.5,
                 std::max(floor_of(c.pair), 4.0 * noise));
    if (c.pair.loop != LoopMethod::kPenalty) {
      EXPECT_LT(std::abs(d.back()), 1e-8) << label(c.pair.integrator, c.pair.loop);
    }
  }
}

// Without the torque (conservative), 10 s at the real-time step h = 1.3 ms: the trapezoidal
// rule's energy error with each closure, and at h / 2 (second order: >= 3.5x smaller, so it is
// the rule's bounded error and not a drift). Measured (E0 = 55.0 J): ALI3-P 1.28e-3 J, Lagrange
// and penalty 4.5e-3 J at 1.3 ms.
TEST_F(SpatialCrankRockerTest, TrapezoidalEnergyErrorAtTheRealTimeStep) {
  const SpatialCrankRocker r = spatial_crank_rocker();
  auto energy_error = [&](LoopMethod loop, double h) -> double {
    examples::Simulation sim(spatial_model(r, Integrator::kTrapezoidal, loop, h));
    const double E0 = sim.energy();
    double dE = 0.0;
    const long n = std::lround(10.0 / h);
    for (long i = 0; i < n; ++i) {
      const Status st = sim.step();
      if (!st.ok()) {
        ADD_FAILURE() << describe(sim.model(), st);
        return INFINITY;
      }
      dE = std::max(dE, std::abs(sim.energy() - E0));
    }
    return dE;
  };
  for (LoopMethod loop : {LoopMethod::kAli3p, LoopMethod::kLagrange, LoopMethod::kPenalty}) {
    const double e1 = energy_error(loop, 1.3e-3), e2 = energy_error(loop, 0.65e-3);
    std::printf("spatial trap+%-9s 10 s: energy error %.3e J at h 1.3e-3, %.3e J at 6.5e-4\n",
                loop == LoopMethod::kAli3p ? "ali3p" : loop == LoopMethod::kLagrange ? "lagrange" : "penalty", e1, e2);
    EXPECT_LT(e1, 1e-2);
    EXPECT_GE(e1 / e2, 3.5);
  }
}

}  // namespace
