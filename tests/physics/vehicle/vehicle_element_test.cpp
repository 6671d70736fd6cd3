// Validation of the vehicle element (powertrain + lumped LuGre tires) on a minimal rigid chassis
// (tests/physics/vehicle/vehicle_test_rig.h) driven through the ForceElement interface.
#include "physics/vehicle/vehicle_element.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>

#include "dsl/dsl.h"
#include "physics/vehicle/vehicle_test_rig.h"

namespace hudsim::physics::vehicle {
namespace {

constexpr double kH = 1.3e-3;
constexpr double kG = 9.81;
constexpr double kPi = 3.14159265358979323846;

struct Scene {
  dsl::TerrainDesc terrain_desc;
  std::unique_ptr<Terrain> terrain;
  std::unique_ptr<VehicleElement> vehicle;
  test::Rig rig;
  BodyIndex chassis;

  explicit Scene(const dsl::VehicleDesc& desc, const dsl::TerrainDesc& td = {}, test::RigidBody body = test::reference_chassis(),
                 double initial_speed = 0.0) {
    terrain_desc = td;
    terrain = make_terrain(td);
    chassis = rig.add(body);
    vehicle = std::make_unique<VehicleElement>(desc, *terrain, [&](const std::string& n) {
      if (n == "chassis") return chassis;
      throw std::invalid_argument("unknown body " + n);
    });
    vehicle->set_initial_speed(initial_speed);
    rig.attach(vehicle.get());
    rig.inputs.four_wheel_drive = false;
  }
  void run(double seconds) {
    const int n = static_cast<int>(std::lround(seconds / kH));
    for (int i = 0; i < n; ++i) rig.step(kH);
  }
  std::vector<double> signals() {
    std::vector<ElementSignal> names;
    vehicle->describe_signals(names);
    std::vector<double> v(names.size());
    vehicle->write_signals(rig.current(), rig.x, v);
    return v;
  }
  double signal(const std::string& name) {
    std::vector<ElementSignal> names;
    vehicle->describe_signals(names);
    const auto v = signals();
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i].name == name) return v[i];
    ADD_FAILURE() << "no signal " << name;
    return NAN;
  }
  const test::RigidBody& body() const { return rig.bodies[static_cast<std::size_t>(chassis.value)]; }
};

dsl::TerrainDesc slope(double angle) {
  dsl::TerrainDesc t;
  t.kind = dsl::TerrainDesc::Kind::slope;
  t.slope_angle = angle;
  return t;
}

// ---- tire normal force equals the load at rest ---------------------------------------------
TEST(VehicleElement, NormalForceEqualsLoadAtRest) {
  Scene s(test::reference_tractor());
  s.run(3.0);
  const double fl = s.signal("wheel.front_left.force_z"), fr = s.signal("wheel.front_right.force_z");
  const double rl = s.signal("wheel.rear_left.force_z"), rr = s.signal("wheel.rear_right.force_z");
  const double weight = 5000.0 * kG;
  EXPECT_NEAR(fl + fr + rl + rr, weight, 1e-3 * weight);
  // Static axle loads from the moment balance: CoM 1.0 m ahead of the rear axle, wheelbase 2.5 m.
  EXPECT_NEAR(rl + rr, weight * 1.5 / 2.5, 0.01 * weight);
  EXPECT_NEAR(fl + fr, weight * 1.0 / 2.5, 0.01 * weight);
  EXPECT_NEAR(fl, fr, 1e-6 * weight);
  EXPECT_LT(s.body().v_W.norm(), 1e-4);
}


