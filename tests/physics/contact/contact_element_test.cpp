// The contact force element: Eqs 17-19 checked on single evaluations (never pulling, friction),
// the filter, blow-up reports; and dynamics against closed forms: a box resting on the ground
// settles at m g / K, on a slope it creeps or slides according to the friction angle.
//
// These dynamics tests integrate one free rigid body with a small semi-implicit Euler integrator
// below (Newton-Euler in the world frame, quaternion attitude), driven through the ForceElement
// interface as the solver drives it (BodyKinematics in, Loads out). They were written before the
// multibody solver had a floating joint; contact_multibody_test.cpp repeats the rest and slope
// cases through the solver (merged branch multibody), so the two integrations cross-check.
#include "physics/contact/contact_element.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <numbers>

namespace hudsim::physics::contact {
namespace {

constexpr double kG = 9.81;

ContactBodies one_body() {
  ContactBodies b;
  b.names = {"ground", "box"};
  return b;
}

// One free rigid body (a box of mass m and half extents h) under gravity and the contact element.
struct FreeBody {
  double m;
  Vec3 I_B;  // principal inertia, body frame
  Vec3 p = Vec3::Zero(), v = Vec3::Zero(), w = Vec3::Zero();
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();

  FreeBody(double mass, const Vec3& h) : m(mass) {
    I_B = mass / 3.0 * Vec3(h.y() * h.y() + h.z() * h.z(), h.x() * h.x() + h.z() * h.z(), h.x() * h.x() + h.y() * h.y());
  }
  BodyKinematics kinematics() const {
    BodyKinematics k;
    k.p_WBcm = p;
    k.R_WB = q.toRotationMatrix();
    k.w_WB = w;
    k.v_WO = v - w.cross(p);  // velocity of the body point at the world origin
    return k;
  }
};

struct Rig {
  ContactElement element;
  FreeBody body;
  std::vector<BodyKinematics> kin{2};
  Loads loads;

