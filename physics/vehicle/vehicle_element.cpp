#include "physics/vehicle/vehicle_element.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <fmt/format.h>

namespace hudsim::physics::vehicle {

namespace {

double sign(double v) { return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0); }

Vec3 to_vec(const std::array<double, 3>& a) { return Vec3(a[0], a[1], a[2]); }

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}

const ActuatorInputs& inputs_of(const ElementContext& ctx) {
  static const ActuatorInputs kNone{};
  return ctx.inputs ? *ctx.inputs : kNone;
}

}  // namespace

VehicleElement::VehicleElement(const dsl::VehicleDesc& desc, const Terrain& terrain,
                               const std::function<BodyIndex(const std::string&)>& resolve, std::string name)
    : name_(std::move(name)), terrain_(terrain) {
  const std::string where = "vehicle '" + name_ + "'";
  require(!desc.wheels.empty(), where + ": no wheels");
  require(desc.wheels.size() <= static_cast<std::size_t>(kMaxWheels),
          fmt::format("{}: at most {} wheels, got {}", where, kMaxWheels, desc.wheels.size()));
  chassis_ = resolve(desc.chassis);
  crank_axis_B_ = to_vec(desc.crank_axis);
  require(crank_axis_B_.norm() > 0.0, where + ": crank axis is zero");
  crank_axis_B_.normalize();

  // Engine.
  const auto& e = desc.engine;
  full_load_ = Table1(e.full_load_torque, where + ": engine full-load torque");
  if (!e.throttle_map.x.empty()) throttle_map_ = Table1(e.throttle_map, where + ": engine throttle map");
  require(e.inertia > 0.0, where + ": engine inertia must be positive");
  require(e.friction_static >= 0.0 && e.friction_viscous >= 0.0 && e.friction_quadratic >= 0.0,
          where + ": engine friction must not be negative");
  require(e.idle_speed > 0.0 && e.rev_limit > e.idle_speed && e.rev_limit_band > 0.0,
          where + ": engine needs 0 < idle speed < rev limit and a positive rev-limit band");
  require(e.stall_speed >= 0.0 && e.stall_speed < e.idle_speed && e.start_speed >= e.stall_speed,
          where + ": engine needs stall speed <= start speed and stall speed < idle speed");
  engine_f0_ = e.friction_static;
  engine_f1_ = e.friction_viscous;
  engine_f2_ = e.friction_quadratic;
  idle_speed_ = e.idle_speed;
  idle_gain_ = e.idle_gain;
  rev_limit_ = e.rev_limit;
  rev_band_ = e.rev_limit_band;
  stall_speed_ = e.stall_speed;
  start_speed_ = e.start_speed;
  starter_torque_ = e.starter_torque;

  // Fuel.
  const auto& f = desc.fuel;
  require(f.tank_capacity > 0.0 && f.density > 0.0, where + ": fuel tank capacity and density must be positive");
  require(f.initial_level >= 0.0 && f.initial_level <= 1.0, where + ": initial fuel level must be in 0..1");
  require(f.bsfc.x.empty() != f.fuel_rate.x.empty(), where + ": give exactly one of a BSFC map and a fuel-rate map");
  if (!f.bsfc.x.empty()) bsfc_ = Table2(f.bsfc, where + ": BSFC map");
  if (!f.fuel_rate.x.empty()) fuel_map_ = Table2(f.fuel_rate, where + ": fuel-rate map");
  tank_capacity_ = f.tank_capacity;
  fuel_density_ = f.density;
  initial_fuel_ = f.initial_level * f.tank_capacity * f.density;

  // Clutch and gearbox.
  require(desc.clutch.capacity >= 0.0, where + ": clutch capacity must not be negative");
  require(desc.clutch.input_inertia > 0.0 && desc.gearbox.output_inertia > 0.0,
          where + ": clutch input and gearbox output inertias must be positive");
  require(desc.gearbox.shift_time >= 0.0, where + ": shift time must not be negative");
  clutch_capacity_ = desc.clutch.capacity;
  shift_time_ = desc.gearbox.shift_time;
  neutral_index_ = -1;
  for (const auto& g : desc.gearbox.gears) {
    require(std::isfinite(g.ratio), where + ": gear '" + g.name + "' ratio is not finite");
    if (g.number == 0) {
      require(g.ratio == 0.0, where + ": neutral must have ratio 0");
      neutral_index_ = static_cast<int>(gears_.size());
    } else {
      require(g.number > 0 ? g.ratio > 0.0 : g.ratio < 0.0,
              where + ": gear '" + g.name + "' needs a positive ratio (forward) or a negative one (reverse)");
    }
    for (const auto& other : gears_) require(other.number != g.number, where + ": gear number repeated");
    gears_.push_back({g.number, g.ratio});
  }
  require(neutral_index_ >= 0, where + ": the gear list has no neutral");
  gear_engaged_ = gear_target_ = neutral_index_;

  // Wheels.
  for (const auto& w : desc.wheels) {
    const std::string ww = where + ": wheel '" + w.name + "'";
    Wheel wh;
    wh.name = w.name;
    wh.body = resolve(w.body);
    require(wh.body.valid() && wh.body.value != 0, ww + ": the carrier must be a moving body");
    wh.p_BC_B = to_vec(w.center);
    wh.a_B = to_vec(w.axis);
    require(wh.a_B.norm() > 0.0, ww + ": spin axis is zero");
    wh.a_B.normalize();
    require(w.radius > 0.0 && w.width >= 0.0 && w.inertia > 0.0 && w.discs >= 1,
            ww + ": radius, inertia and disc count must be positive, width not negative");
    require(w.vertical_stiffness > 0.0 && w.vertical_damping >= 0.0, ww + ": vertical stiffness must be positive");
    require(w.rolling_resistance >= 0.0 && w.brake_torque >= 0.0 && w.parking_torque >= 0.0,
            ww + ": rolling resistance and brake torques must not be negative");
    require(w.sigma0 > 0.0 && w.sigma1 >= 0.0 && w.sigma2 >= 0.0 && w.mu_c > 0.0 && w.mu_s >= w.mu_c && w.v_s > 0.0 &&
                w.contact_length > 0.0 && w.lateral_stiffness_scale > 0.0,
            ww + ": LuGre needs sigma0 > 0, sigma1, sigma2 >= 0, 0 < mu_c <= mu_s, v_s > 0, L > 0");
    wh.radius = w.radius;
    wh.width = w.width;
    wh.inertia = w.inertia;
    wh.discs = w.discs;
    wh.k_disc = w.vertical_stiffness / w.discs;
    wh.c_disc = w.vertical_damping / w.discs;
    wh.rolling_resistance = w.rolling_resistance;
    wh.brake_torque = w.brake_torque;
    wh.parking_torque = w.parking_torque;
    wh.lugre.sigma0 = w.sigma0;
    wh.lugre.sigma0_lateral = w.sigma0 * w.lateral_stiffness_scale;
    wh.lugre.sigma1 = w.sigma1;
    wh.lugre.sigma2 = w.sigma2;
    wh.lugre.mu_c = w.mu_c;
    wh.lugre.mu_s = w.mu_s;
    wh.lugre.v_s = w.v_s;
    wh.lugre.kappa = w.kappa < 0.0 ? 2.0 / w.contact_length : w.kappa;
    for (const auto& other : wheels_) require(other.name != w.name, ww + ": name repeated");
    wheels_.push_back(wh);
  }
  auto wheel_named = [&](const std::string& n) {
    for (std::size_t i = 0; i < wheels_.size(); ++i)
      if (wheels_[i].name == n) return static_cast<int>(i);
    throw std::invalid_argument(where + ": axle names an unknown wheel '" + n + "'");
  };
  require(desc.axles.size() <= 4, where + ": at most 4 axles");
  for (const auto& a : desc.axles) {
    require(a.final_drive > 0.0, where + ": axle '" + a.name + "' final drive must be positive");
    Axle ax{wheel_named(a.left), wheel_named(a.right), a.drive, a.final_drive, a.lockable};
    require(ax.left != ax.right, where + ": axle '" + a.name + "' uses one wheel twice");
    axles_.push_back(ax);
  }
  require(desc.shaft_speed_epsilon > 0.0, where + ": shaft speed epsilon must be positive");
  eps_ = desc.shaft_speed_epsilon;

  shafts_ = 3 + static_cast<int>(wheels_.size());
  inertia_.resize(shafts_);
  inertia_(0) = e.inertia;
  inertia_(1) = desc.clutch.input_inertia;
  inertia_(2) = desc.gearbox.output_inertia;
  for (std::size_t i = 0; i < wheels_.size(); ++i) inertia_(3 + static_cast<int>(i)) = wheels_[i].inertia;
  inv_inertia_ = inertia_.cwiseInverse();

  devices_.assign(2 + wheels_.size(), Device{});
  devices_[kClutch].locked = true;
  for (std::size_t i = 0; i < wheels_.size(); ++i) devices_[kFirstWheel + i].locked = true;
  P_.resize(shafts_, shafts_);
  rows_.resize(0, shafts_);
  tau_last_ = ShaftVec::Zero(shafts_);
  rebuild_projection();
}