// ---- the tire in its contact frame ---------------------------------------------------------------
// A wheel pressed into flat ground by delta, its carrier moving at speed v at slip angle alpha and
// the wheel spinning at omega; the bristles are iterated to their steady state at these fixed
// kinematics. The forces must match the closed-form steady state of Eqs 20-22 in the contact
// frame (x along the heading, y to the left), oppose the slip, and the spin torque be -r F_x.
TEST(VehicleElement, TireForcesInTheContactFrameMatchTheSteadyState) {
  dsl::VehicleDesc d = test::reference_tractor();
  const auto terrain = make_terrain({});
  VehicleElement e(d, *terrain, [](const std::string&) { return BodyIndex{1}; });
  const double delta = 0.03, v = 4.0;
  const int w = 2;  // rear left: radius 0.8, centre (-1, 0.925, -0.2) from the carrier's CoM
  for (double alpha : {0.0, 0.05, -0.1}) {
    for (double slip : {0.0, 0.1, -0.2}) {
      std::vector<BodyKinematics> bodies(2);
      bodies[1].p_WBcm = Vec3(1.0, -0.925, 0.2 + 0.8 - delta);  // wheel centre at (0, 0, 0.8 - delta)
      const Vec3 v_W(v * std::cos(alpha), v * std::sin(alpha), 0.0);
      bodies[1].v_WO = v_W;  // pure translation
      ElementContext ctx;
      ctx.bodies = bodies;
      const double r = 0.8 - delta;
      const double omega = v * std::cos(alpha) * (1.0 + slip) / r;
      double zx = 0, zy = 0;
      TireEval t;
      for (int i = 0; i < 20000; ++i) {
        t = e.evaluate_tire(w, ctx, omega, zx, zy, kH);
        zx += kH * t.zdot_x;
        zy += kH * t.zdot_y;
      }
      EXPECT_NEAR(t.normal_force, 4.0e5 * delta, 1e-6);
      EXPECT_NEAR(t.radius, r, 1e-12);
      const LuGreParams& p = e.lugre(w);
      const double vrx = r * omega - v * std::cos(alpha), vry = -v * std::sin(alpha);
      const double speed = std::hypot(vrx, vry);
      const double denom_x = p.sigma0 * speed / stribeck(p, speed) + p.kappa * r * std::abs(omega);
      const double denom_y = p.sigma0_lateral * speed / stribeck(p, speed) + p.kappa * r * std::abs(omega);
      const double fx = (denom_x > 0 ? p.sigma0 * vrx / denom_x : 0.0) + p.sigma2 * vrx;
      const double fy = (denom_y > 0 ? p.sigma0_lateral * vry / denom_y : 0.0) + p.sigma2 * vry;
      EXPECT_NEAR(t.fx, fx * t.normal_force, 1e-6 * t.normal_force) << alpha << " " << slip;
      EXPECT_NEAR(t.fy, fy * t.normal_force, 1e-6 * t.normal_force) << alpha << " " << slip;
      EXPECT_LE(t.fy * v_W.y(), 0.0);  // the lateral force opposes the lateral sliding
      EXPECT_NEAR(t.spin_torque, -r * t.fx, 1e-9 * std::max(1.0, std::abs(t.fx)));
      EXPECT_NEAR(t.f_W.z(), t.normal_force, 1e-9);
      EXPECT_NEAR(t.f_W.x(), t.fx, 1e-9);
      EXPECT_NEAR(t.f_W.y(), t.fy, 1e-9);
    }
  }
}

// ---- stiction: parked on a slope below the friction limit -----------------------------------
TEST(VehicleElement, ParkedOnSlopeDoesNotCreep) {
  // 15 % slope (8.5 deg); parking brake on the rear wheels only, neutral, 2WD. The rear tires need
  // mu = m g sin / F_n,rear ~ 0.25 < mu_s = 0.9. Limit: < 1 mm of travel in 60 s after settling.
  const double angle = std::atan(0.15);
  test::RigidBody b = test::reference_chassis();
  b.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(angle, Vec3::UnitY()).inverse());  // pitch nose-up on the slope (x uphill)
  b.p_W.z() += 0.0;
  Scene s(test::reference_tractor(), slope(angle), b);
  s.rig.inputs.parking_brake = true;
  s.run(3.0);
  const Vec3 p0 = s.body().p_W;
  s.run(60.0);
  const double travel = (s.body().p_W - p0).norm();
  EXPECT_LT(travel, 1e-3) << "creep over 60 s";
  EXPECT_TRUE(s.vehicle->wheel_stuck(2) && s.vehicle->wheel_stuck(3));
}

// The same vehicle without the parking brake rolls down (the test above can fail).
TEST(VehicleElement, UnbrakedOnSlopeRollsDown) {
  const double angle = std::atan(0.15);
  test::RigidBody b = test::reference_chassis();
  b.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(angle, Vec3::UnitY()).inverse());
  Scene s(test::reference_tractor(), slope(angle), b);
  const Vec3 p0 = s.body().p_W;
  s.run(3.0);
  EXPECT_LT(s.body().p_W.x() - p0.x(), -1.0);
}

