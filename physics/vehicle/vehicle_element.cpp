#include "physics/vehicle/vehicle_element.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace hudsim::physics::vehicle {

namespace {

Vec3 to_vec(const std::array<double, 3>& a) { return Vec3(a[0], a[1], a[2]); }

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}

const ActuatorInputs& inputs_of(const ElementContext& ctx) {
  static const ActuatorInputs kNone{};
  return ctx.inputs ? *ctx.inputs : kNone;
}

}  // namespace

// What the driveline asks for during one discrete update: the shaft torques at the current
// state, and where the housings' impulses of a speed jump go.
class VehicleElement::Host final : public DrivelineHost {
 public:
  Host(const VehicleElement& v, const ElementContext& ctx, std::span<const double> x, Impulses& impulses)
      : v_(v), ctx_(ctx), x_(x), impulses_(impulses) {}
  void shaft_torques(ShaftVec& tau) const override {
    ShaftVec damping;
    v_.shaft_torques(ctx_, x_, tau, damping, nullptr);
  }
  void speeds_jumped(const ShaftVec& s, const ShaftVec& sp) override { v_.housing_impulse(ctx_, s, sp, impulses_); }

 private:
  const VehicleElement& v_;
  const ElementContext& ctx_;
  std::span<const double> x_;
  Impulses& impulses_;
};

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

  engine_ = Engine(desc.engine, desc.fuel, where);
  coolant_ = Coolant(desc.cooling, where);
  for (const auto& w : desc.wheels) {
    const std::string ww = where + ": wheel '" + w.name + "'";
    tires_.push_back(make_tire(w, resolve(w.body), ww));
    for (std::size_t k = 0; k + 1 < tires_.size(); ++k) require(tires_[k].name != w.name, ww + ": name repeated");
    wheel_radius_.push_back(w.radius);
  }
  driveline_ = Driveline(desc, engine_.inertia(), where);
  tau_last_ = ShaftVec::Zero(driveline_.shaft_count());
}

// ---------------------------------------------------------------------------------------------
// Evaluation

TireEval VehicleElement::evaluate_tire(int w, const ElementContext& ctx, double omega, double z_x, double z_y,
                                       double h) const {
  const Tire& tire = tires_[static_cast<std::size_t>(w)];
  return vehicle::evaluate_tire(tire, terrain_, ctx.bodies[static_cast<std::size_t>(tire.body.value)], omega, z_x, z_y,
                                h);
}

void VehicleElement::shaft_torques(const ElementContext& ctx, std::span<const double> x, ShaftVec& tau,
                                   ShaftVec& damping, std::array<TireEval, kMaxWheels>* tires) const {
  const ActuatorInputs& in = inputs_of(ctx);
  const int shafts = shaft_count();
  tau.setZero(shafts);
  damping.setZero(shafts);
  // Engine: combustion (governed fuel command times the full-load curve) minus friction and the
  // consumers' load (hydraulic pump), plus the starter while cranking.
  tau(0) = engine_.combustion_torque(in.throttle, x[0]);
  if (ctx.coupling) tau(0) -= ctx.coupling->engine_load_torque;
  if (engine_.starter_torque() != 0.0) tau(0) += engine_.starter_torque();
  // Tires.
  for (int w = 0; w < wheel_count(); ++w) {
    const int sh = wheel_shaft(w);
    const std::size_t zi = static_cast<std::size_t>(bristle_index(w));
    const TireEval t = evaluate_tire(w, ctx, x[static_cast<std::size_t>(sh)], x[zi], x[zi + 1], h_);
    tau(sh) += t.spin_torque;
    // Only the damping beyond what an explicit step handles (h c / J > 1) is taken implicitly;
    // with it the wheel behaves as if its inertia were max(J, h c) during transients.
    damping(sh) = std::max(0.0, t.damping - driveline_.inertia(sh) / h_);
    if (tires) (*tires)[static_cast<std::size_t>(w)] = t;
  }
  // Slipping friction devices: capacity against the (frozen) slip direction.
  driveline_.add_slip_torques(tau);
}