// ---------------------------------------------------------------------------------------------
// Engine and fuel

double VehicleElement::engine_fuel_command(double throttle, double omega_e) const {
  const double pedal = std::clamp(throttle, 0.0, 1.0);
  const double u_pedal = throttle_map_.empty() ? pedal : std::clamp(throttle_map_(pedal), 0.0, 1.0);
  const double u_idle = std::clamp(idle_gain_ * (idle_speed_ - omega_e), 0.0, 1.0);
  const double limiter = std::clamp((rev_limit_ - omega_e) / rev_band_, 0.0, 1.0);
  return std::max(u_pedal, u_idle) * limiter;
}

double VehicleElement::engine_friction_torque(double omega_e) const {
  return engine_f1_ * omega_e + engine_f2_ * omega_e * std::abs(omega_e);
}

double VehicleElement::fuel_rate(double omega_e, double u, double indicated_torque) const {
  if (!fuel_map_.empty()) return fuel_map_(omega_e, u);
  const double power = std::max(indicated_torque, 0.0) * std::max(omega_e, 0.0);
  return bsfc_(omega_e, indicated_torque) * power;
}

// ---------------------------------------------------------------------------------------------
// Tires

TireEval VehicleElement::evaluate_tire(int w, const ElementContext& ctx, double omega, double z_x, double z_y,
                                       double h) const {
  const Wheel& wh = wheels_[static_cast<std::size_t>(w)];
  const BodyKinematics& B = ctx.bodies[static_cast<std::size_t>(wh.body.value)];
  const Vec3 p_WW = B.point_position(wh.p_BC_B);  // wheel centre
  const Vec3 a_W = B.R_WB * wh.a_B;
  TireEval out;
  Vec3 sum_p = Vec3::Zero(), sum_n = Vec3::Zero();
  // Direction from the discs' centres to their lowest points: in the wheel plane, against the
  // ground normal under the wheel centre (one query per wheel).
  const Vec3 n0 = terrain_.normal(p_WW.x(), p_WW.y());
  Vec3 d = -(n0 - n0.dot(a_W) * a_W);
  const double dn = d.norm();
  if (dn >= 1e-6) d /= dn;
  for (int j = 0; j < wh.discs && dn >= 1e-6; ++j) {  // dn < 1e-6: the wheel lies flat, no rolling contact
    const double s = wh.discs == 1 ? 0.0 : wh.width * ((j + 0.5) / wh.discs - 0.5);
    const Vec3 p_WL = p_WW + s * a_W + wh.radius * d;  // lowest point of disc j
    double ground;
    Vec3 n;
    terrain_.sample(p_WL.x(), p_WL.y(), ground, n);
    const double penetration = (ground - p_WL.z()) * n.z();
    if (penetration <= 0.0) continue;
    const double rate = -n.dot(B.point_velocity(p_WL));
    const double fn = wh.k_disc * penetration + wh.c_disc * rate;
    if (fn <= 0.0) continue;
    out.normal_force += fn;
    sum_p += fn * (p_WL + penetration * n);
    sum_n += fn * n;
  }
  out.zdot_x = out.zdot_y = 0.0;
  if (out.normal_force <= 0.0) {
    // Airborne: the bristles relax with a 20 ms time constant (implicit in h).
    constexpr double kRelax = 50.0;
    out.zdot_x = -kRelax * z_x / (1.0 + h * kRelax);
    out.zdot_y = -kRelax * z_y / (1.0 + h * kRelax);
    out.normal_force = 0.0;
    out.radius = wh.radius;
    return out;
  }
  const double fn = out.normal_force;
  out.p_WC = sum_p / fn;
  out.n_W = sum_n.normalized();
  out.ex_W = a_W.cross(out.n_W).normalized();
  out.ey_W = out.n_W.cross(out.ex_W);
  const Vec3 r_WC = out.p_WC - p_WW;  // from the wheel centre to the contact point
  out.radius = (r_WC - r_WC.dot(a_W) * a_W).norm();
  const Vec3 v_carrier = B.point_velocity(out.p_WC);
  const Vec3 v_tread = v_carrier + omega * a_W.cross(r_WC);
  out.v_x = out.ex_W.dot(v_carrier);
  out.vr_x = -out.ex_W.dot(v_tread);
  out.vr_y = -out.ey_W.dot(v_tread);
  const SurfaceMaterial m = terrain_.material(out.p_WC.x(), out.p_WC.y());
  out.friction = m.friction;
  out.rolling_resistance = m.rolling_resistance;
  const LuGreOutput l =
      lugre_evaluate(wh.lugre, {out.vr_x, out.vr_y, out.radius * std::abs(omega), m.friction}, z_x, z_y, h);
  out.zdot_x = l.zdot_x;
  out.zdot_y = l.zdot_y;
  out.fx = l.mu_x * fn;
  out.fy = l.mu_y * fn;
  out.f_W = fn * out.n_W + out.fx * out.ex_W + out.fy * out.ey_W;
  out.spin_torque = a_W.dot(r_WC.cross(out.f_W));
  out.damping = out.radius * out.radius * (wh.lugre.sigma1 / (1.0 + h * l.a) + wh.lugre.sigma2) * fn;
  return out;
}