// ---- engine: governed speed under load ------------------------------------------------------
TEST(VehicleElement, GovernedIdleSpeedUnderPumpLoad) {
  const dsl::VehicleDesc d = test::reference_tractor();
  for (double load : {0.0, 100.0, 250.0}) {
    Scene s(d);
    s.rig.pump_torque = load;
    s.run(4.0);
    // Closed form by hand, from the description's numbers: below 800 rpm (the full-load curve's
    // first row) the curve is clamped at T0 = 380 N m, the throttle is 0, so the governor's
    // command is u = gain (w_idle - w), and the steady speed solves
    //   gain (w_idle - w) T0 - f1 w - f0 = load  ->  w = (gain w_idle T0 - f0 - load) / (gain T0 + f1).
    const double T0 = d.engine.full_load_torque.y.front(), gain = d.engine.idle_gain;
    const double expected = (gain * d.engine.idle_speed * T0 - d.engine.friction_static - load) /
                            (gain * T0 + d.engine.friction_viscous);
    ASSERT_EQ(T0, 380.0);
    ASSERT_EQ(d.engine.friction_quadratic, 0.0);
    ASSERT_LT(expected, d.engine.full_load_torque.x.front());  // on the clamped part of the curve
    ASSERT_LT(gain * (d.engine.idle_speed - expected), 1.0);    // the command is not saturated
    EXPECT_NEAR(s.signal("engine.speed"), expected, 1e-3) << "load " << load;
    // Droop of the proportional governor: below 40 rpm at 250 N m.
    EXPECT_GT(s.signal("engine.speed"), d.engine.idle_speed - 40.0 * kPi / 30.0);
    EXPECT_TRUE(s.vehicle->engine_running());
  }
}

TEST(VehicleElement, RevLimiterCapsFreeRevving) {
  const dsl::VehicleDesc d = test::reference_tractor();
  Scene s(d);
  s.rig.inputs.throttle = 1.0;
  s.run(4.0);
  const double w = s.signal("engine.speed");
  EXPECT_LT(w, d.engine.rev_limit);
  EXPECT_GT(w, d.engine.rev_limit - d.engine.rev_limit_band);
}

// ---- gear ratios give the expected wheel speed ----------------------------------------------
TEST(VehicleElement, GearRatiosGiveExpectedWheelSpeed) {
  const dsl::VehicleDesc d = test::reference_tractor();
  for (int gear : {1, 2, -1}) {
    Scene s(d);
    s.rig.inputs.clutch = 1.0;
    s.rig.inputs.gear = gear;
    s.run(1.0);
    EXPECT_EQ(s.vehicle->engaged_gear(), gear);
    for (int i = 0; i < 1000; ++i) {  // release the clutch over 1.3 s
      s.rig.inputs.clutch = 1.0 - i / 1000.0;
      s.rig.step(kH);
    }
    s.rig.inputs.clutch = 0.0;
    s.run(6.0);
    ASSERT_TRUE(s.vehicle->clutch_stuck()) << "gear " << gear << " engine " << s.signal("engine.speed") << " input "
                                           << s.rig.x[1] << " v " << s.body().v_W.x();
    double ratio = 0;
    for (const auto& g : d.gearbox.gears) if (g.number == gear) ratio = g.ratio;
    const double total = ratio * d.axles[0].final_drive;
    const double we = s.signal("engine.speed");
    const double wr = s.signal("wheel.rear_left.speed");
    EXPECT_NEAR(wr, we / total, 1e-9 * std::abs(we)) << "gear " << gear;
    // The vehicle rolls at the wheel's speed times its loaded radius (small slip).
    // The vehicle rolls at the wheel's speed times its loaded radius r - F_n / K (small slip).
    const double v = s.body().v_W.x();
    const double r_loaded = 0.8 - s.signal("wheel.rear_left.force_z") / 4.0e5;
    EXPECT_NEAR(v, wr * r_loaded, 0.005 * std::abs(wr * r_loaded)) << "gear " << gear;
    EXPECT_NEAR(s.signal("vehicle.speed"), wr * 0.8, 1e-12);
  }
}

TEST(VehicleElement, ShiftInterruptsTorqueForTheShiftTime) {
  dsl::VehicleDesc d = test::reference_tractor();
  d.gearbox.shift_time = 0.25;
  Scene s(d);
  s.rig.inputs.clutch = 1.0;
  s.rig.inputs.gear = 2;
  int neutral_steps = 0;
  for (int i = 0; i < 400; ++i) {
    s.rig.step(kH);
    if (s.vehicle->engaged_gear() == 0) ++neutral_steps;
  }
  EXPECT_EQ(s.vehicle->engaged_gear(), 2);
  EXPECT_NEAR(neutral_steps * kH, 0.25, 1.5 * kH);
}

