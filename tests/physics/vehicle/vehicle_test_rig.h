// Test support: a minimal rigid-body integrator that drives force elements through the same
// ForceElement interface the multibody solver uses (begin_step, evaluate per stage, end_step).
// Free bodies only (6 DOF each, optionally with rotation locked); good enough for the vehicle's
// validation cases. Also the reference tractor description (shared/reference/tractor.md).
#pragma once

#include <Eigen/Geometry>
#include <functional>
#include <vector>

#include "dsl/desc_vehicle.h"
#include "physics/physics_element.h"

namespace hudsim::physics::vehicle::test {

struct RigidBody {
  double mass = 1.0;
  Mat3 inertia_B = Mat3::Identity();  // about the centre of mass, body frame
  Vec3 p_W = Vec3::Zero();
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();
  Vec3 v_W = Vec3::Zero();
  Vec3 w_W = Vec3::Zero();
  bool lock_rotation = false;
};

enum class Integrator { symplectic_euler, rk4 };

class Rig {
 public:
  Vec3 gravity{0, 0, -9.81};
  std::vector<RigidBody> bodies;  // bodies[0] is ground (ignored)
  ActuatorInputs inputs;
  Coupling coupling;
  double t = 0.0;
  double pump_torque = 0.0;  // a consumer's load: added to coupling.engine_load_torque in every coupling pass
  Integrator integrator = Integrator::rk4;

  Rig() { bodies.emplace_back(); }
  BodyIndex add(const RigidBody& b) {
    bodies.push_back(b);
    return BodyIndex{static_cast<std::int32_t>(bodies.size() - 1)};
  }
  void attach(ForceElement* e) {
    element = e;
    x.assign(e->state_count(), 0.0);
    e->initial_state(x);
    kin.resize(bodies.size());
    loads.resize(bodies.size(), 0);
  }

  void step(double h) {
    fill_kinematics(bodies);
    ElementContext ctx = context();
    couple(ctx, x);  // as the solver: the coupling of the start state before begin_step
    element->begin_step(ctx, h, x);
    if (integrator == Integrator::symplectic_euler) {
      std::vector<Deriv> d(1);
      derivative(bodies, x, d[0], ctx);
      for (std::size_t i = 1; i < bodies.size(); ++i) {
        RigidBody& b = bodies[i];
        b.v_W += h * d[0].a[i];
        b.w_W += h * d[0].alpha[i];
        b.p_W += h * b.v_W;
        integrate_rotation(b, h);
      }
      for (std::size_t k = 0; k < x.size(); ++k) x[k] += h * d[0].xdot[k];
    } else {
      const std::vector<RigidBody> b0 = bodies;
      const std::vector<double> x0 = x;
      Deriv k1, k2, k3, k4;
      derivative(b0, x0, k1, ctx);
      auto stage = [&](const Deriv& k, double c, std::vector<RigidBody>& bs, std::vector<double>& xs) {
        bs = b0;
        xs = x0;
        for (std::size_t i = 1; i < bs.size(); ++i) {
          bs[i].p_W = b0[i].p_W + c * h * k.v[i];
          bs[i].v_W = b0[i].v_W + c * h * k.a[i];
          bs[i].w_W = b0[i].w_W + c * h * k.alpha[i];
          bs[i].q_WB = b0[i].q_WB;
          rotate(bs[i], k.w[i], c * h);
        }
        for (std::size_t j = 0; j < xs.size(); ++j) xs[j] = x0[j] + c * h * k.xdot[j];
      };
      std::vector<RigidBody> bs;
      std::vector<double> xs;
      stage(k1, 0.5, bs, xs);
      derivative(bs, xs, k2, ctx);
      stage(k2, 0.5, bs, xs);
      derivative(bs, xs, k3, ctx);
      stage(k3, 1.0, bs, xs);
      derivative(bs, xs, k4, ctx);
      for (std::size_t i = 1; i < bodies.size(); ++i) {
        RigidBody& b = bodies[i];
        b.p_W = b0[i].p_W + h / 6 * (k1.v[i] + 2 * k2.v[i] + 2 * k3.v[i] + k4.v[i]);
        b.v_W = b0[i].v_W + h / 6 * (k1.a[i] + 2 * k2.a[i] + 2 * k3.a[i] + k4.a[i]);
        b.w_W = b0[i].w_W + h / 6 * (k1.alpha[i] + 2 * k2.alpha[i] + 2 * k3.alpha[i] + k4.alpha[i]);
        b.q_WB = b0[i].q_WB;
        rotate(b, (k1.w[i] + 2 * k2.w[i] + 2 * k3.w[i] + k4.w[i]) / 6, h);
      }
      for (std::size_t j = 0; j < x.size(); ++j)
        x[j] = x0[j] + h / 6 * (k1.xdot[j] + 2 * k2.xdot[j] + 2 * k3.xdot[j] + k4.xdot[j]);
    }
    t += h;
    fill_kinematics(bodies);
    ElementContext end = context();
    element->end_step(end, h, x);
  }

  ElementContext context() {
    ElementContext ctx;
    ctx.t = t;
    ctx.bodies = kin;
    ctx.inputs = &inputs;
    ctx.coupling = &coupling;
    return ctx;
  }
  // Kinematics of the current state (e.g. before write_signals).
  ElementContext current() {
    fill_kinematics(bodies);
    return context();
  }

  std::vector<double> x;
  ForceElement* element = nullptr;

 private:
  struct Deriv {
    std::vector<Vec3> v, a, w, alpha;
    std::vector<double> xdot;
  };
  std::vector<BodyKinematics> kin;
  Loads loads;