// ---------------------------------------------------------------------------------------------
// Driveline constraints

void VehicleElement::device_row(int d, RowMat& A, int r) const {
  if (d == kClutch) {
    A(r, 0) = 1.0;
    A(r, 1) = -1.0;
  } else if (d == kEngine) {
    A(r, 0) = 1.0;
  } else {
    A(r, 3 + d - kFirstWheel) = 1.0;
  }
}

double VehicleElement::relative_speed(int d, std::span<const double> x) const {
  if (d == kClutch) return x[0] - x[1];
  if (d == kEngine) return x[0];
  return x[static_cast<std::size_t>(3 + d - kFirstWheel)];
}

void VehicleElement::build_rows(RowMat& A) const {
  A.setZero(kMaxRows, shafts_);
  int r = 0;
  const double ig = gears_[static_cast<std::size_t>(gear_engaged_)].ratio;
  if (ig != 0.0) {
    A(r, 1) = 1.0;
    A(r, 2) = -ig;
    ++r;
  }
  for (const auto& ax : axles_) {
    const bool driven = ax.drive == dsl::AxleDesc::Drive::always ||
                        (ax.drive == dsl::AxleDesc::Drive::four_wheel_drive && four_wd_);
    if (driven) {
      A(r, 2) = 1.0;
      A(r, 3 + ax.left) = -0.5 * ax.final_drive;
      A(r, 3 + ax.right) = -0.5 * ax.final_drive;
      ++r;
    }
    if (diff_lock_ && ax.lockable) {
      A(r, 3 + ax.left) = 1.0;
      A(r, 3 + ax.right) = -1.0;
      ++r;
    }
  }
  for (int d = 0; d < static_cast<int>(devices_.size()); ++d) {
    if (!devices_[static_cast<std::size_t>(d)].locked) continue;
    device_row(d, A, r);
    ++r;
  }
  A.conservativeResize(r, shafts_);
}