// ---- fuel -------------------------------------------------------------------------------------
TEST(VehicleElement, FuelUsedEqualsIntegralOfTheMap) {
  const dsl::VehicleDesc d = test::reference_tractor();
  Scene s(d);
  s.rig.pump_torque = 150.0;
  const double m0 = s.rig.x[static_cast<std::size_t>(s.vehicle->fuel_index())];
  // Integrate the map along the trajectory with the trapezoidal rule, from the engine speed alone:
  // the governor, the clamped piecewise-linear full-load curve and the bilinear BSFC map are
  // written out here from the description's numbers (no table or command of the element).
  auto lerp_index = [](const std::vector<double>& x, double v, std::size_t& i, double& w) {
    i = 0;
    while (i + 2 < x.size() && v >= x[i + 1]) ++i;
    w = std::clamp((v - x[i]) / (x[i + 1] - x[i]), 0.0, 1.0);  // clamped outside the axis
  };
  auto full_load = [&](double w) {
    std::size_t i;
    double f;
    lerp_index(d.engine.full_load_torque.x, w, i, f);
    return d.engine.full_load_torque.y[i] + f * (d.engine.full_load_torque.y[i + 1] - d.engine.full_load_torque.y[i]);
  };
  auto bsfc = [&](double w, double T) {
    std::size_t i, j;
    double fw, fT;
    lerp_index(d.fuel.bsfc.x, w, i, fw);
    lerp_index(d.fuel.bsfc.y, T, j, fT);
    const std::size_t n = d.fuel.bsfc.y.size();
    const auto& v = d.fuel.bsfc.v;
    const double lo = v[i * n + j] + fT * (v[i * n + j + 1] - v[i * n + j]);
    const double hi = v[(i + 1) * n + j] + fT * (v[(i + 1) * n + j + 1] - v[(i + 1) * n + j]);
    return lo + fw * (hi - lo);
  };
  ASSERT_TRUE(d.engine.throttle_map.x.empty());  // the pedal is the fuel command
  auto map_rate = [&] {
    const double w = s.signal("engine.speed");
    const double idle = std::clamp(d.engine.idle_gain * (d.engine.idle_speed - w), 0.0, 1.0);
    const double limiter = std::clamp((d.engine.rev_limit - w) / d.engine.rev_limit_band, 0.0, 1.0);
    const double u = std::max(std::clamp(s.rig.inputs.throttle, 0.0, 1.0), idle) * limiter;
    const double T = u * full_load(w);
    return bsfc(w, T) * T * w;
  };
  double integral = 0.0, prev = map_rate();
  for (int i = 0; i < 20000; ++i) {  // 26 s, with a throttle ramp in the middle
    s.rig.inputs.throttle = (i > 5000 && i < 15000) ? 0.3 * (i - 5000) / 10000.0 : 0.0;
    s.rig.step(kH);
    const double now = map_rate();
    integral += 0.5 * kH * (prev + now);
    prev = now;
  }
  const double used = m0 - s.rig.x[static_cast<std::size_t>(s.vehicle->fuel_index())];
  EXPECT_GT(used, 0.0);
  EXPECT_NEAR(used, integral, 2e-3 * integral);
  // Level signals.
  const double m = s.rig.x[static_cast<std::size_t>(s.vehicle->fuel_index())];
  EXPECT_NEAR(s.signal("fuel.level"), m / (d.fuel.density * d.fuel.tank_capacity), 1e-12);
  EXPECT_NEAR(s.signal("fuel.volume"), m / d.fuel.density, 1e-12);
}

TEST(VehicleElement, EngineStopsWhenTheTankIsEmpty) {
  dsl::VehicleDesc d = test::reference_tractor();
  d.fuel.initial_level = 1e-6 / d.fuel.tank_capacity;  // 1 mL: about 6 s at idle
  Scene s(d);
  s.run(12.0);
  EXPECT_FALSE(s.vehicle->engine_running());
  EXPECT_EQ(s.signal("fuel.level"), 0.0);
  EXPECT_EQ(s.signal("fuel.rate"), 0.0);
  EXPECT_NEAR(s.signal("engine.speed"), 0.0, 1e-9);  // spun down and stuck on its friction
}

