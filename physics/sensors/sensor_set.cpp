#include "physics/sensors/sensor_set.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "dsl/dsl_units.h"
#include "physics/sensors/sensor_measure.h"

namespace hudsim::physics {

namespace {

using dsl::MeasureKind;

Vec3 to_vec(const std::array<double, 3>& a) { return Vec3(a[0], a[1], a[2]); }

double component_of(const Vec3& v, dsl::Component c) {
  switch (c) {
    case dsl::Component::kX: return v.x();
    case dsl::Component::kY: return v.y();
    case dsl::Component::kZ: return v.z();
    case dsl::Component::kLength: return v.norm();
  }
  return 0.0;
}
const char* component_name(dsl::Component c) {
  switch (c) {
    case dsl::Component::kX: return "x";
    case dsl::Component::kY: return "y";
    case dsl::Component::kZ: return "z";
    case dsl::Component::kLength: return "length";
  }
  return "?";
}

// The dimension of an element signal's SI unit string ("1" and "" are dimensionless).
bool unit_dim(const std::string& unit, dsl::Dim& out) {
  if (unit.empty() || unit == "1") {
    out = dsl::dims::none;
    return true;
  }
  auto u = dsl::parse_unit(unit);
  if (!u) return false;
  out = u->dim;
  return true;
}

std::string point_text(const std::array<double, 3>& p) { return fmt::format("({:g}, {:g}, {:g}) m", p[0], p[1], p[2]); }

}  // namespace

SensorResolver model_resolver(const Model& model, const std::vector<ElementSignal>& signals) {
  SensorResolver r;
  r.body = [&model](std::string_view n) {
    const int i = n == "ground" ? 0 : model.find_body(n);
    return BodyIndex{i};
  };
  r.com_offset = [&model](BodyIndex b) { return model.bodies[static_cast<std::size_t>(b.value)].p_BoBcm_B; };
  r.element_signal = [&signals](std::string_view n) {
    for (std::size_t i = 0; i < signals.size(); ++i)
      if (signals[i].name == n) return static_cast<int>(i);
    return -1;
  };
  // The index of `n` in model.coordinate_names(), without writing the names out (a machine of
  // 20,000 joints whose sensors read none of them would copy 20,000 names).
  r.joint_coordinate = [&model](std::string_view n) {
    int i = 0;
    for (const Joint& j : model.joints) {
      if (j.nq == 1) {
        if (j.name == n) return i;
        ++i;
        continue;
      }
      const bool prefix = n.size() > j.name.size() + 1 && n.starts_with(j.name) && n[j.name.size()] == '.';
      for (int k = 0; k < j.nq; ++k, ++i)
        if (prefix && n.substr(j.name.size() + 1) == std::to_string(k)) return i;
    }
    return -1;
  };
  r.element_signal_unit = [&signals](int i) { return signals[static_cast<std::size_t>(i)].unit; };
  return r;
}

SensorSet::SensorSet(const dsl::SensorCatalogue& catalogue, const SensorResolver& r, double h, std::uint64_t run_seed)
    : h_(h) {
  if (!(h > 0.0)) throw std::invalid_argument("SensorSet: the step h must be positive");
  sensors_.reserve(catalogue.sensors.size());
  for (const dsl::SensorDesc& d : catalogue.sensors) {
    Sensor s;
    s.desc = d;
    s.kind = d.measure.kind;
    const dsl::MeasureDesc& m = d.measure;
    auto fail = [&](const std::string& what) {
      throw std::invalid_argument(fmt::format("{}:{}:{}: sensor '{}': {}", d.file, d.line, d.column, d.name, what));
    };
    auto body_of = [&](const std::string& name) -> int {
      if (name == "ground") return 0;
      if (!r.body) fail("the assembly gave no body resolver");
      const BodyIndex b = r.body(name);
      if (!b.valid()) fail(fmt::format("unknown body '{}'", name));
      return b.value;
    };
    auto point_on = [&](int body, const std::array<double, 3>& p_BoP_B) -> Vec3 {
      Vec3 p = to_vec(p_BoP_B);
      if (body > 0 && r.com_offset) p -= r.com_offset(BodyIndex{body});
      return p;
    };
    auto signal_of = [&](const std::string& name) -> int {
      if (!r.element_signal) fail("the assembly gave no signal resolver");
      const int i = r.element_signal(name);
      if (i < 0) fail(fmt::format("unknown element signal '{}'", name));
      return i;
    };
    switch (s.kind) {
      case MeasureKind::kNone: break;
      case MeasureKind::kSignal: {
        for (const auto& n : m.sources) s.sources.push_back(signal_of(n));
        for (const auto& n : m.times) s.factors.push_back(signal_of(n));
        if (s.sources.empty()) fail("a signal measurement without a source");
        if (!s.factors.empty() && s.factors.size() != s.sources.size())
          fail("`times` must give one factor per source");
        if (r.element_signal_unit) {
          // Every term must have the range's dimension (a term's dimension: source times factor).
          for (std::size_t k = 0; k < s.sources.size(); ++k) {
            dsl::Dim a, b = dsl::dims::none;
            const std::string ua = r.element_signal_unit(s.sources[k]);
            const std::string ub = s.factors.empty() ? std::string() : r.element_signal_unit(s.factors[k]);
            if (!unit_dim(ua, a) || !unit_dim(ub, b)) continue;
            dsl::Dim term = a * b;
            // An arc length is an angle times a radius: wheel speed (rad/s) times radius (m) is m/s.
            if (!s.factors.empty() && term != d.dim && term.e[3] == d.dim.e[3] + 1) term.e[3] -= 1;
            if (term != d.dim)
              fail(fmt::format("'{}'{} is {}, the sensor's range is {}", m.sources[k],
                               s.factors.empty() ? std::string() : fmt::format(" times '{}'", m.times[k]),
                               term.name(), d.dim.name()));
          }
        }
        break;
      }
      case MeasureKind::kInclinometer:
      case MeasureKind::kAccelerometer:
      case MeasureKind::kPosition:
      case MeasureKind::kHeading:
        s.body = body_of(m.body);
        s.p_BcmP_B = point_on(s.body, m.at);
        break;
      case MeasureKind::kDistance:
        s.body = body_of(m.body);
        s.other = body_of(m.to);
        s.p_BcmP_B = point_on(s.body, m.at);
        s.p_OcmQ_O = point_on(s.other, m.to_at);
        break;
      case MeasureKind::kAngle:
        s.body = body_of(m.body);
        if (!m.horizon) s.other = body_of(m.relative_to);
        s.about_B = to_vec(m.about).normalized();
        s.dir_B = to_vec(m.direction).normalized();
        break;
      case MeasureKind::kJoint:
        if (!r.joint_coordinate) fail("the assembly gave no joint resolver");
        s.coordinate = r.joint_coordinate(m.joint);
        if (s.coordinate < 0) fail(fmt::format("unknown joint coordinate '{}'", m.joint));
        break;
      case MeasureKind::kConstant:
      case MeasureKind::kPlaceholder: break;
    }
    // An inclinometer reads within -180..180 deg and is not unwrapped: a violent jolt that swings
    // the specific force past the horizontal must not leave the filtered reading a turn away.
    s.wraps = s.kind == MeasureKind::kHeading || s.kind == MeasureKind::kAngle;
    const dsl::ProcessingDesc& p = d.processing;
    if (p.filter < 0 || p.rate < 0 || p.latency < 0 || p.noise < 0 || p.quantum < 0)
      fail("negative processing setting (filter, rate, latency, noise, quantum)");
    s.alpha = p.filter > 0.0 ? -std::expm1(-h / p.filter) : 1.0;
    s.period = p.rate > 0.0 ? 1.0 / p.rate : 0.0;
    s.delay = static_cast<int>(std::lround(p.latency / h));
    s.line.assign(static_cast<std::size_t>(s.delay) + 1, 0.0);
    const std::uint64_t own = p.has_seed ? p.seed : mix_seed(catalogue.seed, fnv1a(d.name));
    s.rng.reseed(mix_seed(run_seed, own));
    sensors_.push_back(std::move(s));
  }
  values_.assign(sensors_.size(), 0.0);
}

int SensorSet::index(std::string_view name) const {
  for (std::size_t i = 0; i < sensors_.size(); ++i)
    if (sensors_[i].desc.name == name) return static_cast<int>(i);
  return -1;
}

bool SensorSet::measured(std::size_t i) const { return sensors_[i].kind != MeasureKind::kNone; }
bool SensorSet::placeholder(std::size_t i) const { return sensors_[i].kind == MeasureKind::kPlaceholder; }

void SensorSet::check_inputs(const SensorInputs& in) const {
  for (const Sensor& s : sensors_) {
    auto fail = [&](const std::string& what) {
      throw std::out_of_range(fmt::format("sensor '{}': {}", s.desc.name, what));
    };
    if ((s.body >= 0 && static_cast<std::size_t>(s.body) >= in.bodies.size()) ||
        (s.other >= 0 && static_cast<std::size_t>(s.other) >= in.bodies.size()))
      fail(fmt::format("body index beyond the {} bodies given", in.bodies.size()));
    if (s.coordinate >= 0 && static_cast<std::size_t>(s.coordinate) >= in.q.size())
      fail(fmt::format("coordinate {} beyond the {} given", s.coordinate, in.q.size()));
    for (const auto& list : {&s.sources, &s.factors})
      for (int k : *list)
        if (static_cast<std::size_t>(k) >= in.element_signals.size())
          fail(fmt::format("signal index {} beyond the {} signals given", k, in.element_signals.size()));
  }
}

double SensorSet::measure(Sensor& s, const SensorInputs& in, bool first) const {
  const dsl::MeasureDesc& m = s.desc.measure;
  switch (s.kind) {
    case MeasureKind::kNone: return 0.0;
    case MeasureKind::kSignal: {
      double sum = 0.0;
      for (std::size_t k = 0; k < s.sources.size(); ++k) {
        double term = in.element_signals[static_cast<std::size_t>(s.sources[k])];
        if (!s.factors.empty()) term *= in.element_signals[static_cast<std::size_t>(s.factors[k])];
        sum += term;
      }
      return sum / static_cast<double>(s.sources.size());
    }
    case MeasureKind::kInclinometer:
    case MeasureKind::kAccelerometer: {
      const BodyKinematics& k = in.bodies[static_cast<std::size_t>(s.body)];
      const Vec3 p_WP = k.point_position(s.p_BcmP_B);
      const Vec3 v_WP = k.point_velocity(p_WP);
      const Vec3 a_WP = first || !(in.h > 0.0) ? Vec3::Zero() : Vec3((v_WP - s.v_prev_WP) / in.h);
      s.v_prev_WP = v_WP;
      const Vec3 f_B = sensing::specific_force_B(k.R_WB, a_WP, in.gravity);
      if (s.kind == MeasureKind::kAccelerometer) return component_of(f_B, m.component);
      return m.tilt == dsl::TiltAxis::kRoll ? sensing::tilt_roll(f_B) : sensing::tilt_pitch(f_B);
    }
    case MeasureKind::kDistance: {
      const BodyKinematics& a = in.bodies[static_cast<std::size_t>(s.body)];
      const BodyKinematics& b = in.bodies[static_cast<std::size_t>(s.other)];
      Vec3 d_W = b.point_position(s.p_OcmQ_O) - a.point_position(s.p_BcmP_B);
      if (m.axes == dsl::Axes::kBody) d_W = a.R_WB.transpose() * d_W;
      return component_of(d_W, m.component);
    }
    case MeasureKind::kAngle: {
      const BodyKinematics& b = in.bodies[static_cast<std::size_t>(s.body)];
      if (m.horizon) {
        const double g = in.gravity.norm();
        const Vec3 up = g > 0.0 ? Vec3(-in.gravity / g) : Vec3::UnitZ();
        return sensing::horizon_angle(b.R_WB, s.about_B, s.dir_B, up);
      }
      return sensing::encoder_angle(in.bodies[static_cast<std::size_t>(s.other)].R_WB, b.R_WB, s.about_B, s.dir_B);
    }
    case MeasureKind::kPosition:
      return component_of(in.bodies[static_cast<std::size_t>(s.body)].point_position(s.p_BcmP_B), m.component);
    case MeasureKind::kHeading: return sensing::heading(in.bodies[static_cast<std::size_t>(s.body)].R_WB);
    case MeasureKind::kJoint: return in.q[static_cast<std::size_t>(s.coordinate)];
    case MeasureKind::kConstant:
    case MeasureKind::kPlaceholder: return m.value;
  }
  return 0.0;
}

// Stage 3: bias and noise of one sample.
double SensorSet::draw(Sensor& s, double u) {
  const dsl::ProcessingDesc& p = s.desc.processing;
  u += p.bias;
  if (p.noise > 0.0) u += p.noise * s.rng.normal();
  return u;
}

// Stage 5: quantisation.
double SensorSet::quantise(const Sensor& s, double y) {
  const double q = s.desc.processing.quantum;
  return q > 0.0 ? q * std::round(y / q) : y;
}

void SensorSet::reset(const SensorInputs& in) {
  check_inputs(in);
  for (std::size_t i = 0; i < sensors_.size(); ++i) {
    Sensor& s = sensors_[i];
    if (s.kind == MeasureKind::kNone) {
      values_[i] = 0.0;
      continue;
    }
    const double u = measure(s, in, true);
    s.raw_prev = s.unwrapped = u;
    s.held = draw(s, u);
    s.filtered = s.held;
    s.next_sample = in.t + s.period;
    const double y = quantise(s, s.filtered);
    for (double& slot : s.line) slot = y;
    s.head = 0;
    values_[i] = s.wraps ? sensing::wrap_angle(y) : y;
  }
}

void SensorSet::sample(const SensorInputs& in) {
  for (std::size_t i = 0; i < sensors_.size(); ++i) {
    Sensor& s = sensors_[i];
    if (s.kind == MeasureKind::kNone) continue;
    double u = measure(s, in, false);  // 1. the true value
    if (s.wraps) {                     //    continued across +-pi
      s.unwrapped += sensing::wrap_angle(u - s.raw_prev);
      s.raw_prev = u;
      u = s.unwrapped;
    }
    if (s.period <= 0.0 || in.t >= s.next_sample - 0.5 * in.h) {  // 2. sample-and-hold
      s.held = draw(s, u);                                         // 3. bias and noise
      if (s.period > 0.0)
        while (s.next_sample <= in.t + 0.5 * in.h) s.next_sample += s.period;
    }
    s.filtered += s.alpha * (s.held - s.filtered);  // 4. low-pass
    const int n = static_cast<int>(s.line.size());  // 6. latency: the oldest of delay + 1 slots
    s.line[static_cast<std::size_t>(s.head)] = quantise(s, s.filtered);  // 5. quantisation
    s.head = s.head + 1 == n ? 0 : s.head + 1;
    const double y = s.line[static_cast<std::size_t>(s.head)];
    values_[i] = s.wraps ? sensing::wrap_angle(y) : y;
  }
}

std::string SensorSet::describe(std::size_t i) const {
  const Sensor& s = sensors_[i];
  const dsl::SensorDesc& d = s.desc;
  const dsl::MeasureDesc& m = d.measure;
  const std::string unit = d.unit.empty() ? std::string() : " " + d.unit;
  auto shown = [&](double si) { return fmt::format("{:g}{}", si / d.unit_factor, unit); };
  std::string what;
  switch (s.kind) {
    case MeasureKind::kNone: what = "not measured here: published by another system"; break;
    case MeasureKind::kSignal:
      for (std::size_t k = 0; k < m.sources.size(); ++k)
        what += fmt::format("{}{}{}", k ? ", " : "", m.sources[k], m.times.empty() ? "" : " * " + m.times[k]);
      what = fmt::format("signal {}{}", m.sources.size() > 1 ? "mean of " : "", what);
      break;
    case MeasureKind::kInclinometer:
      what = fmt::format("inclinometer {} on {} at {} (accelerometer: f = a - g, a differenced over the step)",
                         m.tilt == dsl::TiltAxis::kRoll ? "roll" : "pitch", m.body, point_text(m.at));
      break;
    case MeasureKind::kAccelerometer:
      what = fmt::format("accelerometer {} of f = a - g on {} at {}", component_name(m.component), m.body,
                         point_text(m.at));
      break;
    case MeasureKind::kDistance:
      what = fmt::format("distance {} ({} axes) from {} at {} to {} at {}", component_name(m.component),
                         m.axes == dsl::Axes::kBody ? m.body : std::string("world"), m.body, point_text(m.at), m.to,
                         point_text(m.to_at));
      break;
    case MeasureKind::kAngle:
      what = fmt::format("angle of {} about ({:g}, {:g}, {:g}) relative to {}{}", m.body, m.about[0], m.about[1],
                         m.about[2], m.relative_to, m.horizon ? " (gravity-referenced)" : " (encoder)");
      break;
    case MeasureKind::kPosition:
      what = fmt::format("position {} (world) of {} at {}", component_name(m.component), m.body, point_text(m.at));
      break;
    case MeasureKind::kHeading: what = fmt::format("heading of {}'s x axis (world yaw)", m.body); break;
    case MeasureKind::kJoint: what = fmt::format("joint coordinate {}", m.joint); break;
    case MeasureKind::kConstant: what = fmt::format("constant {}", shown(m.value)); break;
    case MeasureKind::kPlaceholder:
      what = fmt::format("PLACEHOLDER reading {} ({})", shown(m.value), m.reason);
      break;
  }
  const dsl::ProcessingDesc& p = d.processing;
  std::string proc;
  auto add = [&](const std::string& x) { proc += (proc.empty() ? "" : ", ") + x; };
  if (p.rate > 0) add(fmt::format("{:g} Hz", p.rate));
  if (p.bias != 0) add("bias " + shown(p.bias));
  if (p.noise > 0) add("noise " + shown(p.noise));
  if (p.filter > 0) add(fmt::format("low-pass {:g} s", p.filter));
  if (p.quantum > 0) add("quantum " + shown(p.quantum));
  if (p.latency > 0) add(fmt::format("latency {:g} ms ({} steps)", p.latency * 1e3, s.delay));
  if (s.kind == MeasureKind::kNone) return fmt::format("{}: {}", d.name, what);
  return fmt::format("{}: {}; {}", d.name, what, proc.empty() ? std::string("exact") : proc);
}

}  // namespace hudsim::physics