  void fill_kinematics(const std::vector<RigidBody>& bs) {
    for (std::size_t i = 0; i < bs.size(); ++i) {
      BodyKinematics& k = kin[i];
      k.p_WBcm = bs[i].p_W;
      k.R_WB = bs[i].q_WB.toRotationMatrix();
      k.w_WB = bs[i].w_W;
      k.v_WO = bs[i].v_W - bs[i].w_W.cross(bs[i].p_W);
      if (i == 0) k = BodyKinematics{};
    }
  }
  void derivative(const std::vector<RigidBody>& bs, const std::vector<double>& xs, Deriv& d, ElementContext ctx) {
    fill_kinematics(bs);
    ctx.bodies = kin;
    loads.clear();
    d.xdot.assign(xs.size(), 0.0);
    couple(ctx, xs);
    element->evaluate(ctx, xs, d.xdot, loads);
    const auto w = loads.wrenches();
    d.v.assign(bs.size(), Vec3::Zero());
    d.a.assign(bs.size(), Vec3::Zero());
    d.w.assign(bs.size(), Vec3::Zero());
    d.alpha.assign(bs.size(), Vec3::Zero());
    for (std::size_t i = 1; i < bs.size(); ++i) {
      const RigidBody& b = bs[i];
      const Vec3 f = w[i].head<3>();
      const Vec3 n_cm = w[i].tail<3>() - b.p_W.cross(f);
      d.v[i] = b.v_W;
      d.a[i] = f / b.mass + gravity;
      d.w[i] = b.w_W;
      if (!b.lock_rotation) {
        const Mat3 R = b.q_WB.toRotationMatrix();
        const Mat3 I_W = R * b.inertia_B * R.transpose();
        d.alpha[i] = I_W.ldlt().solve(n_cm - b.w_W.cross(I_W * b.w_W));
      }
    }
  }
  // The coupling pass of physics_element.h: reset, the element publishes, the pump adds its load.
  void couple(const ElementContext& ctx, std::span<const double> xs) {
    coupling.reset();
    element->couple(ctx, xs);
    coupling.engine_load_torque += pump_torque;
  }
  static void rotate(RigidBody& b, const Vec3& w, double dt) {
    if (b.lock_rotation) return;
    const double angle = w.norm() * dt;
    if (angle > 0) b.q_WB = (Eigen::Quaterniond(Eigen::AngleAxisd(angle, w.normalized())) * b.q_WB).normalized();
  }
  static void integrate_rotation(RigidBody& b, double h) { rotate(b, b.w_W, h); }
};

// The reference tractor of shared/reference/tractor.md as a VehicleDesc: 5 t, wheelbase 2.5 m,
// CoM 1.0 m high and 1.0 m ahead of the rear axle, rear tires 0.8 m, front 0.6 m.
inline dsl::VehicleDesc reference_tractor() {
  constexpr double rpm = 3.14159265358979323846 / 30.0;
  dsl::VehicleDesc d;
  d.chassis = "chassis";
  auto& e = d.engine;
  for (double n : {800.0, 1000.0, 1200.0, 1400.0, 1600.0, 1800.0, 2000.0, 2200.0, 2350.0}) e.full_load_torque.x.push_back(n * rpm);
  e.full_load_torque.y = {380, 450, 520, 550, 540, 500, 470, 434, 400};
  constexpr double gkwh = 1e-3 / 3.6e6;  // kg/J per g/kWh
  d.fuel.bsfc.x = {800 * rpm, 1400 * rpm, 2200 * rpm, 2400 * rpm};
  d.fuel.bsfc.y = {0.0, 100.0, 300.0, 550.0};
  for (double v : {600, 300, 240, 235, 650, 310, 230, 225, 700, 330, 245, 240, 720, 340, 255, 250}) d.fuel.bsfc.v.push_back(v * gkwh);
  d.gearbox.gears = {{"R", -1, -12.0}, {"N", 0, 0.0}, {"1", 1, 15.0}, {"2", 2, 9.0},
                     {"3", 3, 5.5},    {"4", 4, 3.0}, {"5", 5, 1.7}};
  auto wheel = [&](std::string name, double x, double y, bool rear) {
    dsl::WheelDesc w;
    w.name = std::move(name);
    w.body = "chassis";
    w.radius = rear ? 0.8 : 0.6;
    w.width = rear ? 0.5 : 0.4;
    w.center = {x, y, w.radius - 1.0};
    w.inertia = rear ? 60.0 : 20.0;
    w.vertical_stiffness = rear ? 4.0e5 : 3.0e5;
    w.vertical_damping = rear ? 1.2e4 : 9.0e3;
    w.brake_torque = rear ? 12000.0 : 8000.0;
    w.parking_torque = rear ? 15000.0 : 0.0;
    w.rolling_resistance = 0.03;
    return w;
  };
  d.wheels = {wheel("front_left", 1.5, 0.925, false), wheel("front_right", 1.5, -0.925, false),
              wheel("rear_left", -1.0, 0.925, true), wheel("rear_right", -1.0, -0.925, true)};
  d.axles = {{"rear", "rear_left", "rear_right", dsl::AxleDesc::Drive::always, 10.0, true},
             {"front", "front_left", "front_right", dsl::AxleDesc::Drive::four_wheel_drive, 7.5, true}};
  return d;
}

inline RigidBody reference_chassis() {
  RigidBody b;
  b.mass = 5000.0;
  b.inertia_B = Vec3(2500.0, 6000.0, 7000.0).asDiagonal();
  b.p_W = Vec3(0, 0, 0.97);
  return b;
}

}  // namespace hudsim::physics::vehicle::test