TEST(VehicleElement, EngineStallsWhenTheClutchIsDumpedUphill) {
  // Second gear on a 30 % slope, clutch released at once at idle: the engine cannot hold idle.
  const double angle = std::atan(0.3);
  test::RigidBody b = test::reference_chassis();
  b.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(angle, Vec3::UnitY()).inverse());
  dsl::VehicleDesc d = test::reference_tractor();
  Scene s(d, slope(angle), b);
  s.rig.inputs.parking_brake = true;
  s.rig.inputs.clutch = 1.0;
  s.rig.inputs.gear = 5;
  s.run(1.0);
  s.rig.inputs.clutch = 0.0;
  s.run(3.0);
  EXPECT_FALSE(s.vehicle->engine_running());
  s.rig.inputs.clutch = 1.0;
  s.vehicle->request_start();
  s.run(2.0);
  EXPECT_TRUE(s.vehicle->engine_running());
}

// ---- coast-down from rolling resistance -------------------------------------------------------
TEST(VehicleElement, CoastDownFromRollingResistance) {
  const dsl::VehicleDesc d = test::reference_tractor();
  const double v0 = 4.0;
  test::RigidBody b = test::reference_chassis();
  b.v_W = Vec3(v0, 0, 0);
  Scene s(d, {}, b, v0);
  // Analytic: F = f m g decelerates m + sum J / r^2 + J_out (i_f / r_rear)^2 (neutral, 2WD).
  // Loaded radii r - F_n / K from the static axle loads.
  const double r_front = 0.6 - 0.2 * 5000.0 * kG / 3.0e5, r_rear = 0.8 - 0.3 * 5000.0 * kG / 4.0e5;
  const double m_eff = 5000.0 + 2 * 20.0 / (r_front * r_front) + 2 * 60.0 / (r_rear * r_rear) +
                       d.gearbox.output_inertia * std::pow(d.axles[0].final_drive / r_rear, 2);
  const double a = 0.03 * 5000.0 * kG / m_eff;
  const double t_stop = v0 / a;
  int steps = 0;
  while (s.body().v_W.x() > 0.0 && steps < 100000) {
    s.rig.step(kH);
    ++steps;
  }
  EXPECT_NEAR(steps * kH, t_stop, 0.01 * t_stop);
  s.run(2.0);
  EXPECT_LT(std::abs(s.body().v_W.x()), 1e-3);  // at rest it stays at rest
}

// ---- braking distance vs mu -------------------------------------------------------------------
TEST(VehicleElement, LockedWheelBrakingDistanceVsMu) {
  dsl::VehicleDesc d = test::reference_tractor();
  for (auto& w : d.wheels) w.brake_torque = 30000.0;  // strong enough to keep all wheels locked
  const double v0 = 8.0;
  for (double friction : {0.4, 0.7, 1.0}) {
    dsl::TerrainDesc t;
    t.friction = friction;
    test::RigidBody b = test::reference_chassis();
    b.v_W = Vec3(v0, 0, 0);
    Scene s(d, t, b, 0.0);  // wheels locked from the start: the distance from lock-up
    // Bristles at their sliding deflection z = -theta g(v0) / sigma0 (the steady state of Eq 21).
    for (int w = 0; w < 4; ++w)
      s.rig.x[static_cast<std::size_t>(s.vehicle->bristle_index(w))] =
          -stribeck(s.vehicle->lugre(w), v0, friction) / s.vehicle->lugre(w).sigma0;
    s.rig.inputs.brake = 1.0;
    while (s.body().v_W.x() > 0.05) s.rig.step(kH);
    const double distance = s.body().p_W.x();
    // Sliding friction per unit load: theta g(v) + sigma2 v (all wheels locked, Eq 20 in steady state).
    const LuGreParams& p = s.vehicle->lugre(0);
    double expected = 0.0;
    const int n = 4000;
    for (int i = 0; i < n; ++i) {  // d = int v dv / (g mu(v)), midpoint rule
      const double v = 0.05 + (v0 - 0.05) * (i + 0.5) / n;
      expected += v / (kG * (stribeck(p, v, friction) + p.sigma2 * v)) * (v0 - 0.05) / n;
    }
    EXPECT_NEAR(distance, expected, 0.03 * expected) << "friction " << friction;
  }
}

