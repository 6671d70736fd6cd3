#include "engine/engine_autopilot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fmt/format.h>

namespace hudsim::engine {

namespace {
constexpr double kPi = 3.14159265358979323846;
double wrap(double a) {
  while (a > kPi) a -= 2 * kPi;
  while (a < -kPi) a += 2 * kPi;
  return a;
}
double clamp1(double v) { return std::clamp(v, -1.0, 1.0); }
}  // namespace

Autopilot::Autopilot(AutopilotConfig config) : cfg_(config), trace_(std::getenv("HUDSIM_AUTOPILOT_TRACE") != nullptr) {}

const char* Autopilot::phase_name(Phase p) {
  switch (p) {
    case Phase::kSettle: return "settle";
    case Phase::kShift: return "shift";
    case Phase::kApproach: return "approach";
    case Phase::kDig: return "dig";
    case Phase::kCurl: return "curl";
    case Phase::kBackOut: return "back out";
    case Phase::kToZone: return "to zone";
    case Phase::kDump: return "dump";
    case Phase::kLeave: return "leave";
  }
  return "?";
}

std::string Autopilot::describe() const {
  return fmt::format("the autopilot (digs at the pile ({:.4g}, {:.4g}) m, dumps in the zone at ({:.4g}, {:.4g}) m, "
                     "{:.0f} kg a load, reach {:.2f} m)",
                     cfg_.pile_x, cfg_.pile_y, cfg_.zone_x, cfg_.zone_y, cfg_.target_load, cfg_.reach);
}

void Autopilot::bind(const SignalBus& bus) {
  SignalBinder b(bus, "the autopilot");
  b.bind("vehicle.x", x_, "m")
      .bind("vehicle.y", y_, "m")
      .bind("vehicle.heading", heading_, "rad")
      .bind("vehicle.speed", speed_, "m/s")
      .bind("bucket.height", height_, "m")
      .bind("bucket.tilt", tilt_, "rad");
  b.check();
  if (auto m = bus.find("bucket.mass")) {
    mass_ = *m;
    has_mass_ = true;
  }
  phase_ = Phase::kSettle;
  phase_t_ = 0.0;
  loads_ = 0;
  gear_ = 0;
}

void Autopilot::go(Phase next, double t) {
  if (trace_) std::fprintf(stderr, "autopilot: %8.2f s  %s\n", t, phase_name(next));
  phase_ = next;
  phase_t_ = t;
  slow_since_ = -1.0;
  empty_since_ = -1.0;
}

void Autopilot::shift_then(int gear, Phase next, double t) {
  shift_gear_ = gear;
  after_shift_ = next;
  go(Phase::kShift, t);
}

double Autopilot::throttle_for(double target, double speed) const {
  return std::clamp(0.35 + 0.6 * (std::fabs(target) - std::fabs(speed)), 0.0, 0.9);
}

void Autopilot::fill(std::int64_t, double t, const SignalBus& bus, Controls& out) {
  const double px = bus.get(x_), py = bus.get(y_), heading = bus.get(heading_);
  const double v = bus.get(speed_), h = bus.get(height_), tilt = bus.get(tilt_);
  const double mass = has_mass_ ? bus.get(mass_) : 0.0;
  const double in_phase = t - phase_t_;
  out = Controls{};
  out.four_wheel_drive = true;
  out.gear_select = gear_;
  const double deg = kPi / 180.0;
  // Loader: proportional on height and tilt, with a small dead band.
  auto hold_loader = [&](double height, double tilt_target) {
    const double eh = height - h, et = tilt_target - tilt;
    out.loader_lift = std::fabs(eh) < 0.03 ? 0.0 : clamp1(2.5 * eh);
    out.loader_tilt = std::fabs(et) < 2 * deg ? 0.0 : clamp1(3.0 * et);
  };
  // Forward steering towards a point; +1 is full right.
  auto steer = [&](double tx, double ty) { out.steering = clamp1(-2.0 * wrap(std::atan2(ty - py, tx - px) - heading)); };
  auto stop = [&] {
    out.throttle = 0.0;
    out.clutch = 1.0;
    out.brake = 0.8;
  };
  auto drive = [&](double target) {
    out.throttle = throttle_for(target, v);
    out.brake = std::fabs(v) > std::fabs(target) + 0.4 ? 0.3 : 0.0;
  };
  auto travelled = [&] { return std::hypot(px - mark_x_, py - mark_y_); };
  auto mark = [&] {
    mark_x_ = px;
    mark_y_ = py;
  };
  // Forward along the line through (lx, ly) with direction (ux, uy): steer for a point 3.5 m down
  // the line from the vehicle's projection on it (pure pursuit on a line).
  auto follow = [&](double lx, double ly, double ux, double uy) {
    const double s_along = (px - lx) * ux + (py - ly) * uy;
    steer(lx + (s_along + 3.5) * ux, ly + (s_along + 3.5) * uy);
  };
  // Reversing, turn the heading towards `want` (rad): backwards, steering right yaws to the left.
  auto reverse_turn = [&](double want) {
    const double err = wrap(want - heading);
    out.steering = clamp1(2.0 * err);
    return std::fabs(err);
  };
  // The lane of this load on the pile's face: centre, then left and right of it.
  const double lanes[3] = {0.0, 0.25, -0.25};
  const double lane_y = cfg_.pile_y + lanes[loads_ % 3] * cfg_.pile_size_y;
  const double face_x = cfg_.pile_x - cfg_.pile_size_x / 2;

  switch (phase_) {
    case Phase::kSettle:
      out.parking_brake = true;
      out.gear_select = 0;
      out.throttle = 0.3;
      hold_loader(cfg_.carry_height, 0.0);
      if (in_phase >= 2.0) shift_then(1, Phase::kApproach, t);
      break;

    case Phase::kShift:
      // Stop, press the clutch, select the gear at rest, release the clutch over a second.
      hold_loader(after_shift_ == Phase::kApproach ? cfg_.dig_height : h, after_shift_ == Phase::kApproach ? 0.0 : tilt);
      if (in_phase < 1.0 || std::fabs(v) > 0.05) {
        stop();
        if ((in_phase > 0.5 && std::fabs(v) <= 0.05) || in_phase > 6.0) gear_ = shift_gear_;
        out.gear_select = gear_;
      } else {
        gear_ = shift_gear_;
        out.gear_select = gear_;
        out.clutch = std::max(0.0, 1.0 - (in_phase - 1.0));
        out.throttle = 0.35;
        if (in_phase >= 2.0) {
          mark();
          go(after_shift_, t);
        }
      }
      break;

    case Phase::kApproach: {
      hold_loader(cfg_.dig_height, 0.0);
      follow(face_x, lane_y, 1.0, 0.0);
      // Distance from the bucket's edge to the pile's face along the approach.
      const double gap = face_x - px - cfg_.reach;
      drive(gap > 2.0 ? cfg_.speed : cfg_.dig_speed);
      if (gap <= 0.2 && std::fabs(wrap(heading)) < 20 * deg) {
        mark();
        go(Phase::kDig, t);
      }
      break;
    }

    case Phase::kDig: {
      follow(face_x, lane_y, 1.0, 0.0);
      out.throttle = 0.75;
      // Raise and curl a little as the bucket fills, so it does not plough the ground.
      const double fill = std::clamp(mass / std::max(1.0, cfg_.target_load), 0.0, 1.0);
      hold_loader(cfg_.dig_height + 0.25 * fill, 8 * deg * fill);
      if (std::fabs(v) < 0.1) {
        if (slow_since_ < 0) slow_since_ = t;
      } else {
        slow_since_ = -1.0;
      }
      const bool stalled = slow_since_ >= 0 && t - slow_since_ > 1.5 && in_phase > 2.0;
      if (mass >= cfg_.target_load || travelled() >= cfg_.dig_depth || stalled || in_phase > 12.0) go(Phase::kCurl, t);
      break;
    }

    case Phase::kCurl:
      stop();
      out.loader_tilt = 1.0;  // curl back
      out.loader_lift = h < cfg_.carry_height ? 0.6 : 0.0;
      if ((tilt >= 30 * deg && h >= cfg_.carry_height - 0.05) || in_phase > 8.0) {
        ++loads_;
        shift_then(-1, Phase::kBackOut, t);
      }
      break;

    case Phase::kBackOut: {
      hold_loader(cfg_.carry_height, 35 * deg);
      drive(-0.8 * cfg_.speed);
      // Straight out of the pile first, then turn the nose towards the zone while reversing.
      const double err = travelled() < 1.5 ? (out.steering = 0.0, 1.0)
                                           : reverse_turn(std::atan2(cfg_.zone_y - py, cfg_.zone_x - px));
      if ((travelled() >= 1.5 && err < 15 * deg) || travelled() >= 12.0 || in_phase > 30.0) {
        // Where the position sensor must stop so that the bucket is over the zone's centre: on the
        // line from here to the zone, `reach` short of its centre.
        const double d = std::hypot(cfg_.zone_x - px, cfg_.zone_y - py);
        ux_ = d > 1e-6 ? (cfg_.zone_x - px) / d : 1.0;
        uy_ = d > 1e-6 ? (cfg_.zone_y - py) / d : 0.0;
        stop_x_ = cfg_.zone_x - cfg_.reach * ux_;
        stop_y_ = cfg_.zone_y - cfg_.reach * uy_;
        shift_then(1, Phase::kToZone, t);
      }
      break;
    }

    case Phase::kToZone: {
      const double to_stop = std::hypot(stop_x_ - px, stop_y_ - py);
      follow(stop_x_, stop_y_, ux_, uy_);
      hold_loader(to_stop < 5.0 ? cfg_.dump_height : cfg_.carry_height, 35 * deg);
      // Ahead of the stop point along the heading?
      const double along = (stop_x_ - px) * ux_ + (stop_y_ - py) * uy_;
      if (along > 0.15 && in_phase < 60.0) {
        drive(along > 3.0 ? cfg_.speed : 0.5);
      } else {
        stop();
        if (std::fabs(v) < 0.05 && h >= cfg_.dump_height - 0.1) go(Phase::kDump, t);
      }
      break;
    }

    case Phase::kDump:
      stop();
      out.gear_select = gear_;
      out.loader_lift = h < cfg_.dump_height - 0.05 ? 0.5 : 0.0;
      if (mass <= 10.0 && in_phase > 1.0) {
        if (empty_since_ < 0) empty_since_ = t;
      } else {
        empty_since_ = -1.0;
      }
      if (empty_since_ >= 0 && t - empty_since_ > 1.5) {
        out.loader_tilt = 0.0;
        shift_then(-1, Phase::kLeave, t);
      } else {
        out.loader_tilt = tilt > -45 * deg ? -1.0 : 0.0;  // dump
        if (in_phase > 12.0) shift_then(-1, Phase::kLeave, t);
      }
      break;

    case Phase::kLeave: {
      hold_loader(in_phase > 2.0 ? cfg_.carry_height : cfg_.dump_height, 0.0);
      drive(-0.8 * cfg_.speed);
      // Back out of the zone, then turn the nose towards the next lane of the pile while reversing.
      const double approach_x = face_x - cfg_.reach - 4.0;
      const double err = travelled() < 1.0 ? (out.steering = 0.0, 1.0)
                                           : reverse_turn(std::atan2(lane_y - py, approach_x + 6.0 - px));
      if ((travelled() >= 1.0 && err < 15 * deg) || travelled() >= 12.0 || in_phase > 30.0)
        shift_then(1, Phase::kApproach, t);
      break;
    }
  }
}

}  // namespace hudsim::engine
