// A minimal mechanics for testing force elements without the multibody solver: independent
// one-degree-of-freedom bodies on the ground (a slider along an axis or a pendulum about a fixed
// axis), integrated with classic RK4 through the ForceElement interface exactly as a solver would
// call it (begin_step, evaluate at every stage, end_step with the end-of-step kinematics).
// Generalised forces are read from the Loads wrenches about the world origin: Q = f . v_O + n_O . w
// per unit joint velocity (the Z form of the semi-recursive formulation).
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "physics/physics_element.h"

namespace hudsim::test {

using physics::BodyKinematics;
using physics::Vec3;

struct OneDofBody {
  enum class Kind { kSlider, kRevolute };
  Kind kind = Kind::kSlider;
  double mass = 1.0;
  Vec3 axis = Vec3::UnitZ();       // slider direction or rotation axis (unit)
  Vec3 origin = Vec3::Zero();      // slider: centre of mass at q = 0; revolute: pivot point
  Vec3 p_JBcm_0 = Vec3::Zero();    // revolute: pivot to centre of mass at q = 0 (world)
  double inertia_cm = 0.0;         // revolute: inertia about the axis through the centre of mass
  double q = 0.0, qdot = 0.0;

  double generalized_mass() const {
    if (kind == Kind::kSlider) return mass;
    const Vec3 r = p_JBcm_0 - p_JBcm_0.dot(axis) * axis;
    return inertia_cm + mass * r.squaredNorm();
  }
  BodyKinematics kinematics(double qq, double qd) const {
    BodyKinematics k;
    if (kind == Kind::kSlider) {
      k.p_WBcm = origin + qq * axis;
      k.v_WO = qd * axis;
    } else {
      k.R_WB = Eigen::AngleAxisd(qq, axis).toRotationMatrix();
      k.p_WBcm = origin + k.R_WB * p_JBcm_0;
      k.w_WB = qd * axis;
      k.v_WO = -k.w_WB.cross(origin);  // the pivot is at rest
    }
    return k;
  }
  // Generalised force per unit joint velocity from a wrench about the world origin.
  double generalized_force(const physics::Vec6& w, double qq) const {
    if (kind == Kind::kSlider) return w.head<3>().dot(axis);
    return w.head<3>().dot(-axis.cross(origin)) + w.tail<3>().dot(axis);
  }
  double gravity_force(const Vec3& g, double qq) const {
    if (kind == Kind::kSlider) return mass * g.dot(axis);
    const BodyKinematics k = kinematics(qq, 0.0);
    return (k.p_WBcm - origin).cross(mass * g).dot(axis);
  }
  double potential_energy(const Vec3& g, double qq) const { return -mass * g.dot(kinematics(qq, 0.0).p_WBcm); }
  double kinetic_energy() const { return 0.5 * generalized_mass() * qdot * qdot; }
};

class Harness {
 public:
  Harness(std::vector<OneDofBody> bodies, physics::ForceElement& element)
      : bodies_(std::move(bodies)), element_(element) {
    kin_.resize(bodies_.size() + 1);  // 0 = ground
    loads_.resize(bodies_.size() + 1, 0);
    x_.assign(element_.state_count(), 0.0);
    element_.initial_state(x_);
    xdot_.assign(x_.size(), 0.0);
    fill(0.0, 0);
    ctx_.inputs = &inputs;
    ctx_.coupling = &coupling;
  }

  physics::ActuatorInputs inputs;
  physics::Coupling coupling;
  Vec3 gravity = Vec3(0, 0, -9.81);
  double t = 0.0;

  std::vector<OneDofBody>& bodies() { return bodies_; }
  std::vector<double>& x() { return x_; }
  const physics::ElementContext& context() {
    fill_current();
    ctx_.t = t;
    return ctx_;
  }