void VehicleElement::evaluate(const ElementContext& ctx, std::span<const double> x, std::span<double> xdot,
                              Loads& loads) {
  std::array<TireEval, kMaxWheels> tires;
  ShaftVec tau, damping;
  shaft_torques(ctx, x, tau, damping, &tires);
  tau_last_ = tau;
  for (std::size_t w = 0; w < tires_.size(); ++w)
    contact_last_[w] = {tires[w].normal_force, tires[w].radius, tires[w].rolling_resistance};
  have_last_ = true;
  // Shaft accelerations, linearly implicit in the tire damping.
  ShaftVec sdot;
  driveline_.accelerations(tau, damping, h_, sdot);
  for (int i = 0; i < shaft_count(); ++i) xdot[static_cast<std::size_t>(i)] = sdot(i);
  for (int w = 0; w < wheel_count(); ++w) {
    const std::size_t zi = static_cast<std::size_t>(bristle_index(w));
    xdot[zi] = tires[static_cast<std::size_t>(w)].zdot_x;
    xdot[zi + 1] = tires[static_cast<std::size_t>(w)].zdot_y;
  }
  // Fuel.
  const ActuatorInputs& in = inputs_of(ctx);
  const std::size_t fi = static_cast<std::size_t>(fuel_index());
  const double fuel_flow = engine_.fuel_flow(in.throttle, x[0], x[fi]);
  xdot[fi] = -fuel_flow;
  // Coolant.
  const std::size_t ci = static_cast<std::size_t>(coolant_index());
  xdot[ci] = coolant_.rate(x[ci], coolant_.heat_in(fuel_flow, brake_torque(in, x[0]), x[0]), x[0]);

  // Loads: contact forces on the carriers; every shaft's housing takes -J (sdot a + s w x a).
  for (int w = 0; w < wheel_count(); ++w) {
    const Tire& tire = tires_[static_cast<std::size_t>(w)];
    const TireEval& t = tires[static_cast<std::size_t>(w)];
    const BodyKinematics& B = ctx.bodies[static_cast<std::size_t>(tire.body.value)];
    if (t.normal_force > 0.0) loads.add_force_at(tire.body, t.f_W, t.p_WC);
    const Vec3 a_W = B.R_WB * tire.a_B;
    const int sh = wheel_shaft(w);
    const double s = x[static_cast<std::size_t>(sh)];
    loads.add_torque(tire.body, -driveline_.inertia(sh) * (sdot(sh) * a_W + s * B.w_WB.cross(a_W)));
    if (h_ > 0.0) loads.add_torque(tire.body, impulse_now_.wheel[static_cast<std::size_t>(w)] / h_);
  }
  {
    const BodyKinematics& C = ctx.bodies[static_cast<std::size_t>(chassis_.value)];
    const Vec3 a_W = C.R_WB * crank_axis_B_;
    Vec3 t_W = Vec3::Zero();
    for (int i = 0; i < 3; ++i)
      t_W -= driveline_.inertia(i) * (sdot(i) * a_W + x[static_cast<std::size_t>(i)] * C.w_WB.cross(a_W));
    if (h_ > 0.0) t_W += impulse_now_.chassis / h_;
    if (chassis_.value != 0) loads.add_torque(chassis_, t_W);
  }
}

void VehicleElement::couple(const ElementContext& ctx, std::span<const double> x) {
  if (ctx.coupling) ctx.coupling->engine_speed = x[0];
}

double VehicleElement::brake_torque(const ActuatorInputs& in, double omega) const {
  return engine_.combustion_torque(in.throttle, omega) - (omega > 0 ? engine_.static_friction() : 0.0);
}

void VehicleElement::housing_impulse(const ElementContext& ctx, const ShaftVec& s, const ShaftVec& sp,
                                     Impulses& impulses) const {
  // The jump conserves the shafts' momentum along the constraints, not the angular momentum
  // vector (shafts on different axes); the housings take the difference as an angular impulse,
  // applied as a constant torque over the next integration step.
  const BodyKinematics& C = ctx.bodies[static_cast<std::size_t>(chassis_.value)];
  const Vec3 crank_W = C.R_WB * crank_axis_B_;
  for (int i = 0; i < 3; ++i) impulses.chassis -= driveline_.inertia(i) * (sp(i) - s(i)) * crank_W;
  for (int w = 0; w < wheel_count(); ++w) {
    const Tire& tire = tires_[static_cast<std::size_t>(w)];
    const Vec3 a_W = ctx.bodies[static_cast<std::size_t>(tire.body.value)].R_WB * tire.a_B;
    const int sh = wheel_shaft(w);
    impulses.wheel[static_cast<std::size_t>(w)] -= driveline_.inertia(sh) * (sp(sh) - s(sh)) * a_W;
  }
}