// ---- a single wheel on a slope vs the friction angle ------------------------------------------
// One wheel on a 1 t carrier that can only translate (rotation locked), on slopes of angle theta.
struct WheelOnSlope {
  static constexpr double kMass = 1000.0, kRadius = 0.6, kK = 3.0e5;
  static dsl::VehicleDesc desc(double rolling_resistance) {
    dsl::VehicleDesc d = test::reference_tractor();
    dsl::WheelDesc w = d.wheels[0];
    w.name = "wheel";
    w.center = {0, 0, 0};
    w.radius = kRadius;
    w.vertical_stiffness = kK;
    w.vertical_damping = 2.0 * std::sqrt(kK * kMass);  // critically damped
    w.parking_torque = 1e6;
    w.rolling_resistance = rolling_resistance;
    d.wheels = {w};
    d.axles.clear();
    return d;
  }
  static test::RigidBody carrier(double theta) {
    test::RigidBody b;
    b.mass = kMass;
    b.inertia_B = Vec3(100, 100, 100).asDiagonal();
    b.lock_rotation = true;
    const double static_deflection = kMass * kG * std::cos(theta) / kK;
    b.p_W = Vec3(0, 0, (kRadius - static_deflection) / std::cos(theta));
    return b;
  }
};

TEST(VehicleElement, LockedWheelHoldsBelowAndSlidesAboveTheFrictionAngle) {
  const LuGreParams p;
  const double friction_angle = std::atan(p.mu_s);
  {
    const double theta = 0.9 * friction_angle;
    Scene s(WheelOnSlope::desc(0.03), slope(theta), WheelOnSlope::carrier(theta));
    s.rig.inputs.parking_brake = true;
    s.run(1.0);
    const Vec3 p0 = s.body().p_W;
    s.run(5.0);
    EXPECT_LT((s.body().p_W - p0).norm(), 1e-3) << "creeps below the friction angle";
  }
  {
    const double theta = 1.1 * friction_angle;
    Scene s(WheelOnSlope::desc(0.03), slope(theta), WheelOnSlope::carrier(theta));
    s.rig.inputs.parking_brake = true;
    s.run(2.0);
    const double v1 = s.body().v_W.norm();
    s.run(1.0);
    const double v2 = s.body().v_W.norm();
    EXPECT_GT(v1, 0.5) << "holds above the friction angle";
    // Sliding: a = g (sin theta - (g(v) + sigma2 v) cos theta) at the mean speed.
    const double v = 0.5 * (v1 + v2);
    const double expected = kG * (std::sin(theta) - (stribeck(p, v) + p.sigma2 * v) * std::cos(theta));
    EXPECT_NEAR(v2 - v1, expected, 0.02 * expected);
  }
}

TEST(VehicleElement, FreeWheelRollsDownTheSlopeAtTheRollingAcceleration) {
  // a = g (sin theta - f cos theta) / (1 + J / (m r^2)) with the loaded radius.
  const double theta = 10.0 * kPi / 180.0, f = 0.03;
  Scene s(WheelOnSlope::desc(f), slope(theta), WheelOnSlope::carrier(theta));
  s.run(0.5);
  const double v1 = s.body().v_W.norm();
  s.run(2.0);
  const double v2 = s.body().v_W.norm();
  const double r = WheelOnSlope::kRadius - WheelOnSlope::kMass * kG * std::cos(theta) / WheelOnSlope::kK;
  const double J = 20.0;
  const double expected = kG * (std::sin(theta) - f * std::cos(theta)) / (1.0 + J / (WheelOnSlope::kMass * r * r));
  EXPECT_NEAR((v2 - v1) / 2.0, expected, 0.01 * expected);
  EXPECT_LT(std::abs(s.signal("wheel.wheel.slip")), 0.01);  // rolling, not sliding
}

// ---- stability of the stiff tire at h = 1.3 ms with both integrators ----------------------
TEST(VehicleElement, StableAtRealTimeStepWithExplicitIntegrators) {
  for (auto integ : {test::Integrator::symplectic_euler, test::Integrator::rk4}) {
    dsl::VehicleDesc d = test::reference_tractor();
    for (auto& w : d.wheels) w.inertia = 5.0;  // light wheels: r^2 sigma1 F_n / J ~ 1e4 1/s
    Scene s(d);
    s.rig.integrator = integ;
    s.rig.inputs.four_wheel_drive = true;
    s.rig.inputs.clutch = 1.0;
    s.rig.inputs.gear = 2;
    s.run(0.5);
    s.rig.inputs.clutch = 0.0;
    s.rig.inputs.throttle = 1.0;
    double max_jump = 0.0;
    for (int i = 0; i < 4000; ++i) {
      const double before = s.rig.x[3];
      s.rig.step(kH);
      if (i > 2000) max_jump = std::max(max_jump, std::abs(s.rig.x[3] - before));
    }
    for (double v : s.rig.x) ASSERT_TRUE(std::isfinite(v));
    EXPECT_GT(s.body().v_W.x(), 0.5);
    EXPECT_LT(max_jump, 0.02) << "wheel speed oscillates step to step";
    // Hard braking from speed with both integrators.
    s.rig.inputs.throttle = 0.0;
    s.rig.inputs.clutch = 1.0;
    s.rig.inputs.brake = 1.0;
    s.run(4.0);
    for (double v : s.rig.x) ASSERT_TRUE(std::isfinite(v));
    EXPECT_LT(std::abs(s.body().v_W.x()), 0.01);
  }
}