void VehicleElement::rebuild_projection() {
  build_rows(rows_);
  // Gram-Schmidt of the rows in the metric M = J^-1; dependent rows (redundant locks) drop out.
  RowMat Q(rows_.rows(), shafts_);
  int q = 0;
  for (int r = 0; r < rows_.rows(); ++r) {
    Eigen::Matrix<double, 1, Eigen::Dynamic, Eigen::RowMajor, 1, kMaxShafts> v = rows_.row(r);
    const double n0 = v.cwiseProduct(v).dot(inv_inertia_.transpose());
    for (int k = 0; k < q; ++k) v -= (v.cwiseProduct(inv_inertia_.transpose()).dot(Q.row(k))) * Q.row(k);
    const double n1 = v.cwiseProduct(v).dot(inv_inertia_.transpose());
    if (n1 <= 1e-18 * n0 || n1 <= 0.0) continue;
    Q.row(q++) = v / std::sqrt(n1);
  }
  Q.conservativeResize(q, shafts_);
  P_ = inv_inertia_.asDiagonal();
  for (int k = 0; k < q; ++k) {
    const ShaftVec mq = inv_inertia_.cwiseProduct(Q.row(k).transpose());
    P_.noalias() -= mq * mq.transpose();
  }
}

void VehicleElement::project_speeds(const ElementContext& ctx, std::span<double> x, Impulses& impulses) const {
  // s+ = s - M A^T (A M A^T)^+ A s, written with the projector: s+ = P J s.
  ShaftVec s(shafts_);
  for (int i = 0; i < shafts_; ++i) s(i) = x[static_cast<std::size_t>(i)];
  const ShaftVec js = inertia_.cwiseProduct(s);
  const ShaftVec sp = P_ * js;
  for (int i = 0; i < shafts_; ++i) x[static_cast<std::size_t>(i)] = sp(i);
  // The jump conserves the shafts' momentum along the constraints, not the angular momentum
  // vector (shafts on different axes); the housings take the difference as an angular impulse,
  // applied as a constant torque over the next integration step.
  const BodyKinematics& C = ctx.bodies[static_cast<std::size_t>(chassis_.value)];
  const Vec3 crank_W = C.R_WB * crank_axis_B_;
  for (int i = 0; i < 3; ++i) impulses.chassis -= inertia_(i) * (sp(i) - s(i)) * crank_W;
  for (int w = 0; w < static_cast<int>(wheels_.size()); ++w) {
    const Wheel& wh = wheels_[static_cast<std::size_t>(w)];
    const Vec3 a_W = ctx.bodies[static_cast<std::size_t>(wh.body.value)].R_WB * wh.a_B;
    impulses.wheel[static_cast<std::size_t>(w)] -= wh.inertia * (sp(3 + w) - s(3 + w)) * a_W;
  }
}

void VehicleElement::constraint_torques(const RowMat& A, const ShaftVec& tau, RowVec& lambda) const {
  const int m = static_cast<int>(A.rows());
  lambda.setZero(m);
  if (m == 0) return;
  RowSq B = A * inv_inertia_.asDiagonal() * A.transpose();
  const double reg = 1e-10 * std::max(B.trace() / m, 1e-30);
  B.diagonal().array() += reg;  // Tikhonov: a near min-norm split among redundant rows
  const RowVec rhs = -(A * inv_inertia_.cwiseProduct(tau));
  lambda = B.ldlt().solve(rhs);
}

// ---------------------------------------------------------------------------------------------
// Torques on the shafts

void VehicleElement::shaft_torques(const ElementContext& ctx, std::span<const double> x, ShaftVec& tau,
                                   ShaftVec& damping, std::array<TireEval, kMaxWheels>* tires) const {
  const ActuatorInputs& in = inputs_of(ctx);
  tau.setZero(shafts_);
  damping.setZero(shafts_);
  const double we = x[0];
  // Engine: combustion (governed fuel command times the full-load curve) minus friction and the
  // consumers' load (hydraulic pump), plus the starter while cranking.
  const double u = running_ ? engine_fuel_command(in.throttle, we) : 0.0;
  tau(0) = engine_indicated_torque(u, we) - engine_friction_torque(we);
  if (ctx.coupling) tau(0) -= ctx.coupling->engine_load_torque;
  if (crank_ && !running_) tau(0) += starter_torque_;
  // Tires.
  for (int w = 0; w < static_cast<int>(wheels_.size()); ++w) {
    const int sh = 3 + w;
    const std::size_t zi = static_cast<std::size_t>(shafts_ + 2 * w);
    const TireEval t = evaluate_tire(w, ctx, x[static_cast<std::size_t>(sh)], x[zi], x[zi + 1], h_);
    tau(sh) += t.spin_torque;
    // Only the damping beyond what an explicit step handles (h c / J > 1) is taken implicitly;
    // with it the wheel behaves as if its inertia were max(J, h c) during transients.
    damping(sh) = std::max(0.0, t.damping - wheels_[static_cast<std::size_t>(w)].inertia / h_);
    if (tires) (*tires)[static_cast<std::size_t>(w)] = t;
  }
  // Slipping friction devices: capacity against the (frozen) slip direction.
  for (int d = 0; d < static_cast<int>(devices_.size()); ++d) {
    const Device& dev = devices_[static_cast<std::size_t>(d)];
    if (dev.locked || dev.dir == 0.0) continue;
    const double t = dev.capacity * dev.dir;
    if (d == kClutch) {
      tau(0) -= t;
      tau(1) += t;
    } else if (d == kEngine) {
      tau(0) -= t;
    } else {
      tau(3 + d - kFirstWheel) -= t;
    }
  }
}

