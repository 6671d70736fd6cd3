// Validation of the multibody solver against closed forms, conservation laws and the IFToMM
// multibody benchmark problems (N-four-bar A03, Bricard A04, flyball governor). Tolerances are
// stated with each check.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "physics/multibody/joint_common.h"
#include "physics/physics.h"
#include "tests/physics/multibody/mb_test_models.h"

namespace hudsim::physics {
namespace {
using testing::add_rssr;
using testing::angular_momentum;
using testing::cut_at;
using testing::joint_at;
using testing::rod;
constexpr double kPi = 3.14159265358979323846;

// Complete elliptic integral of the first kind K(k) by the arithmetic-geometric mean.
double elliptic_K(double k) {
  double a = 1.0, b = std::sqrt(1.0 - k * k);
  for (int i = 0; i < 30; ++i) {
    const double an = 0.5 * (a + b);
    b = std::sqrt(a * b);
    a = an;
  }
  return kPi / (2.0 * a);
}

// Times at which v[idx] crosses zero from + to - (linear interpolation between steps).
std::vector<double> falling_zero_crossings(examples::Simulation& sim, int idx, double duration) {
  std::vector<double> t;
  double prev = sim.state().v[idx], tp = sim.state().t;
  while (sim.state().t < duration) {
    EXPECT_TRUE(sim.step().ok());
    const double cur = sim.state().v[idx], tc = sim.state().t;
    if (prev > 0 && cur <= 0) t.push_back(tp + (tc - tp) * prev / (prev - cur));
    prev = cur;
    tp = tc;
  }
  return t;
}

// Compound pendulum released at rest from 120 degrees: T = 4 sqrt(I_O / (m g d)) K(sin(theta0 / 2)).
TEST(Validation, PendulumLargeAnglePeriodMatchesEllipticIntegral) {
  const double m = 1.0, d = 1.0, IG = 0.01, g = 9.81, theta0 = 120.0 * kPi / 180.0;
  for (Integrator integ : {Integrator::kRk4, Integrator::kTrapezoidal}) {
    ModelBuilder b("pendulum");
    Mat3 I = IG * Mat3::Identity();
    const int bob = b.add_body("bob", m, Vec3(d, 0, 0), I);
    // angle from the downward vertical: F rotated so that q = 0 hangs along -y
    ModelBuilder::Frame F{Vec3::Zero(), joint::rot_z(-kPi / 2)};
    b.add_joint("pivot", JointType::kRevolute, 0, F, bob, ModelBuilder::Frame{}, {theta0});
    b.set_gravity(Vec3(0, -g, 0));
    b.set_integrator(integ);
    examples::Simulation sim(b.build());
    const auto t = falling_zero_crossings(sim, 0, 12.0);
    ASSERT_GE(t.size(), 2u);
    const double T = t.back() - t[t.size() - 2];
    const double T_ref = 4.0 * std::sqrt((IG + m * d * d) / (m * g * d)) * elliptic_K(std::sin(theta0 / 2));
    // RK4: 1e-7 relative; trapezoidal (second order, period error ~ (h w)^2 / 12): 1e-5
    EXPECT_NEAR(T / T_ref, 1.0, integ == Integrator::kRk4 ? 1e-7 : 1e-5) << "T = " << T << ", T_ref = " << T_ref;
  }
}

// Mass on a prismatic joint with a spring (rest length 1 m): x(t) = 1 + 0.5 cos(sqrt(k/m) t).
TEST(Validation, SpringMassOscillatesAtItsNaturalFrequency) {
  const double k = 400.0, mass = 2.0;
  ModelBuilder b("spring_mass");
  const int blk = b.add_body("block", mass, Vec3::Zero(), 0.1 * Mat3::Identity());
  b.add_joint("slide", JointType::kPrismatic, 0, ModelBuilder::Frame{}, blk, ModelBuilder::Frame{}, {1.5});
  b.add_spring("spring", 0, Vec3::Zero(), blk, Vec3::Zero(), k, 0.0, 1.0);
  b.set_gravity(Vec3::Zero());
  examples::Simulation sim(b.build());
  const double w = std::sqrt(k / mass);
  double err = 0.0;
  for (int i = 0; i < 3000; ++i) {
    ASSERT_TRUE(sim.step().ok());
    err = std::max(err, std::abs(sim.state().q[0] - (1.0 + 0.5 * std::cos(w * sim.state().t))));
  }
  EXPECT_LT(err, 1e-7);  // RK4 at h w = 0.018: phase error ~ 1e-9 per step
  // energy of the oscillator: 1/2 k A^2
  EXPECT_NEAR(sim.energy(), 0.5 * k * 0.25, 1e-6);
}

// Double pendulum from a large-angle start: chaotic, but energy is conserved.
TEST(Validation, DoublePendulumConservesEnergy) {
  ModelBuilder b("double_pendulum");
  const int r1 = rod(b, "upper", Vec3(0, 0, 0), Vec3(1, 0, 0), 1.0);
  const int r2 = rod(b, "lower", Vec3(1, 0, 0), Vec3(2, 0, 0), 1.0);
  joint_at(b, "shoulder", JointType::kRevolute, 0, r1, Vec3(0, 0, 0), Vec3::UnitZ(), {0.5});
  joint_at(b, "elbow", JointType::kRevolute, r1, r2, Vec3(1, 0, 0), Vec3::UnitZ(), {0.3}, {2.0});
  b.set_gravity(Vec3(0, -9.81, 0));
  const Model m = b.build();
  for (Integrator integ : {Integrator::kRk4, Integrator::kTrapezoidal}) {
    Model mi = m;
    mi.integrator = integ;
    examples::Simulation sim(mi);
    const double E0 = sim.energy();
    double dE = 0.0;
    for (int i = 0; i < 7692; ++i) {  // 10 s
      ASSERT_TRUE(sim.step().ok());
      dE = std::max(dE, std::abs(sim.energy() - E0));
    }
    std::printf("double pendulum %s: dE %.3e J\n", integ == Integrator::kRk4 ? "rk4" : "trapezoidal", dE);
    // Measured over 10 s at h = 1.3 ms: RK4 8.0e-7 J; trapezoidal (second order, a bounded
    // oscillation) 7.4e-3 J. The bounds keep a margin of less than 3.
    EXPECT_LT(dE, integ == Integrator::kRk4 ? 2e-6 : 1e-2) << static_cast<int>(integ);
  }
}

// Slider-crank: x = r cos(theta) + sqrt(l^2 - r^2 sin^2 theta) at every step of a dynamic run, and
// the slider velocity from the closed-form derivative.
TEST(Validation, SliderCrankFollowsClosedFormKinematics) {
  const double r = 0.2, l = 0.6;
  for (LoopMethod loop : {LoopMethod::kPenalty, LoopMethod::kAli3p, LoopMethod::kLagrange}) {
    ModelBuilder b("slider_crank");
    const double th0 = 0.4;
    const Vec3 B(r * std::cos(th0), r * std::sin(th0), 0);
    const Vec3 C(r * std::cos(th0) + std::sqrt(l * l - r * r * std::sin(th0) * std::sin(th0)), 0, 0);
    const int crank = rod(b, "crank", Vec3::Zero(), B, 1.0);
    const int conrod = rod(b, "conrod", B, C, 1.0);
    const int slider = b.add_body("slider", 0.5, C, 0.01 * Mat3::Identity());
    joint_at(b, "crank_pivot", JointType::kRevolute, 0, crank, Vec3::Zero(), Vec3::UnitZ(), {0.0}, {10.0}, true);
    joint_at(b, "crank_pin", JointType::kRevolute, crank, conrod, B, Vec3::UnitZ());
    joint_at(b, "guide", JointType::kPrismatic, 0, slider, C, Vec3::UnitX());
    cut_at(b, "wrist_pin", JointType::kRevolute, conrod, slider, C, Vec3::UnitZ());
    b.set_gravity(Vec3(0, -9.81, 0));
    b.set_integrator(loop == LoopMethod::kAli3p ? Integrator::kTrapezoidal : Integrator::kRk4);
    b.set_loop(loop);
    examples::Simulation sim(b.build());
    double ex = 0.0, ev = 0.0;
    for (int i = 0; i < 2000; ++i) {
      ASSERT_TRUE(sim.step().ok());
      const State& s = sim.state();
      const double th = th0 + s.q[0], w = s.v[0];
      const double sq = std::sqrt(l * l - r * r * std::sin(th) * std::sin(th));
      const double x = r * std::cos(th) + sq;
      const double xd = -r * std::sin(th) * w - r * r * std::sin(th) * std::cos(th) * w / sq;
      ex = std::max(ex, std::abs(C.x() + s.q[2] - x));
      ev = std::max(ev, std::abs(s.v[2] - xd));
    }
    EXPECT_LT(ex, 1e-7) << "position, loop " << static_cast<int>(loop);
    EXPECT_LT(ev, 1e-5) << "velocity, loop " << static_cast<int>(loop);
  }
}

// Torque-free asymmetric body spun near its intermediate axis: energy and angular momentum
// conserved, and the spin flips (Dzhanibekov effect). Floating and spherical joints.
TEST(Validation, TorqueFreeBodyConservesInvariantsAndFlips) {
  for (JointType t : {JointType::kFloating, JointType::kSpherical}) {
    ModelBuilder b("free_body");
    Mat3 I = Mat3::Zero();
    I.diagonal() << 1.0, 2.0, 3.0;
    const int body = b.add_body("body", 1.0, Vec3::Zero(), I);
    std::vector<double> v0 = t == JointType::kFloating ? std::vector<double>{0.1, 0, 0, 0.01, 2.0, 0.01}
                                                       : std::vector<double>{0.01, 2.0, 0.01};
    b.add_joint("free", t, 0, ModelBuilder::Frame{}, body, ModelBuilder::Frame{}, {}, v0);
    b.set_gravity(Vec3::Zero());
    examples::Simulation sim(b.build());
    const double E0 = sim.energy();
    const Vec3 L0 = angular_momentum(sim.model(), sim.state(), sim.workspace());
    double wy_min = 1e9, dE = 0, dL = 0, dn = 0;
    for (int i = 0; i < 15385; ++i) {  // 20 s
      ASSERT_TRUE(sim.step().ok());
      auto& ws = sim.workspace();
      const State& s = sim.state();
      fwd_position_base_to_tip(sim.model(), s.q.data(), ws);
      fwd_velocity_base_to_tip(sim.model(), s.v.data(), ws);
      const Vec3 w_B = ws.body[1].R_WB.transpose() * ws.body[1].w_WB;
      wy_min = std::min(wy_min, w_B.y());
      if (i % 50 == 0) {
        dE = std::max(dE, std::abs(sim.energy() - E0));
        dL = std::max(dL, (angular_momentum(sim.model(), s, ws) - L0).norm());
      }
      const int e = t == JointType::kFloating ? 3 : 0;
      dn = std::max(dn, std::abs(std::hypot(std::hypot(s.q[e], s.q[e + 1]), std::hypot(s.q[e + 2], s.q[e + 3])) - 1.0));
    }
    EXPECT_LT(dE / E0, 1e-8);
    EXPECT_LT(dL / L0.norm(), 1e-8);
    EXPECT_LT(wy_min, -1.9);  // the spin about the intermediate axis has reversed
    EXPECT_LT(dn, 1e-14);     // Euler parameters stay normalised
  }
}

// Spatial RSSR four-bar: crank about z, rocker about x, coupler with spherical ends (the idle spin
// of the coupler about its axis is the second DOF). DOF from the rank of Phi_z; energy conserved.
TEST(Validation, SpatialFourBarHasTwoDofAndConservesEnergy) {
  ModelBuilder b("rssr");
  add_rssr(b);
  examples::Simulation sim(b.build());
  EXPECT_EQ(degrees_of_freedom(sim.model(), sim.state(), sim.workspace()), 2);
  const double E0 = sim.energy();
  double dE = 0.0, err = 0.0;
  for (int i = 0; i < 3846; ++i) {  // 5 s
    ASSERT_TRUE(sim.step().ok());
    if (i % 10 == 0) {
      dE = std::max(dE, std::abs(sim.energy() - E0));
      err = std::max(err, sim.closure_error());
    }
  }
  EXPECT_LT(dE, 1e-4);
  EXPECT_LT(err, 1e-7);
}

// IFToMM A03, N-four-bar (N = 10): 11 vertical 1 m rockers pinned at x = 0..10, tips joined by
// 10 couplers, all 1 kg; rockers start vertical at 1 rad/s. The loops stay parallelograms, so the
// motion is the 1-DOF  (11/3 + 10) thetaddot = -15.5 g cos(theta)  (theta of every rocker from x).
// It passes the singular positions (all links on the ground line) twice per turn.
TEST(Validation, NFourBarPassesSingularPositionsLikeItsOneDofReference) {
  // Near the singular positions 10 singular values of Phi_z drop to ~1e-3: ALI3-P's multiplier
  // iteration then stalls unless its penalty is raised within the step (see the trapezoidal
  // integrator); the penalty method loses closure along those directions and must restore it
  // within the few ms the crossing lasts.
  const int N = 10;
  for (LoopMethod loop : {LoopMethod::kPenalty, LoopMethod::kAli3p, LoopMethod::kLagrange}) {
    ModelBuilder b("n_four_bar");
    std::vector<int> rockers;
    for (int i = 0; i <= N; ++i) rockers.push_back(rod(b, "rocker" + std::to_string(i), Vec3(i, 0, 0), Vec3(i, 1, 0), 1.0));
    for (int i = 0; i <= N; ++i)
      joint_at(b, "pivot" + std::to_string(i), JointType::kRevolute, 0, rockers[i], Vec3(i, 0, 0), Vec3::UnitZ(), {},
               {1.0});
    for (int i = 0; i < N; ++i) {
      const int c = rod(b, "coupler" + std::to_string(i), Vec3(i, 1, 0), Vec3(i + 1, 1, 0), 1.0);
      joint_at(b, "pin" + std::to_string(i), JointType::kRevolute, rockers[i], c, Vec3(i, 1, 0), Vec3::UnitZ(), {},
               {-1.0});
      cut_at(b, "close" + std::to_string(i), JointType::kRevolute, c, rockers[i + 1], Vec3(i + 1, 1, 0), Vec3::UnitZ());
    }
    b.set_gravity(Vec3(0, -9.81, 0));
    b.set_integrator(loop == LoopMethod::kAli3p ? Integrator::kTrapezoidal : Integrator::kRk4);
    // Penalty (default alpha, 3e8 m_loop) and Lagrange multipliers: Baumgarte omega = 500 rad/s
    // (omega h = 0.65). With the default 10 rad/s (time constant 0.1 s) the closure error of the
    // first crossing (1e-5) is still there at the next one, where the run diverges.
    if (loop != LoopMethod::kAli3p) b.set_loop(loop, 0.0, 1.0, 500.0);
    else b.set_loop(loop);
    examples::Simulation sim(b.build());
    // reference: 1-DOF RK4 at h/20
    double th = kPi / 2, w = 1.0;
    const double h = sim.model().h / 20;
    auto f = [](double t) { return -15.5 * 9.81 * std::cos(t) / (11.0 / 3.0 + 10.0); };
    double max_err = 0.0, closure = 0.0;
    int singular_passes = 0;
    double prev_c = std::cos(th);
    for (int i = 0; i < 7692; ++i) {  // 10 s
      ASSERT_TRUE(sim.step().ok()) << describe(sim.model(), sim.step());
      for (int k = 0; k < 20; ++k) {
        const double k1t = w, k1w = f(th);
        const double k2t = w + 0.5 * h * k1w, k2w = f(th + 0.5 * h * k1t);
        const double k3t = w + 0.5 * h * k2w, k3w = f(th + 0.5 * h * k2t);
        const double k4t = w + h * k3w, k4w = f(th + h * k3t);
        th += h / 6 * (k1t + 2 * k2t + 2 * k3t + k4t);
        w += h / 6 * (k1w + 2 * k2w + 2 * k3w + k4w);
      }
      // every rocker follows theta; check the first and the last
      const State& s = sim.state();
      max_err = std::max(max_err, std::abs(std::remainder(kPi / 2 + s.q[0] - th, 2 * kPi)));
      max_err = std::max(max_err, std::abs(std::remainder(kPi / 2 + s.q[N] - th, 2 * kPi)));
      const double c = std::sin(th);  // zero when the links lie on the ground line
      if ((c > 0) != (prev_c > 0)) ++singular_passes;
      prev_c = c;
      if (i % 20 == 0) closure = std::max(closure, sim.closure_error());
    }
    EXPECT_GE(singular_passes, 4) << "the mechanism must cross its singular positions";
    EXPECT_LT(max_err, 2e-3) << "loop " << static_cast<int>(loop);  // rad over 10 s and 6 singular passes
    EXPECT_LT(closure, 1e-6) << "loop " << static_cast<int>(loop);
  }
}

// IFToMM A04, Bricard's mechanism: five 1 m, 1 kg rods (0.1 m square section) and six revolutes
// along the edges of a unit cube, consecutive axes perpendicular. Grubler gives 0 DOF; the rank of
// the constraint Jacobian gives 1. Both loop methods must run through the redundant constraints
// conserving energy.
TEST(Validation, BricardMechanismMovesWithOneDofAndConservesEnergy) {
  const Vec3 P[6] = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(1, 1, 1), Vec3(0, 1, 1), Vec3(0, 0, 1)};
  // axis at each vertex: perpendicular to both adjacent edges
  auto axis = [&](int i) { return (P[(i + 5) % 6] - P[i]).cross(P[(i + 1) % 6] - P[i]).normalized(); };
  for (LoopMethod loop : {LoopMethod::kPenalty, LoopMethod::kAli3p, LoopMethod::kLagrange}) {
    ModelBuilder b("bricard");
    int prev = 0;
    std::vector<int> rods;
    for (int i = 0; i < 5; ++i) {
      const int r = rod(b, "rod" + std::to_string(i + 1), P[i], P[i + 1], 1.0, 0.1);
      joint_at(b, "j" + std::to_string(i + 1), JointType::kRevolute, prev, r, P[i], axis(i), {}, {i == 0 ? 1.0 : 0.0});
      prev = r;
    }
    cut_at(b, "j6", JointType::kRevolute, prev, 0, P[5], axis(5));
    b.set_gravity(Vec3(0, -9.81, 0));
    b.set_integrator(loop == LoopMethod::kAli3p ? Integrator::kTrapezoidal : Integrator::kRk4);
    b.set_loop(loop);
    examples::Simulation sim(b.build());
    EXPECT_EQ(degrees_of_freedom(sim.model(), sim.state(), sim.workspace()), 1);
    EXPECT_EQ(sim.model().nv - sim.model().constraint_count(), 0) << "Grubler count";
    const double E0 = sim.energy();
    double dE = 0.0, err = 0.0, moved = 0.0;
    for (int i = 0; i < 7692; ++i) {  // 10 s
      ASSERT_TRUE(sim.step().ok()) << describe(sim.model(), sim.step());
      if (i % 10 == 0) {
        dE = std::max(dE, std::abs(sim.energy() - E0));
        err = std::max(err, sim.closure_error());
      }
      moved = std::max(moved, std::abs(sim.state().q[0]));
    }
    EXPECT_GT(moved, 0.5) << "the mechanism moves";
    std::printf("bricard loop %d: dE %.3e J closure %.3e\n", static_cast<int>(loop), dE, err);
    // Measured over 10 s at h = 1.3 ms: penalty (RK4) 9.9e-6 J, ALI3-P (trapezoidal, second
    // order) 1.2e-3 J, Lagrange (RK4) 2.5e-3 J: with the redundant rows of this mechanism the
    // regularised multiplier solve loses energy where penalty does not (open; see README).
    const double bound = loop == LoopMethod::kPenalty ? 2e-5 : loop == LoopMethod::kAli3p ? 2.5e-3 : 5e-3;
    EXPECT_LT(dE, bound) << "loop " << static_cast<int>(loop);
    EXPECT_LT(err, 1e-6) << "loop " << static_cast<int>(loop);
  }
}

// Flyball governor with a stiff sleeve spring (k = 1e5 N/m): shaft about y, two arms with balls,
// two links to a sleeve sliding on the shaft. Gravity is along the shaft and the ground revolute
// exerts no torque about it, so the angular momentum about y is conserved; energy too.
TEST(Validation, StiffFlyballGovernorConservesAxialAngularMomentum) {
  for (LoopMethod loop : {LoopMethod::kPenalty, LoopMethod::kAli3p, LoopMethod::kLagrange}) {
    ModelBuilder b("flyball");
    const double a = 0.3 * std::sqrt(0.5);  // arms at 45 degrees
    const int shaft = rod(b, "shaft", Vec3(0, 0, 0), Vec3(0, 1, 0), 2.0, 0.05);
    joint_at(b, "spin", JointType::kRevolute, 0, shaft, Vec3::Zero(), Vec3::UnitY(), {}, {6.0});
    const Vec3 top(0, 1, 0);
    const int sleeve = b.add_body("sleeve", 0.5, Vec3(0, 1 - 2 * a, 0), 0.002 * Mat3::Identity());
    joint_at(b, "sleeve_slide", JointType::kPrismatic, shaft, sleeve, Vec3(0, 1 - 2 * a, 0), Vec3::UnitY());
    for (int side : {1, -1}) {
      const std::string n = side > 0 ? "right" : "left";
      const Vec3 tip = top + Vec3(side * 2 * a, -2 * a, 0);   // arm 0.6 m at 45 degrees
      const Vec3 mid = top + Vec3(side * a, -a, 0);
      const int arm = rod(b, n + "_arm", top, tip, 1.0, 0.02);
      joint_at(b, n + "_arm_pin", JointType::kRevolute, shaft, arm, top, Vec3::UnitZ());
      const Vec3 s_pt(0, 1 - 2 * a, 0);
      const int link = rod(b, n + "_link", mid, s_pt, 0.2, 0.01);
      joint_at(b, n + "_link_pin", JointType::kRevolute, arm, link, mid, Vec3::UnitZ());
      cut_at(b, n + "_sleeve_pin", JointType::kRevolute, link, sleeve, s_pt, Vec3::UnitZ());
    }
    b.add_spring("sleeve_spring", shaft, Vec3(0, 0.2, 0), sleeve, Vec3(0, 1 - 2 * a, 0), 1e5, 0.0, 1 - 2 * a - 0.2);
    b.set_gravity(Vec3(0, -9.81, 0));
    b.set_integrator(loop == LoopMethod::kAli3p ? Integrator::kTrapezoidal : Integrator::kRk4);
    b.set_loop(loop);
    examples::Simulation sim(b.build());
    const double E0 = sim.energy();
    const double L0 = angular_momentum(sim.model(), sim.state(), sim.workspace()).y();
    double dE = 0.0, dL = 0.0, err = 0.0, travel = 0.0;
    for (int i = 0; i < 3846; ++i) {  // 5 s
      ASSERT_TRUE(sim.step().ok()) << describe(sim.model(), sim.step());
      if (i % 10 == 0) {
        dE = std::max(dE, std::abs(sim.energy() - E0));
        dL = std::max(dL, std::abs(angular_momentum(sim.model(), sim.state(), sim.workspace()).y() - L0));
        err = std::max(err, sim.closure_error());
      }
      travel = std::max(travel, std::abs(sim.state().q[sim.model().joints[sim.model().find_joint("sleeve_slide")].q_start]));
    }
    EXPECT_GT(travel, 1e-5) << "the balls fly out and push the sleeve";
    EXPECT_LT(dL / std::abs(L0), 1e-6) << "loop " << static_cast<int>(loop);
    EXPECT_LT(dE / E0, 1e-3) << "loop " << static_cast<int>(loop);
    EXPECT_LT(err, 1e-6) << "loop " << static_cast<int>(loop);
  }
}

}  // namespace
}  // namespace hudsim::physics