// ---------------------------------------------------------------------------------------------
// Discrete events

void VehicleElement::update_capacities(const ElementContext& ctx, std::span<const double> x) {
  // Rolling resistance from the last evaluation's contact (the final integrator stage).
  if (!have_last_) {
    for (int w = 0; w < wheel_count(); ++w) {
      const std::size_t zi = static_cast<std::size_t>(bristle_index(w));
      const TireEval t = evaluate_tire(w, ctx, x[static_cast<std::size_t>(wheel_shaft(w))], x[zi], x[zi + 1], h_);
      contact_last_[static_cast<std::size_t>(w)] = {t.normal_force, t.radius, t.rolling_resistance};
    }
  }
  for (int w = 0; w < wheel_count(); ++w) {
    const Contact& c = contact_last_[static_cast<std::size_t>(w)];
    wheel_resistance_[static_cast<std::size_t>(w)] =
        tires_[static_cast<std::size_t>(w)].rolling_resistance * c.rolling_resistance * c.normal_force * c.radius;
  }
  driveline_.set_capacities(inputs_of(ctx), engine_.running(), engine_.static_friction(),
                            std::span<const double>(wheel_resistance_.data(), tires_.size()));
}

void VehicleElement::begin_step(const ElementContext& ctx, double h, std::span<double> x) {
  error_.clear();
  h_ = h;
  impulse_now_ = impulse_next_;  // impulses of the last end_step act over this step
  impulse_next_ = Impulses{};
  const bool changed = driveline_.select(inputs_of(ctx), h);
  update_capacities(ctx, x);
  Host host(*this, ctx, x, impulse_now_);
  driveline_.begin_step_devices(changed, engine_.running(), x, host);
}

void VehicleElement::end_step(const ElementContext& ctx, double h, std::span<double> x) {
  // A blow-up is recorded (last_error(), step_failure()): the solver fails the step naming it; the
  // discrete updates are skipped (they would only spread the non-finite values).
  if (!check_finite(x)) return;
  // Engine events: out of fuel, stall, start.
  engine_.end_step(x[0], x[static_cast<std::size_t>(fuel_index())]);
  update_capacities(ctx, x);
  // Shaft torques of the last evaluation (the final integrator stage) decide sticking.
  ShaftVec tau = tau_last_;
  if (!have_last_) {
    ShaftVec damping;
    shaft_torques(ctx, x, tau, damping, nullptr);
  }
  Host host(*this, ctx, x, impulse_next_);
  driveline_.end_step_devices(tau, engine_.running(), x, host);
}

bool VehicleElement::check_finite(std::span<const double> x) {
  for (int i = 0; i < static_cast<int>(x.size()); ++i) {
    if (std::isfinite(x[static_cast<std::size_t>(i)])) continue;
    std::string what;
    if (i == 0) what = "engine speed";
    else if (i == 1) what = "clutch disc speed";
    else if (i == 2) what = "gearbox output speed";
    else if (i < shaft_count()) what = "wheel '" + tires_[static_cast<std::size_t>(i - 3)].name + "' speed";
    else if (i < fuel_index())
      what = "wheel '" + tires_[static_cast<std::size_t>((i - shaft_count()) / 2)].name + "' bristle deflection";
    else if (i == fuel_index()) what = "fuel mass";
    else what = "coolant temperature";
    error_ = fmt::format("{}: {} is not finite (numerical blow-up)", name_, what);
    return false;
  }
  return true;
}

// ---------------------------------------------------------------------------------------------
// Initial state, signals, energy

void VehicleElement::set_initial_speed(double v) {
  initial_speed_ = v;
  driveline_.set_wheels_resting(v == 0.0);
}