void VehicleElement::evaluate(const ElementContext& ctx, std::span<const double> x, std::span<double> xdot,
                              Loads& loads) {
  std::array<TireEval, kMaxWheels> tires;
  ShaftVec tau, damping;
  shaft_torques(ctx, x, tau, damping, &tires);
  tau_last_ = tau;
  for (std::size_t w = 0; w < wheels_.size(); ++w)
    contact_last_[w] = {tires[w].normal_force, tires[w].radius, tires[w].rolling_resistance};
  have_last_ = true;
  // Shaft accelerations, linearly implicit in the tire damping: (I + h P C) sdot = P tau.
  ShaftVec sdot = P_ * tau;
  if (h_ > 0.0 && damping.maxCoeff() > 0.0) {  // only stiff wheels (h c > J) need the solve
    ShaftMat A = ShaftMat::Identity(shafts_, shafts_);
    A.noalias() += h_ * P_ * damping.asDiagonal();
    sdot = A.partialPivLu().solve(sdot);
  }
  for (int i = 0; i < shafts_; ++i) xdot[static_cast<std::size_t>(i)] = sdot(i);
  for (int w = 0; w < static_cast<int>(wheels_.size()); ++w) {
    const std::size_t zi = static_cast<std::size_t>(shafts_ + 2 * w);
    xdot[zi] = tires[static_cast<std::size_t>(w)].zdot_x;
    xdot[zi + 1] = tires[static_cast<std::size_t>(w)].zdot_y;
  }
  // Fuel.
  const ActuatorInputs& in = inputs_of(ctx);
  const std::size_t fi = static_cast<std::size_t>(fuel_index());
  double rate = 0.0;
  if (running_ && x[fi] > 0.0) {
    const double u = engine_fuel_command(in.throttle, x[0]);
    rate = fuel_rate(x[0], u, engine_indicated_torque(u, x[0]));
  }
  xdot[fi] = -rate;

  // Loads: contact forces on the carriers; every shaft's housing takes -J (sdot a + s w x a).
  for (int w = 0; w < static_cast<int>(wheels_.size()); ++w) {
    const Wheel& wh = wheels_[static_cast<std::size_t>(w)];
    const TireEval& t = tires[static_cast<std::size_t>(w)];
    const BodyKinematics& B = ctx.bodies[static_cast<std::size_t>(wh.body.value)];
    if (t.normal_force > 0.0) loads.add_force_at(wh.body, t.f_W, t.p_WC);
    const Vec3 a_W = B.R_WB * wh.a_B;
    const double s = x[static_cast<std::size_t>(3 + w)];
    loads.add_torque(wh.body, -wh.inertia * (sdot(3 + w) * a_W + s * B.w_WB.cross(a_W)));
    if (h_ > 0.0) loads.add_torque(wh.body, impulse_now_.wheel[static_cast<std::size_t>(w)] / h_);
  }
  {
    const BodyKinematics& C = ctx.bodies[static_cast<std::size_t>(chassis_.value)];
    const Vec3 a_W = C.R_WB * crank_axis_B_;
    Vec3 t_W = Vec3::Zero();
    for (int i = 0; i < 3; ++i) t_W -= inertia_(i) * (sdot(i) * a_W + x[static_cast<std::size_t>(i)] * C.w_WB.cross(a_W));
    if (h_ > 0.0) t_W += impulse_now_.chassis / h_;
    if (chassis_.value != 0) loads.add_torque(chassis_, t_W);
  }
  if (ctx.coupling) {
    ctx.coupling->engine_speed = x[0];
    ctx.coupling->engine_load_torque = 0.0;  // consumed: consumers add theirs again before the next evaluation
  }
}

// ---------------------------------------------------------------------------------------------
// Discrete events