// ---- open vs locked differential; 4WD -----------------------------------------------------------
TEST(VehicleElement, OpenDifferentialSplitsTorqueEquallyAndLockEqualisesSpeeds) {
  // Left rear wheel on ice (friction 0.05): the open differential spins it, the lock does not.
  dsl::TerrainDesc t;
  t.regions.push_back({"ice", -10, 10, 0.3, 10, 0.05, 1.0});
  for (bool lock : {false, true}) {
    Scene s(test::reference_tractor(), t);
    s.rig.inputs.clutch = 1.0;
    s.rig.inputs.gear = 1;
    s.rig.inputs.diff_lock = lock;
    s.run(0.5);
    s.rig.inputs.clutch = 0.0;
    s.rig.inputs.throttle = 0.6;
    s.run(2.0);
    const double wl = s.signal("wheel.rear_left.speed"), wr = s.signal("wheel.rear_right.speed");
    if (lock) {
      EXPECT_NEAR(wl, wr, 1e-9);
      EXPECT_GT(s.body().v_W.x(), 0.2);
    } else {
      EXPECT_GT(wl, 3.0 * std::abs(wr) + 0.5);  // the ice wheel spins
    }
  }
}

TEST(VehicleElement, FourWheelDriveCouplesTheAxles) {
  Scene s(test::reference_tractor());
  s.rig.inputs.four_wheel_drive = true;
  s.rig.inputs.clutch = 1.0;
  s.rig.inputs.gear = 2;
  s.run(0.5);
  s.rig.inputs.clutch = 0.0;
  s.rig.inputs.throttle = 0.5;
  s.run(3.0);
  const double front = 0.5 * (s.signal("wheel.front_left.speed") + s.signal("wheel.front_right.speed"));
  const double rear = 0.5 * (s.signal("wheel.rear_left.speed") + s.signal("wheel.rear_right.speed"));
  EXPECT_NEAR(front * 7.5, rear * 10.0, 1e-9 * std::abs(rear));
  EXPECT_GT(std::abs(s.signal("wheel.front_left.force_x")), 100.0);  // the front axle pulls
}

// ---- conservation: angular momentum of chassis plus shafts in free flight ---------------------
// No gravity, no ground contact: revving the engine in gear spins crank and wheels; their reaction
// torques on the housings must keep the total angular momentum (chassis + shafts) constant.
TEST(VehicleElement, AngularMomentumOfChassisAndShaftsIsConservedInFreeFlight) {
  dsl::VehicleDesc d = test::reference_tractor();
  test::RigidBody b = test::reference_chassis();
  b.p_W.z() = 50.0;
  b.w_W = Vec3(0.1, -0.2, 0.3);  // tumbling, so the gyroscopic terms matter too
  Scene s(d, {}, b);
  s.rig.gravity.setZero();
  auto momentum = [&] {
    const test::RigidBody& c = s.body();
    const Mat3 R = c.q_WB.toRotationMatrix();
    Vec3 L = R * c.inertia_B * R.transpose() * c.w_W;
    const Vec3 crank = R * Vec3::UnitX(), spin = R * Vec3::UnitY();
    L += (1.5 * s.rig.x[0] + 0.08 * s.rig.x[1] + 0.5 * s.rig.x[2]) * crank;
    for (int w = 0; w < 4; ++w) L += (w < 2 ? 20.0 : 60.0) * s.rig.x[static_cast<std::size_t>(3 + w)] * spin;
    return L;
  };
  s.rig.inputs.clutch = 1.0;
  s.rig.inputs.gear = 3;
  s.run(0.5);
  const Vec3 L0 = momentum();
  s.rig.inputs.clutch = 0.0;
  s.rig.inputs.throttle = 1.0;
  s.run(2.0);
  EXPECT_GT(std::abs(s.signal("wheel.rear_left.speed")), 3.0);  // the shafts did spin up
  // Tolerance: 1e-6 of the chassis' |I w| (~2400 N m s), the last step's pending housing impulse included.
  EXPECT_LT((momentum() - L0).norm(), 1e-6 * 2400.0) << "L0 " << L0.transpose() << " L " << momentum().transpose();
}

