#include "physics/vehicle/vehicle_driveline.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/LU>

namespace hudsim::physics::vehicle {

namespace {
double sign(double v) { return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0); }
void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}
}  // namespace

Driveline::Driveline(const dsl::VehicleDesc& desc, double engine_inertia, const std::string& where) {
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

  auto wheel_named = [&](const std::string& n) {
    for (std::size_t i = 0; i < desc.wheels.size(); ++i)
      if (desc.wheels[i].name == n) return static_cast<int>(i);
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

  const std::size_t wheels = desc.wheels.size();
  shafts_ = 3 + static_cast<int>(wheels);
  inertia_.resize(shafts_);
  inertia_(0) = engine_inertia;
  inertia_(1) = desc.clutch.input_inertia;
  inertia_(2) = desc.gearbox.output_inertia;
  for (std::size_t i = 0; i < wheels; ++i) inertia_(3 + static_cast<int>(i)) = desc.wheels[i].inertia;
  inv_inertia_ = inertia_.cwiseInverse();
  for (const auto& w : desc.wheels) {
    brake_torque_.push_back(w.brake_torque);
    parking_torque_.push_back(w.parking_torque);
  }

  devices_.assign(2 + wheels, Device{});
  devices_[kClutch].locked = true;
  for (std::size_t i = 0; i < wheels; ++i) devices_[kFirstWheel + i].locked = true;
  P_.resize(shafts_, shafts_);
  rows_.resize(0, shafts_);
  rebuild_projection();
}

// ---------------------------------------------------------------------------------------------
// Set-up and readings

double Driveline::ground_speed(std::span<const double> s, std::span<const double> radius) const {
  for (const auto& ax : axles_) {
    if (ax.drive != dsl::AxleDesc::Drive::always) continue;
    return 0.5 * (s[static_cast<std::size_t>(3 + ax.left)] * radius[static_cast<std::size_t>(ax.left)] +
                  s[static_cast<std::size_t>(3 + ax.right)] * radius[static_cast<std::size_t>(ax.right)]);
  }
  return 0.0;
}

void Driveline::initial_speeds(std::span<double> s, double engine_speed) const {
  s[0] = engine_speed;
  s[1] = engine_speed;  // clutch engaged, neutral
  double out_speed = 0.0;
  for (const auto& ax : axles_)
    if (ax.drive == dsl::AxleDesc::Drive::always) out_speed = ax.final_drive * s[static_cast<std::size_t>(3 + ax.left)];
  s[2] = out_speed;
}

void Driveline::set_wheels_resting(bool resting) {
  for (std::size_t w = 0; w + kFirstWheel < devices_.size(); ++w) devices_[kFirstWheel + w].locked = resting;
  rebuild_projection();
}

// ---------------------------------------------------------------------------------------------
// Constraints

void Driveline::device_row(int d, RowMat& A, int r) const {
  if (d == kClutch) {
    A(r, 0) = 1.0;
    A(r, 1) = -1.0;
  } else if (d == kEngine) {
    A(r, 0) = 1.0;
  } else {
    A(r, 3 + d - kFirstWheel) = 1.0;
  }
}

double Driveline::relative_speed(int d, std::span<const double> s) const {
  if (d == kClutch) return s[0] - s[1];
  if (d == kEngine) return s[0];
  return s[static_cast<std::size_t>(3 + d - kFirstWheel)];
}

int Driveline::locked_count() const {
  return static_cast<int>(std::count_if(devices_.begin(), devices_.end(), [](const Device& v) { return v.locked; }));
}

void Driveline::build_rows(RowMat& A) const {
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

void Driveline::rebuild_projection() {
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

void Driveline::project(std::span<double> x, DrivelineHost& host) const {
  // s+ = s - M A^T (A M A^T)^+ A s, written with the projector: s+ = P J s.
  ShaftVec s(shafts_);
  for (int i = 0; i < shafts_; ++i) s(i) = x[static_cast<std::size_t>(i)];
  const ShaftVec js = inertia_.cwiseProduct(s);
  const ShaftVec sp = P_ * js;
  for (int i = 0; i < shafts_; ++i) x[static_cast<std::size_t>(i)] = sp(i);
  host.speeds_jumped(s, sp);
}

void Driveline::constraint_torques(const RowMat& A, const ShaftVec& tau, RowVec& lambda) const {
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
// Discrete updates

bool Driveline::select(const ActuatorInputs& in, double h) {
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
  return changed;
}

void Driveline::set_capacities(const ActuatorInputs& in, bool engine_running, double engine_static_friction,
                               std::span<const double> wheel_resistance) {
  devices_[kClutch].capacity = clutch_capacity_ * std::clamp(1.0 - in.clutch, 0.0, 1.0);
  devices_[kEngine].capacity = engine_static_friction;  // the Coulomb part of the engine friction
  devices_[kEngine].locked = devices_[kEngine].locked && !engine_running;
  for (std::size_t w = 0; w < brake_torque_.size(); ++w) {
    const double brake = std::clamp(in.brake, 0.0, 1.0) * brake_torque_[w] + (in.parking_brake ? parking_torque_[w] : 0.0);
    devices_[kFirstWheel + w].capacity = brake + wheel_resistance[w];
  }
}

// Locks device d if the constraint torque it would carry under tau is within its capacity
// (projecting the speeds onto the new constraints); otherwise it slips against that torque.
void Driveline::try_stick(int d, const ShaftVec& tau, std::span<double> x, DrivelineHost& host) {
  Device& dev = devices_[static_cast<std::size_t>(d)];
  dev.locked = true;
  RowMat A;
  build_rows(A);
  RowVec lambda;
  constraint_torques(A, tau, lambda);
  // This device's row is among the device rows at the end, in device order.
  int row = static_cast<int>(A.rows()) - locked_count();
  for (int k = 0; k < d; ++k) row += devices_[static_cast<std::size_t>(k)].locked ? 1 : 0;
  if (std::abs(lambda(row)) <= dev.capacity) {
    rebuild_projection();
    project(x, host);
    dev.dir = 0.0;
  } else {
    dev.locked = false;
    dev.dir = -sign(lambda(row));
  }
}

void Driveline::begin_step_devices(bool changed, bool engine_running, std::span<double> x, DrivelineHost& host) {
  for (auto& d : devices_)
    if (d.locked && d.capacity <= 0.0) {
      d.locked = false;
      changed = true;
    }
  if (changed) {
    rebuild_projection();
    project(x, host);
  }
  // Slip directions for the step; devices at rest try to stick.
  ShaftVec tau;
  bool tau_ready = false;
  for (int d = 0; d < static_cast<int>(devices_.size()); ++d) {
    Device& dev = devices_[static_cast<std::size_t>(d)];
    if (dev.locked) continue;
    const double rel = relative_speed(d, x);
    if (std::abs(rel) >= eps_ || dev.capacity <= 0.0 || (d == kEngine && engine_running)) {
      dev.dir = sign(rel);
      continue;
    }
    if (!tau_ready) {
      host.shaft_torques(tau);
      tau_ready = true;
    }
    try_stick(d, tau, x, host);
  }
}

void Driveline::end_step_devices(const ShaftVec& tau, bool engine_running, std::span<double> x, DrivelineHost& host) {
  // A locked device whose constraint torque exceeds its capacity starts to slip (worst first).
  bool changed = false;
  for (int pass = 0; pass < static_cast<int>(devices_.size()); ++pass) {
    RowMat A;
    build_rows(A);
    RowVec lambda;
    constraint_torques(A, tau, lambda);
    const int first = static_cast<int>(A.rows()) - locked_count();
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
    if (d == kEngine && engine_running) continue;
    const double rel = relative_speed(d, x);
    const bool crossed = dev.dir != 0.0 && rel * dev.dir <= 0.0;
    if (!crossed && std::abs(rel) >= eps_) continue;
    try_stick(d, tau, x, host);
  }
  // Keep the speeds on the constraints (removes round-off drift).
  project(x, host);
  for (int d = 0; d < static_cast<int>(devices_.size()); ++d) {
    Device& dev = devices_[static_cast<std::size_t>(d)];
    if (!dev.locked && std::abs(relative_speed(d, x)) >= eps_) dev.dir = sign(relative_speed(d, x));
  }
}

// ---------------------------------------------------------------------------------------------
// Dynamics

void Driveline::add_slip_torques(ShaftVec& tau) const {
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

void Driveline::accelerations(const ShaftVec& tau, const ShaftVec& damping, double h, ShaftVec& sdot) const {
  sdot = P_ * tau;
  if (h > 0.0 && damping.maxCoeff() > 0.0) {  // only stiff wheels (h c > J) need the solve
    ShaftMat A = ShaftMat::Identity(shafts_, shafts_);
    A.noalias() += h * P_ * damping.asDiagonal();
    sdot = A.partialPivLu().solve(sdot);
  }
}

}  // namespace hudsim::physics::vehicle