void VehicleElement::initial_state(std::span<double> x) const {
  std::fill(x.begin(), x.end(), 0.0);
  for (int w = 0; w < wheel_count(); ++w)
    x[static_cast<std::size_t>(wheel_shaft(w))] = initial_speed_ / tires_[static_cast<std::size_t>(w)].radius;
  driveline_.initial_speeds(x, engine_.idle_speed());
  x[static_cast<std::size_t>(fuel_index())] = engine_.initial_fuel();
  x[static_cast<std::size_t>(coolant_index())] = coolant_.initial_temperature();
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
  for (const auto& w : tires_) {
    const std::string p = "wheel." + w.name;
    out.push_back({p + ".speed", "rad/s", "wheel spin speed"});
    out.push_back({p + ".slip", "1", "longitudinal slip ratio (R omega - v) / max(|R omega|, |v|)"});
    out.push_back({p + ".force_x", "N", "tire longitudinal force"});
    out.push_back({p + ".force_y", "N", "tire lateral force"});
    out.push_back({p + ".force_z", "N", "tire normal force"});
  }
  // Appended after the wheels so that the indices above stay stable.
  out.push_back({"engine.coolant_temperature", "K", "engine coolant temperature (shown in C)"});
  out.push_back({"engine.coolant_heat", "W", "heat flow from combustion into the coolant"});
  out.push_back({"engine.thermostat", "1", "thermostat opening 0..1"});
  for (const auto& w : tires_) out.push_back({"wheel." + w.name + ".radius", "m", "loaded rolling radius"});
  out.push_back({"brake.pedal", "1", "service brake pedal 0..1"});
  out.push_back({"brake.parking", "1", "parking brake applied (1) or released (0)"});
}

void VehicleElement::write_signals(const ElementContext& ctx, std::span<const double> x, std::span<double> out) const {
  const ActuatorInputs& in = inputs_of(ctx);
  std::size_t k = 0;
  const double we = x[0];
  const bool running = engine_.running();
  const double u = running ? engine_.fuel_command(in.throttle, we) : 0.0;
  const std::size_t fi = static_cast<std::size_t>(fuel_index());
  out[k++] = we;
  out[k++] = in.throttle;
  out[k++] = u;
  out[k++] = running ? 1.0 : 0.0;
  out[k++] = brake_torque(in, we);
  out[k++] = x[fi] / (engine_.fuel_density() * engine_.tank_capacity());
  out[k++] = x[fi] / engine_.fuel_density();
  out[k++] = engine_.fuel_flow(in.throttle, we, x[fi]);
  out[k++] = engaged_gear();
  out[k++] = driveline_.selected_gear();
  out[k++] = clutch_stuck() ? 0.0 : 1.0;
  out[k++] = driveline_.ground_speed(x, wheel_radius_);
  std::array<double, kMaxWheels> loaded{};
  for (int w = 0; w < wheel_count(); ++w) {
    const std::size_t zi = static_cast<std::size_t>(bristle_index(w));
    const double omega = x[static_cast<std::size_t>(wheel_shaft(w))];
    const TireEval t = evaluate_tire(w, ctx, omega, x[zi], x[zi + 1], h_);
    const double rw = t.radius * omega;
    loaded[static_cast<std::size_t>(w)] = t.radius;
    out[k++] = omega;
    out[k++] = (rw - t.v_x) / std::max({std::abs(rw), std::abs(t.v_x), 0.1});
    out[k++] = t.fx;
    out[k++] = t.fy;
    out[k++] = t.normal_force;
  }
  const double T = x[static_cast<std::size_t>(coolant_index())];
  out[k++] = T;
  out[k++] = coolant_.heat_in(engine_.fuel_flow(in.throttle, we, x[fi]), brake_torque(in, we), we);
  out[k++] = coolant_.thermostat(T);
  for (int w = 0; w < wheel_count(); ++w) out[k++] = loaded[static_cast<std::size_t>(w)];
  out[k++] = in.brake;
  out[k++] = in.parking_brake ? 1.0 : 0.0;
}

double VehicleElement::stored_energy(const ElementContext& ctx, std::span<const double> x) const {
  // Kinetic energy of the shafts plus the tires' vertical penalty springs and bristle springs.
  double e = 0.0;
  for (int i = 0; i < shaft_count(); ++i)
    e += 0.5 * driveline_.inertia(i) * x[static_cast<std::size_t>(i)] * x[static_cast<std::size_t>(i)];
  for (int w = 0; w < wheel_count(); ++w) {
    const Tire& tire = tires_[static_cast<std::size_t>(w)];
    const std::size_t zi = static_cast<std::size_t>(bristle_index(w));
    e += tire_stored_energy(tire, terrain_, ctx.bodies[static_cast<std::size_t>(tire.body.value)], x[zi], x[zi + 1]);
  }
  return e;
}

}  // namespace hudsim::physics::vehicle