  Rig(ContactModel model, std::shared_ptr<const HeightField> terrain, FreeBody b)
      : element(std::move(model), std::move(terrain)), body(b) {
    loads.resize(2, 0);
  }
  void step(double h, double t) {
    kin[1] = body.kinematics();
    ElementContext ctx;
    ctx.t = t;
    ctx.bodies = kin;
    loads.clear();
    element.evaluate(ctx, {}, {}, loads);
    const Vec6& wr = loads.wrenches()[1];
    const Vec3 f = wr.head<3>() + body.m * Vec3(0, 0, -kG);
    const Vec3 n_cm = wr.tail<3>() - body.p.cross(wr.head<3>());
    const Mat3 R = body.q.toRotationMatrix();
    const Mat3 I_W = R * body.I_B.asDiagonal() * R.transpose();
    body.v += h * f / body.m;
    body.w += h * I_W.inverse() * (n_cm - body.w.cross(I_W * body.w));
    body.p += h * body.v;
    const Eigen::Quaterniond dq(0.0, body.w.x(), body.w.y(), body.w.z());
    body.q.coeffs() += 0.5 * h * (dq * body.q).coeffs();
    body.q.normalize();
  }
};

dsl::ContactDesc box_desc(const Vec3& h, const dsl::ContactPairParams& k) {
  dsl::ContactDesc d;
  d.default_pair = k;
  d.boxes.push_back({.body = "box", .name = "box", .half_extents = {h.x(), h.y(), h.z()}});
  return d;
}

TEST(ContactElement, BoxOnGroundBoxSettlesAtStaticPenetration) {
  const double m = 10.0, K = 1e5;
  const Vec3 h(0.3, 0.2, 0.1);
  dsl::ContactDesc d = box_desc(h, {.stiffness = K, .damping = 2.0 * std::sqrt(K * m), .friction = 0.5, .slip_velocity = 1e-3});
  // Static world: a ground slab with its top face at z = 0.
  d.boxes.push_back({.body = "ground", .name = "slab", .p_BC = {0, 0, -1}, .half_extents = {10, 10, 1}});
  FreeBody b(m, h);
  b.p = Vec3(0.5, -0.2, h.z());  // touching, at rest
  Rig rig(compile_contact(d, one_body()), nullptr, b);
  const double dt = 1e-4;
  for (int i = 0; i < 10000; ++i) rig.step(dt, i * dt);
  const double penetration = h.z() - rig.body.p.z();
  // m g / K = 9.81e-4 m; after 1 s (ten periods, critically damped) within 1e-9 m.
  EXPECT_NEAR(penetration, m * kG / K, 1e-9);
  EXPECT_NEAR(rig.body.v.norm(), 0.0, 1e-8);
  EXPECT_LT(Eigen::AngleAxisd(rig.body.q).angle(), 1e-9);
  EXPECT_EQ(rig.element.stats().box_contacts, 1);
  EXPECT_NEAR(rig.element.stored_energy({}, {}), 0.5 * K * penetration * penetration, 1e-12);
}

TEST(ContactElement, BoxOnFlatHeightFieldRestsOnFourCorners) {
  const double m = 10.0, K = 1e5;
  const Vec3 h(0.3, 0.2, 0.1);
  dsl::ContactDesc d = box_desc(h, {.stiffness = K, .damping = std::sqrt(K * m), .friction = 0.5, .slip_velocity = 1e-3});
  FreeBody b(m, h);
  b.p = Vec3(0.0, 0.0, 0.2 + h.z());
  Rig rig(compile_contact(d, one_body()), std::make_shared<PlaneHeightField>(0.2), b);
  const double dt = 1e-4;
  for (int i = 0; i < 10000; ++i) rig.step(dt, i * dt);
  // K per corner, four corners carry m g.
  EXPECT_NEAR(0.2 + h.z() - rig.body.p.z(), m * kG / (4.0 * K), 1e-9);
  EXPECT_EQ(rig.element.stats().terrain_contacts, 4);
}

struct SlopeResult {
  double v_end = 0.0;   // velocity down the slope at the end, m/s
  double a_late = 0.0;  // mean acceleration down the slope over the second half, m/s^2
  double v_late = 0.0;  // mean velocity down the slope over the last third, m/s
  FreeBody body{1.0, Vec3::Ones()};
};

SlopeResult run_slope(double theta, double mu, double v_e, double T = 0.6) {
  const double m = 10.0, K = 1e6;
  const Vec3 h(0.2, 0.2, 0.1);
  dsl::ContactDesc d = box_desc(h, {.stiffness = K, .damping = 2000.0, .friction = mu, .slip_velocity = v_e});
  // Plane z = -tan(theta) x: downhill is +x.
  auto slope = std::make_shared<PlaneHeightField>(0.0, -std::tan(theta), 0.0);
  FreeBody b(m, h);
  b.q = Eigen::AngleAxisd(theta, Vec3::UnitY());  // bottom face parallel to the slope
  const Vec3 n = slope->normal(0, 0);
  b.p = h.z() * n;  // resting, touching
  Rig rig(compile_contact(d, one_body()), slope, b);
  const Vec3 down = Vec3(std::cos(theta), 0.0, -std::sin(theta));
  const double dt = 5e-5;
  const int steps = static_cast<int>(std::lround(T / dt));
  double v_half = 0.0, x_third = 0.0;
  for (int i = 0; i < steps; ++i) {
    if (i == steps / 2) v_half = rig.body.v.dot(down);
    if (i == 2 * steps / 3) x_third = rig.body.p.dot(down);
    rig.step(dt, i * dt);
  }
  SlopeResult r;
  r.v_end = rig.body.v.dot(down);
  r.a_late = (r.v_end - v_half) / (T - (steps / 2) * dt);
  r.v_late = (rig.body.p.dot(down) - x_third) / (T - (2 * steps / 3) * dt);
  r.body = rig.body;
  return r;
}

TEST(ContactElement, BoxOnSlopeBelowFrictionAngleSticks) {
  const double mu = 0.5, v_e = 1e-3, theta = 20.0 * std::numbers::pi / 180.0;  // friction angle 26.6 deg
  const SlopeResult r = run_slope(theta, mu, v_e);
  // Regularised Coulomb sticks up to a creep where mu N v / sqrt(v^2 + v_e^2) = m g sin(theta):
  // v = v_e s / sqrt(1 - s^2), s = tan(theta) / mu.
  const double s = std::tan(theta) / mu, creep = v_e * s / std::sqrt(1.0 - s * s);
  EXPECT_NEAR(r.v_late, creep, 0.03 * creep);
  EXPECT_LT(r.v_end, 2.0 * v_e);
  EXPECT_LT(std::abs(r.a_late), 1e-3);
}

TEST(ContactElement, BoxOnSlopeAboveFrictionAngleSlides) {
  const double mu = 0.5, v_e = 1e-3, theta = 35.0 * std::numbers::pi / 180.0;
  const SlopeResult r = run_slope(theta, mu, v_e);
  const double a = kG * (std::sin(theta) - mu * std::cos(theta));  // 1.609 m/s^2
  EXPECT_NEAR(r.a_late, a, 0.005 * a);
  EXPECT_NEAR(r.v_end, a * 0.6, 0.02 * a * 0.6);
  // It slides without tumbling.
  EXPECT_LT(r.body.w.norm(), 1e-3);
}

TEST(ContactElement, FrictionAngleIsTheBoundary) {
  const double mu = 0.5, v_e = 1e-3, phi = std::atan(mu);
  const SlopeResult below = run_slope(phi - 2.0 * std::numbers::pi / 180.0, mu, v_e, 0.3);
  const SlopeResult above = run_slope(phi + 2.0 * std::numbers::pi / 180.0, mu, v_e, 0.3);
  EXPECT_LT(below.v_end, 10.0 * v_e);  // creeping
  EXPECT_GT(above.a_late, 0.1);        // accelerating
}

TEST(ContactElement, RunsAreBitIdentical) {
  const SlopeResult a = run_slope(0.5, 0.4, 1e-3, 0.05), b = run_slope(0.5, 0.4, 1e-3, 0.05);
  EXPECT_EQ(std::memcmp(a.body.p.data(), b.body.p.data(), sizeof(double) * 3), 0);
  EXPECT_EQ(std::memcmp(a.body.v.data(), b.body.v.data(), sizeof(double) * 3), 0);
  EXPECT_EQ(std::memcmp(a.body.q.coeffs().data(), b.body.q.coeffs().data(), sizeof(double) * 4), 0);
}

// Single evaluation on a penetrating box: the force is K d + C ddot along n, never pulling.
struct Probe {
  ContactElement element;
  std::vector<BodyKinematics> kin{2};
  Loads loads;
  explicit Probe(const dsl::ContactPairParams& k)
      : element(compile_contact(box_desc(Vec3(0.5, 0.5, 0.5), k), one_body()), std::make_shared<PlaneHeightField>(0.0)) {
    loads.resize(2, 0);
  }
  Vec6 evaluate(const Vec3& p, const Vec3& v) {
    kin[1].p_WBcm = p;
    kin[1].v_WO = v;  // no rotation: every point moves with v
    ElementContext ctx;
    ctx.bodies = kin;
    loads.clear();
    element.evaluate(ctx, {}, {}, loads);
    return loads.wrenches()[1];
  }
};

TEST(ContactElement, NormalForceIsKdPlusCddotAndNeverPulls) {
  const double K = 1e5, C = 1e4, d = 1e-3;
  Probe probe({.stiffness = K, .damping = C, .friction = 0.0, .slip_velocity = 1e-3});
  // Sinking at 0.01 m/s: each of 4 corners pushes K d + C 0.01 = 200 N.
  Vec6 w = probe.evaluate(Vec3(0, 0, 0.5 - d), Vec3(0, 0, -0.01));
  EXPECT_NEAR(w[2], 4.0 * (K * d + C * 0.01), 1e-9);
  EXPECT_NEAR(w.head<2>().norm(), 0.0, 1e-12);
  // The moment about the world origin is sum p x f; symmetric corners: the x and y moments cancel.
  EXPECT_NEAR(w.tail<3>().norm(), 0.0, 1e-9);
  // Rising at 1 m/s: K d - C v = 100 - 10000 < 0: no force at all.
  w = probe.evaluate(Vec3(0, 0, 0.5 - d), Vec3(0, 0, 1.0));
  EXPECT_EQ(w.norm(), 0.0);
  // Above the ground: nothing.
  w = probe.evaluate(Vec3(0, 0, 0.5 + 1e-6), Vec3::Zero());
  EXPECT_EQ(w.norm(), 0.0);
}

TEST(ContactElement, FrictionIsRegularisedCoulomb) {
  const double K = 1e5, mu = 0.6, v_e = 1e-2, d = 1e-3;
  Probe probe({.stiffness = K, .damping = 0.0, .friction = mu, .slip_velocity = v_e});
  for (double v : {1e-3, 1e-2, 1.0}) {
    const Vec6 w = probe.evaluate(Vec3(2, 1, 0.5 - d), Vec3(v, 0, 0));
    const double N = 4.0 * K * d;
    EXPECT_NEAR(w[2], N, 1e-9);
    EXPECT_NEAR(w[0], -mu * N * v / std::sqrt(v * v + v_e * v_e), 1e-9) << "v = " << v;
    EXPECT_NEAR(w[1], 0.0, 1e-12);
  }
}

TEST(ContactElement, JoinedBodiesAreFilteredOut) {
  ContactBodies bodies;
  bodies.names = {"ground", "arm", "bucket"};
  bodies.joined = {{BodyIndex{1}, BodyIndex{2}}};
  dsl::ContactDesc d;
  d.boxes.push_back({.body = "arm", .name = "arm box"});
  d.boxes.push_back({.body = "bucket", .name = "bucket box"});
  std::vector<BodyKinematics> kin(3);
  kin[2].p_WBcm = Vec3(0.9, 0, 0);  // overlapping by 0.1
  ElementContext ctx;
  ctx.bodies = kin;
  for (bool joined_collide : {false, true}) {
    d.collide_joined_bodies = joined_collide;
    ContactElement e(compile_contact(d, bodies), nullptr);
    Loads loads;
    loads.resize(3, 0);
    e.evaluate(ctx, {}, {}, loads);
    EXPECT_EQ(e.stats().candidate_pairs, 1);
    EXPECT_EQ(e.stats().box_contacts, joined_collide ? 1 : 0);
    EXPECT_NEAR(loads.wrenches()[2][0], joined_collide ? d.default_pair.stiffness * 0.1 : 0.0, 1e-6);
    EXPECT_NEAR(loads.wrenches()[1][0] + loads.wrenches()[2][0], 0.0, 1e-9);  // action = reaction
  }
}

TEST(ContactElement, NonFiniteBodyIsReportedByName) {
  ContactElement e(compile_contact(box_desc(Vec3::Constant(0.5), {}), one_body()), nullptr);
  std::vector<BodyKinematics> kin(2);
  kin[1].p_WBcm = Vec3(0, std::nan(""), 0);
  ElementContext ctx;
  ctx.t = 1.5;
  ctx.bodies = kin;
  Loads loads;
  loads.resize(2, 0);
  EXPECT_EQ(e.failure(), "");
  e.evaluate(ctx, {}, {}, loads);  // never throws inside the step
  EXPECT_EQ(e.stats().bad_body, 1);
  EXPECT_EQ(e.failure(), "contact: body 'box' has a non-finite position, rotation or velocity at t = 1.500000 s");
  EXPECT_TRUE(loads.wrenches()[1].allFinite());
  EXPECT_EQ(loads.wrenches()[1].norm(), 0.0);
  kin[1].p_WBcm = Vec3(0, 0, 0.4);  // recovers at the next evaluation
  e.evaluate(ctx, {}, {}, loads);
  EXPECT_EQ(e.failure(), "");
}

}  // namespace
}  // namespace hudsim::physics::contact
