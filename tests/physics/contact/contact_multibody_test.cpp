// Contact driven by the semi-recursive multibody solver (branch multibody, merged): one body on a
// floating joint, the ContactElement added as a force element, RK4. The same closed forms as
// contact_element_test.cpp (which integrates the body with its own small integrator): resting
// penetration m g / K on a ground slab, and stick (creep) / slide on a slope by the friction angle.
#include "physics/contact/contact_element.h"
#include "physics/contact/contact_mechanism.h"
#include "physics/multibody/mb_step.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace hudsim::physics::contact {
namespace {

constexpr double kG = 9.81;

struct MbRun {
  Vec3 p, v, w;
  Quat q;
  double t = 0.0;
  bool ok = false;
  std::string message;
};

// A box (mass m, half extents h; centre of mass at com in the author's body frame, whose origin
// is the box centre) on a floating joint, with the contact element; simulated for T seconds.
MbRun simulate(const dsl::ContactDesc& desc, std::shared_ptr<const HeightField> terrain, double m, const Vec3& h,
             const Vec3& com, const Vec3& p0, const Quat& q0, double step, double T) {
  const Mat3 I = (m / 3.0 * Vec3(h.y() * h.y() + h.z() * h.z(), h.x() * h.x() + h.z() * h.z(), h.x() * h.x() + h.y() * h.y())).asDiagonal();
  ModelBuilder b("box");
  const int box = b.add_body("box", m, com, I);
  // M at the centre of mass: its position coordinates are the centre of mass in the world.
  ModelBuilder::Frame M;
  M.p = com;
  b.add_joint("free", JointType::kFloating, 0, {}, box, M, {p0.x(), p0.y(), p0.z(), q0.w(), q0.x(), q0.y(), q0.z()});
  b.set_gravity(Vec3(0, 0, -kG));
  b.set_integrator(Integrator::kRk4);
  b.set_step(step);
  const Model m0 = b.build();
  auto contact = std::make_shared<ContactElement>(compile_contact(desc, contact_bodies(m0)), terrain);
  b.add_element(contact);
  const Model model = b.build();
  State s = make_state(model);
  Workspace ws = make_workspace(model);
  const Status st = simulate_until(model, s, ws, T);
  MbRun r;
  r.ok = st.ok();
  if (!r.ok) r.message = describe(model, st) + " " + contact->failure();
  r.t = s.t;
  r.p = Vec3(s.q[0], s.q[1], s.q[2]);
  r.q = Quat(s.q[3], s.q[4], s.q[5], s.q[6]);
  r.v = Vec3(s.v[0], s.v[1], s.v[2]);
  r.w = Vec3(s.v[3], s.v[4], s.v[5]);
  return r;
}

dsl::ContactDesc box_desc(const Vec3& h, const dsl::ContactPairParams& k) {
  dsl::ContactDesc d;
  d.default_pair = k;
  // The box is centred on the author's origin.
  d.boxes.push_back({.body = "box", .name = "box", .half_extents = {h.x(), h.y(), h.z()}});
  return d;
}

TEST(ContactMultibody, FloatingBoxOnGroundSlabSettlesAtStaticPenetration) {
  const double m = 10.0, K = 1e5;
  const Vec3 h(0.3, 0.2, 0.1);
  dsl::ContactDesc d = box_desc(h, {.stiffness = K, .damping = 2.0 * std::sqrt(K * m), .friction = 0.5, .slip_velocity = 1e-3});
  d.boxes.push_back({.body = "ground", .name = "slab", .p_BC = {0, 0, -1}, .half_extents = {10, 10, 1}});
  // Centre of mass at the box centre: with one collision point an off-centre centre of mass
  // tilts the box until the point is under it (see the report), so the closed form is for this case.
  // h = 1e-4: explicit RK4 needs h * mu g / v_e well below 2.8 (the regularised friction acts as a
  // viscous damper of mu N / v_e); at h = 5e-4 the rocking mode goes unstable.
  const MbRun r = simulate(d, nullptr, m, h, Vec3::Zero(), Vec3(0.3, 0.0, h.z()), Quat::Identity(), 1e-4, 1.0);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_NEAR(h.z() - r.p.z(), m * kG / K, 1e-9);
  EXPECT_NEAR(r.v.norm(), 0.0, 1e-8);
}

double slope_velocity(double theta, double mu, double v_e, double T, double* accel) {
  const double m = 10.0, K = 1e6;
  const Vec3 h(0.2, 0.2, 0.1);
  dsl::ContactDesc d = box_desc(h, {.stiffness = K, .damping = 2000.0, .friction = mu, .slip_velocity = v_e});
  auto slope = std::make_shared<PlaneHeightField>(0.0, -std::tan(theta), 0.0);
  const Quat q0(Eigen::AngleAxisd(theta, Vec3::UnitY()));
  const Vec3 box_centre = h.z() * slope->normal(0, 0);
  const Vec3 com(0.05, 0.0, 0.0);  // off the box centre, to check the frame bookkeeping
  const Vec3 p0 = box_centre + q0 * com;
  const Vec3 down(std::cos(theta), 0.0, -std::sin(theta));
  const MbRun a = simulate(d, slope, m, h, com, p0, q0, 1e-4, 0.5 * T);
  const MbRun b = simulate(d, slope, m, h, com, p0, q0, 1e-4, T);
  EXPECT_TRUE(a.ok && b.ok) << a.message << b.message;
  *accel = (b.v.dot(down) - a.v.dot(down)) / (b.t - a.t);
  return b.v.dot(down);
}

TEST(ContactMultibody, FloatingBoxOnSlopeSticksBelowAndSlidesAboveTheFrictionAngle) {
  const double mu = 0.5, v_e = 1e-3;
  double a_stick = 0.0, a_slide = 0.0;
  const double th_stick = 20.0 * std::numbers::pi / 180.0, th_slide = 35.0 * std::numbers::pi / 180.0;
  const double v_stick = slope_velocity(th_stick, mu, v_e, 0.6, &a_stick);
  const double v_slide = slope_velocity(th_slide, mu, v_e, 0.6, &a_slide);
  const double s = std::tan(th_stick) / mu, creep = v_e * s / std::sqrt(1.0 - s * s);
  EXPECT_NEAR(v_stick, creep, 0.03 * creep);
  EXPECT_LT(std::abs(a_stick), 1e-3);
  const double a = kG * (std::sin(th_slide) - mu * std::cos(th_slide));
  EXPECT_NEAR(a_slide, a, 0.005 * a);
  EXPECT_NEAR(v_slide, a * 0.6, 0.02 * a * 0.6);
}

}  // namespace
}  // namespace hudsim::physics::contact