  void step(double h) {
    const std::size_t n = bodies_.size();
    fill_current();
    ctx_.t = t;
    coupling.reset();
    element_.couple(ctx_, x_);
    element_.begin_step(ctx_, h, x_);
    // RK4 on (q, qdot); element states have xdot = 0 in this interface use.
    std::vector<double>& q0 = q0_;
    std::vector<double>& v0 = v0_;
    q0.resize(n), v0.resize(n);
    for (std::size_t i = 0; i < n; ++i) q0[i] = bodies_[i].q, v0[i] = bodies_[i].qdot;
    double kq[4][8], kv[4][8];
    const double c[4] = {0.0, 0.5, 0.5, 1.0};
    for (int s = 0; s < 4; ++s) {
      for (std::size_t i = 0; i < n; ++i) {
        const double qs = s == 0 ? q0[i] : q0[i] + c[s] * h * kq[s - 1][i];
        const double vs = s == 0 ? v0[i] : v0[i] + c[s] * h * kv[s - 1][i];
        stage_q_[i] = qs, stage_v_[i] = vs;
      }
      accelerations(t + c[s] * h, kv[s]);
      for (std::size_t i = 0; i < n; ++i) kq[s][i] = stage_v_[i];
    }
    for (std::size_t i = 0; i < n; ++i) {
      bodies_[i].q = q0[i] + h / 6.0 * (kq[0][i] + 2 * kq[1][i] + 2 * kq[2][i] + kq[3][i]);
      bodies_[i].qdot = v0[i] + h / 6.0 * (kv[0][i] + 2 * kv[1][i] + 2 * kv[2][i] + kv[3][i]);
    }
    t += h;
    fill_current();
    ctx_.t = t;
    element_.end_step(ctx_, h, x_);
  }

  // Generalised force of the element on body i at the current state (outside a step).
  double element_force(std::size_t i) {
    fill_current();
    ctx_.t = t;
    loads_.clear();
    element_.evaluate(ctx_, x_, xdot_, loads_);
    return bodies_[i].generalized_force(loads_.wrenches()[i + 1], bodies_[i].q);
  }

  // One evaluation of the element at the current state (outside a step), e.g. to read couplings:
  // the coupling pass (reset, couple) and evaluate, as the solver does.
  void evaluate_now() {
    fill_current();
    ctx_.t = t;
    loads_.clear();
    coupling.reset();
    element_.couple(ctx_, x_);
    element_.evaluate(ctx_, x_, xdot_, loads_);
  }

  double mechanical_energy() const {
    double e = 0.0;
    for (const auto& b : bodies_) e += b.kinetic_energy() + b.potential_energy(gravity, b.q);
    return e;
  }

 private:
  void fill(double, int) {
    stage_q_.assign(bodies_.size(), 0.0);
    stage_v_.assign(bodies_.size(), 0.0);
    ctx_.bodies = kin_;
  }
  void fill_current() {
    for (std::size_t i = 0; i < bodies_.size(); ++i) kin_[i + 1] = bodies_[i].kinematics(bodies_[i].q, bodies_[i].qdot);
  }
  void accelerations(double ts, double* a) {
    for (std::size_t i = 0; i < bodies_.size(); ++i) kin_[i + 1] = bodies_[i].kinematics(stage_q_[i], stage_v_[i]);
    ctx_.t = ts;
    loads_.clear();
    coupling.reset();
    element_.couple(ctx_, x_);
    element_.evaluate(ctx_, x_, xdot_, loads_);
    for (std::size_t i = 0; i < bodies_.size(); ++i) {
      const auto& b = bodies_[i];
      const double f = b.generalized_force(loads_.wrenches()[i + 1], stage_q_[i]) + b.gravity_force(gravity, stage_q_[i]);
      a[i] = f / b.generalized_mass();
    }
  }

  std::vector<OneDofBody> bodies_;
  physics::ForceElement& element_;
  std::vector<BodyKinematics> kin_;
  physics::Loads loads_;
  std::vector<double> x_, xdot_, q0_, v0_, stage_q_, stage_v_;
  physics::ElementContext ctx_;
};

}  // namespace hudsim::test