void VehicleElement::update_capacities(const ElementContext& ctx, std::span<const double> x) {
  const ActuatorInputs& in = inputs_of(ctx);
  devices_[kClutch].capacity = clutch_capacity_ * std::clamp(1.0 - in.clutch, 0.0, 1.0);
  devices_[kEngine].capacity = engine_f0_;  // the Coulomb part of the engine friction
  devices_[kEngine].locked = devices_[kEngine].locked && !running_;
  // Rolling resistance from the last evaluation's contact (the final integrator stage).
  if (!have_last_) {
    for (int w = 0; w < static_cast<int>(wheels_.size()); ++w) {
      const std::size_t zi = static_cast<std::size_t>(shafts_ + 2 * w);
      const TireEval t = evaluate_tire(w, ctx, x[static_cast<std::size_t>(3 + w)], x[zi], x[zi + 1], h_);
      contact_last_[static_cast<std::size_t>(w)] = {t.normal_force, t.radius, t.rolling_resistance};
    }
  }
  for (int w = 0; w < static_cast<int>(wheels_.size()); ++w) {
    const Wheel& wh = wheels_[static_cast<std::size_t>(w)];
    const Contact& c = contact_last_[static_cast<std::size_t>(w)];
    const double brake = std::clamp(in.brake, 0.0, 1.0) * wh.brake_torque + (in.parking_brake ? wh.parking_torque : 0.0);
    devices_[static_cast<std::size_t>(kFirstWheel + w)].capacity =
        brake + wh.rolling_resistance * c.rolling_resistance * c.normal_force * c.radius;
  }
}

void VehicleElement::begin_step(const ElementContext& ctx, double h, std::span<double> x) {
  h_ = h;
  const ActuatorInputs& in = inputs_of(ctx);
  impulse_now_ = impulse_next_;  // impulses of the last end_step act over this step
  impulse_next_ = Impulses{};
  bool changed = false;
  // Gear requests: disengage at once, engage the requested gear after the shift time.
  int requested = gear_target_;
  for (int g = 0; g < static_cast<int>(gears_.size()); ++g)
    if (gears_[static_cast<std::size_t>(g)].number == in.gear) requested = g;
  if (requested != gear_target_) {
    gear_target_ = requested;
    if (gear_engaged_ != neutral_index_) {
      gear_engaged_ = neutral_index_;
      changed = true;
    }
    shift_timer_ = shift_time_;
  }
  bool engaging = false;
  if (gear_engaged_ != gear_target_) {
    shift_timer_ -= h;
    if (shift_timer_ <= 0.0) {
      gear_engaged_ = gear_target_;
      engaging = changed = true;
    }
  }
  if (in.diff_lock != diff_lock_ || in.four_wheel_drive != four_wd_) {
    diff_lock_ = in.diff_lock;
    four_wd_ = in.four_wheel_drive;
    changed = true;
  }
  if (engaging && devices_[kClutch].locked) {
    // The synchroniser matches the gearbox input to the output; the clutch slips to the engine.
    devices_[kClutch].locked = false;
  }
  update_capacities(ctx, x);
  for (auto& d : devices_)
    if (d.locked && d.capacity <= 0.0) {
      d.locked = false;
      changed = true;
    }
  if (changed) {
    rebuild_projection();
    project_speeds(ctx, x, impulse_now_);
  }
  // Slip directions for the step; devices at rest try to stick.
  ShaftVec tau, damping;
  bool tau_ready = false;
  for (int d = 0; d < static_cast<int>(devices_.size()); ++d) {
    Device& dev = devices_[static_cast<std::size_t>(d)];
    if (dev.locked) continue;
    const double rel = relative_speed(d, x);
    if (std::abs(rel) >= eps_ || dev.capacity <= 0.0 || (d == kEngine && running_)) {
      dev.dir = sign(rel);
      continue;
    }
    if (!tau_ready) {
      shaft_torques(ctx, x, tau, damping, nullptr);
      tau_ready = true;
    }
    dev.locked = true;
    RowMat A;
    build_rows(A);
    RowVec lambda;
    constraint_torques(A, tau, lambda);
    // This device's row is the last locked row of its kind; find it by matching.
    int row = -1, count = 0;
    for (int k = 0; k <= d; ++k) count += devices_[static_cast<std::size_t>(k)].locked ? 1 : 0;
    row = static_cast<int>(A.rows()) - static_cast<int>(std::count_if(devices_.begin(), devices_.end(),
                                                                        [](const Device& v) { return v.locked; })) +
          count - 1;
    if (std::abs(lambda(row)) <= dev.capacity) {
      rebuild_projection();
      project_speeds(ctx, x, impulse_now_);
      dev.dir = 0.0;
    } else {
      dev.locked = false;
      dev.dir = -sign(lambda(row));
    }
  }
}