// ---- signals and determinism ------------------------------------------------------------------
TEST(VehicleElement, SignalsAreDescribedAndFinite) {
  Scene s(test::reference_tractor());
  std::vector<ElementSignal> names;
  s.vehicle->describe_signals(names);
  EXPECT_EQ(names.size(), 12u + 5u * 4u + 3u + 4u + 2u);  // engine, fuel, gear; 4 wheels; coolant; loaded radii; brakes
  for (const auto& n : names) EXPECT_FALSE(n.unit.empty()) << n.name;
  EXPECT_EQ(names[0].name, "engine.speed");
  EXPECT_EQ(names[0].unit, "rad/s");
  s.run(0.2);
  for (double v : s.signals()) EXPECT_TRUE(std::isfinite(v));
  EXPECT_EQ(s.signal("gear"), 0.0);
  EXPECT_EQ(s.signal("clutch.state"), 0.0);
}

TEST(VehicleElement, DeterministicBitForBit) {
  auto run = [] {
    Scene s(test::reference_tractor());
    s.rig.inputs.clutch = 1.0;
    s.rig.inputs.gear = 1;
    s.run(0.4);
    s.rig.inputs.clutch = 0.0;
    s.rig.inputs.throttle = 0.7;
    s.run(1.0);
    return s.rig.x;
  };
  const auto a = run(), b = run();
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
}

TEST(VehicleElement, BlowUpIsReportedByNameNotThrown) {
  Scene s(test::reference_tractor());
  s.run(0.1);
  s.rig.x[static_cast<std::size_t>(s.vehicle->bristle_index(2))] = NAN;
  EXPECT_NO_THROW(s.vehicle->end_step(s.rig.current(), kH, s.rig.x));
  EXPECT_EQ(s.vehicle->last_error(), "vehicle: wheel 'rear_left' bristle deflection is not finite (numerical blow-up)");
}

// ---- authored in the machine schema ------------------------------------------------------------
TEST(VehicleElement, AuthoredReferenceTractorDrivesLikeTheCppReference) {
  dsl::Session session;
  dsl::MachineDesc machine;
  ASSERT_TRUE(dsl::load_machine(session, std::string(HUDSIM_TESTS_DIR) + "/physics/vehicle/data/reference_tractor.machine",
                                machine))
      << session.diags.render_text();
  auto drive = [](const dsl::VehicleDesc& d) {
    Scene s(d);
    s.rig.inputs.clutch = 1.0;
    s.rig.inputs.gear = 3;
    s.run(0.5);
    s.rig.inputs.clutch = 0.0;
    s.rig.inputs.throttle = 0.8;
    s.run(4.0);
    return std::array<double, 3>{s.body().p_W.x(), s.signal("engine.speed"), s.signal("fuel.volume")};
  };
  const auto authored = drive(machine.vehicle), reference = drive(test::reference_tractor());
  EXPECT_GT(reference[0], 2.0);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(authored[i], reference[i], 1e-3 * std::abs(reference[i])) << i;
}

// ---- bad input ------------------------------------------------------------------------------------
TEST(VehicleElement, RejectsBadDescriptionsWithClearMessages) {
  const dsl::TerrainDesc td;
  const auto terrain = make_terrain(td);
  auto resolve = [](const std::string&) { return BodyIndex{1}; };
  auto message = [&](const dsl::VehicleDesc& d) {
    try {
      VehicleElement e(d, *terrain, resolve);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  dsl::VehicleDesc d = test::reference_tractor();
  d.gearbox.gears.erase(d.gearbox.gears.begin() + 1);
  EXPECT_EQ(message(d), "vehicle 'vehicle': the gear list has no neutral");
  d = test::reference_tractor();
  d.engine.full_load_torque.x[3] = d.engine.full_load_torque.x[2];
  EXPECT_EQ(message(d), "vehicle 'vehicle': engine full-load torque: axis is not strictly increasing at row 4");
  d = test::reference_tractor();
  d.clutch.capacity = -1.0;
  EXPECT_EQ(message(d), "vehicle 'vehicle': clutch capacity must not be negative");
  d = test::reference_tractor();
  d.gearbox.gears[2].ratio = -3.0;
  EXPECT_EQ(message(d), "vehicle 'vehicle': gear '1' needs a positive ratio (forward) or a negative one (reverse)");
}

}  // namespace
}  // namespace hudsim::physics::vehicle