void VehicleElement::end_step(const ElementContext& ctx, double h, std::span<double> x) {
  // A blow-up is recorded (last_error()) and left for the solver's state check to stop the run;
  // the discrete updates are skipped (they would only spread the non-finite values).
  if (!check_finite(x)) return;
  const std::size_t fi = static_cast<std::size_t>(fuel_index());
  // Engine events: out of fuel, stall, start.
  if (x[fi] <= 0.0) {
    x[fi] = 0.0;
    running_ = false;
    crank_ = false;
  }
  if (running_ && x[0] < stall_speed_) running_ = false;
  if (!running_ && crank_ && x[0] >= start_speed_) {
    running_ = true;
    crank_ = false;
  }
  update_capacities(ctx, x);
  // Shaft torques of the last evaluation (the final integrator stage) decide sticking.
  ShaftVec tau = tau_last_;
  if (!have_last_) {
    ShaftVec damping;
    shaft_torques(ctx, x, tau, damping, nullptr);
  }
  // A locked device whose constraint torque exceeds its capacity starts to slip (worst first).
  bool changed = false;
  for (int pass = 0; pass < static_cast<int>(devices_.size()); ++pass) {
    RowMat A;
    build_rows(A);
    RowVec lambda;
    constraint_torques(A, tau, lambda);
    const int first = static_cast<int>(A.rows()) - static_cast<int>(std::count_if(
                          devices_.begin(), devices_.end(), [](const Device& v) { return v.locked; }));
    int worst = -1, row = first;
    double worst_ratio = 1.0, worst_lambda = 0.0;
    for (int d = 0; d < static_cast<int>(devices_.size()); ++d) {
      const Device& dev = devices_[static_cast<std::size_t>(d)];
      if (!dev.locked) continue;
      const double ratio = std::abs(lambda(row)) / std::max(dev.capacity, 1e-300);
      if (ratio > worst_ratio) {
        worst_ratio = ratio;
        worst = d;
        worst_lambda = lambda(row);
      }
      ++row;
    }
    if (worst < 0) break;
    devices_[static_cast<std::size_t>(worst)].locked = false;
    devices_[static_cast<std::size_t>(worst)].dir = -sign(worst_lambda);
    changed = true;
  }
  if (changed) rebuild_projection();
  // A slipping device whose relative speed crossed zero sticks if it can hold.
  for (int d = 0; d < static_cast<int>(devices_.size()); ++d) {
    Device& dev = devices_[static_cast<std::size_t>(d)];
    if (dev.locked || dev.capacity <= 0.0) continue;
    if (d == kEngine && running_) continue;
    const double rel = relative_speed(d, x);
    const bool crossed = dev.dir != 0.0 && rel * dev.dir <= 0.0;
    if (!crossed && std::abs(rel) >= eps_) continue;
    dev.locked = true;
    RowMat A;
    build_rows(A);
    RowVec lambda;
    constraint_torques(A, tau, lambda);
    int row = static_cast<int>(A.rows()) -
              static_cast<int>(std::count_if(devices_.begin(), devices_.end(), [](const Device& v) { return v.locked; }));
    for (int k = 0; k < d; ++k) row += devices_[static_cast<std::size_t>(k)].locked ? 1 : 0;
    if (std::abs(lambda(row)) <= dev.capacity) {
      rebuild_projection();
      project_speeds(ctx, x, impulse_next_);
      dev.dir = 0.0;
      changed = true;
    } else {
      dev.locked = false;
      dev.dir = -sign(lambda(row));
    }
  }
  // Keep the speeds on the constraints (removes round-off drift).
  project_speeds(ctx, x, impulse_next_);
  for (int d = 0; d < static_cast<int>(devices_.size()); ++d) {
    Device& dev = devices_[static_cast<std::size_t>(d)];
    if (!dev.locked && std::abs(relative_speed(d, x)) >= eps_) dev.dir = sign(relative_speed(d, x));
  }
}

bool VehicleElement::check_finite(std::span<const double> x) {
  for (int i = 0; i < static_cast<int>(x.size()); ++i) {
    if (std::isfinite(x[static_cast<std::size_t>(i)])) continue;
    std::string what;
    if (i == 0) what = "engine speed";
    else if (i == 1) what = "clutch disc speed";
    else if (i == 2) what = "gearbox output speed";
    else if (i < shafts_) what = "wheel '" + wheels_[static_cast<std::size_t>(i - 3)].name + "' speed";
    else if (i < fuel_index()) what = "wheel '" + wheels_[static_cast<std::size_t>((i - shafts_) / 2)].name + "' bristle deflection";
    else what = "fuel mass";
    error_ = fmt::format("{}: {} is not finite (numerical blow-up)", name_, what);
    return false;
  }
  return true;
}

// ---------------------------------------------------------------------------------------------
// Initial state, signals, energy

void VehicleElement::set_initial_speed(double v) {
  initial_speed_ = v;
  for (std::size_t w = 0; w < wheels_.size(); ++w) devices_[kFirstWheel + w].locked = v == 0.0;
  rebuild_projection();
}

void VehicleElement::initial_state(std::span<double> x) const {
  std::fill(x.begin(), x.end(), 0.0);
  x[0] = idle_speed_;
  x[1] = idle_speed_;  // clutch engaged, neutral
  double out_speed = 0.0;
  for (int w = 0; w < static_cast<int>(wheels_.size()); ++w)
    x[static_cast<std::size_t>(3 + w)] = initial_speed_ / wheels_[static_cast<std::size_t>(w)].radius;
  for (const auto& ax : axles_)
    if (ax.drive == dsl::AxleDesc::Drive::always) out_speed = ax.final_drive * x[static_cast<std::size_t>(3 + ax.left)];
  x[2] = out_speed;
  x[static_cast<std::size_t>(fuel_index())] = initial_fuel_;
}

void VehicleElement::describe_signals(std::vector<ElementSignal>& out) const {
  out.push_back({"engine.speed", "rad/s", "engine speed (tachometer; shown in rpm)"});
  out.push_back({"engine.throttle", "1", "throttle pedal 0..1"});
  out.push_back({"engine.fuel_command", "1", "governed fuel command 0..1"});
  out.push_back({"engine.running", "1", "1 running, 0 stopped"});
  out.push_back({"engine.torque", "N m", "net engine torque on the crankshaft"});
  out.push_back({"fuel.level", "1", "fuel in the tank as a fraction of its capacity (shown in %)"});
  out.push_back({"fuel.volume", "m^3", "fuel in the tank (shown in L)"});
  out.push_back({"fuel.rate", "kg/s", "fuel mass flow into the engine"});
  out.push_back({"gear", "1", "engaged gear: -1 reverse, 0 neutral (also while shifting), 1..n"});
  out.push_back({"gear.selected", "1", "gear the driver selected"});
  out.push_back({"clutch.state", "1", "0 stuck (engaged), 1 slipping"});
  out.push_back({"vehicle.speed", "m/s", "speedometer: mean driven-axle wheel speed times radius"});
  for (const auto& w : wheels_) {
    const std::string p = "wheel." + w.name;
    out.push_back({p + ".speed", "rad/s", "wheel spin speed"});
    out.push_back({p + ".slip", "1", "longitudinal slip ratio (R omega - v) / max(|R omega|, |v|)"});
    out.push_back({p + ".force_x", "N", "tire longitudinal force"});
    out.push_back({p + ".force_y", "N", "tire lateral force"});
    out.push_back({p + ".force_z", "N", "tire normal force"});
  }
}

void VehicleElement::write_signals(const ElementContext& ctx, std::span<const double> x, std::span<double> out) const {
  const ActuatorInputs& in = inputs_of(ctx);
  std::size_t k = 0;
  const double we = x[0];
  const double u = running_ ? engine_fuel_command(in.throttle, we) : 0.0;
  const std::size_t fi = static_cast<std::size_t>(fuel_index());
  out[k++] = we;
  out[k++] = in.throttle;
  out[k++] = u;
  out[k++] = running_ ? 1.0 : 0.0;
  out[k++] = engine_indicated_torque(u, we) - engine_friction_torque(we) - (we > 0 ? engine_f0_ : 0.0);
  out[k++] = x[fi] / (fuel_density_ * tank_capacity_);
  out[k++] = x[fi] / fuel_density_;
  out[k++] = running_ && x[fi] > 0.0 ? fuel_rate(we, u, engine_indicated_torque(u, we)) : 0.0;
  out[k++] = engaged_gear();
  out[k++] = gears_[static_cast<std::size_t>(gear_target_)].number;
  out[k++] = devices_[kClutch].locked ? 0.0 : 1.0;
  double speed = 0.0;
  for (const auto& ax : axles_) {
    if (ax.drive != dsl::AxleDesc::Drive::always) continue;
    speed = 0.5 * (x[static_cast<std::size_t>(3 + ax.left)] * wheels_[static_cast<std::size_t>(ax.left)].radius +
                   x[static_cast<std::size_t>(3 + ax.right)] * wheels_[static_cast<std::size_t>(ax.right)].radius);
    break;
  }
  out[k++] = speed;
  for (int w = 0; w < static_cast<int>(wheels_.size()); ++w) {
    const std::size_t zi = static_cast<std::size_t>(shafts_ + 2 * w);
    const double omega = x[static_cast<std::size_t>(3 + w)];
    const TireEval t = evaluate_tire(w, ctx, omega, x[zi], x[zi + 1], h_);
    const double rw = t.radius * omega;
    out[k++] = omega;
    out[k++] = (rw - t.v_x) / std::max({std::abs(rw), std::abs(t.v_x), 0.1});
    out[k++] = t.fx;
    out[k++] = t.fy;
    out[k++] = t.normal_force;
  }
}

double VehicleElement::stored_energy(const ElementContext& ctx, std::span<const double> x) const {
  // Kinetic energy of the shafts plus the tires' vertical penalty springs and bristle springs.
  double e = 0.0;
  for (int i = 0; i < shafts_; ++i) e += 0.5 * inertia_(i) * x[static_cast<std::size_t>(i)] * x[static_cast<std::size_t>(i)];
  for (int w = 0; w < static_cast<int>(wheels_.size()); ++w) {
    const Wheel& wh = wheels_[static_cast<std::size_t>(w)];
    const BodyKinematics& B = ctx.bodies[static_cast<std::size_t>(wh.body.value)];
    const Vec3 p_WW = B.point_position(wh.p_BC_B);
    const Vec3 a_W = B.R_WB * wh.a_B;
    double fn = 0.0;
    for (int j = 0; j < wh.discs; ++j) {
      const double s = wh.discs == 1 ? 0.0 : wh.width * ((j + 0.5) / wh.discs - 0.5);
      const Vec3 p_WD = p_WW + s * a_W;
      const Vec3 n0 = terrain_.normal(p_WD.x(), p_WD.y());
      Vec3 d = -(n0 - n0.dot(a_W) * a_W);
      if (d.norm() < 1e-6) continue;
      const Vec3 p_WL = p_WD + wh.radius * d.normalized();
      const double pen = (terrain_.height(p_WL.x(), p_WL.y()) - p_WL.z()) * terrain_.normal(p_WL.x(), p_WL.y()).z();
      if (pen > 0.0) {
        e += 0.5 * wh.k_disc * pen * pen;
        fn += wh.k_disc * pen;
      }
    }
    const std::size_t zi = static_cast<std::size_t>(shafts_ + 2 * w);
    e += 0.5 * fn * (wh.lugre.sigma0 * x[zi] * x[zi] + wh.lugre.sigma0_lateral * x[zi + 1] * x[zi + 1]);
  }
  return e;
}

}  // namespace hudsim::physics::vehicle
