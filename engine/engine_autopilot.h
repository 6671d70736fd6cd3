// The autopilot: a built-in expert driver for the sand-moving task. It knows only what a trainee
// knows: the HUD's signals (speed, gear, bucket height, tilt and mass, position and heading) and
// where the pile and the dump zone are, plus one fact about its machine, the reach (how far ahead of
// the position sensor the bucket's edge is). So the same driver works on any loader.
//
// The cycle (one state machine, times in simulated seconds, no allocation per step):
//   settle     neutral, parking brake, the bucket to carry height
//   approach   first gear, steer for the pile's centre, bucket down to digging height, floor level
//   dig        push into the pile at a low speed, raise the bucket a little as it fills; stop when
//              the load reaches the target, the tractor stalls, or it has pushed far enough
//   curl       stand still, curl the bucket back and lift it off the pile
//   back out   reverse away from the pile
//   to zone    first gear, steer so that the bucket ends over the dump zone's centre, raise the
//              bucket to dumping height on the way, stop there
//   dump       tilt the bucket down until it is empty, then curl it back level
//   leave      reverse out of the zone, lower the bucket, and approach the pile again
// Gear changes go through neutral with the clutch pressed and the tractor at rest, as taught.
#pragma once

#include <cstdint>
#include <string>

#include "engine/engine_input.h"

namespace hudsim::engine {

struct AutopilotConfig {
  double pile_x = 12.0, pile_y = 0.0;           // m: the pile's centre
  double pile_size_x = 6.0, pile_size_y = 5.0;  // m
  double zone_x = 6.0, zone_y = 10.0;           // m: the dump zone's centre
  double reach = 3.0;          // m: horizontal distance from the position sensor to the bucket's edge
  double dig_height = 0.15;    // m: bucket edge height while digging (the HUD's recommended marks)
  double carry_height = 0.5;   // m
  double dump_height = 2.3;    // m
  double target_load = 450.0;  // kg: the bucket is full enough
  double speed = 1.2;          // m/s: driving speed
  double dig_speed = 0.5;      // m/s
  double dig_depth = 1.6;      // m: how far the bucket pushes into the pile at most
  double back_out = 4.0;       // m: how far it reverses out of the pile
};

class Autopilot final : public InputSource {
 public:
  explicit Autopilot(AutopilotConfig config);
  std::string describe() const override;
  void bind(const SignalBus& bus) override;
  void fill(std::int64_t step, double t, const SignalBus& bus, Controls& out) override;

  enum class Phase : std::uint8_t { kSettle, kShift, kApproach, kDig, kCurl, kBackOut, kToZone, kDump, kLeave };
  Phase phase() const { return phase_; }
  static const char* phase_name(Phase p);
  int loads() const { return loads_; }  // dump cycles begun

 private:
  void go(Phase next, double t);
  void shift_then(int gear, Phase next, double t);
  double throttle_for(double target_speed, double speed) const;

  AutopilotConfig cfg_;
  SignalId x_, y_, heading_, speed_, height_, tilt_, mass_;
  bool has_mass_ = false;
  Phase phase_ = Phase::kSettle;
  Phase after_shift_ = Phase::kSettle;
  int shift_gear_ = 0;
  double phase_t_ = 0.0;       // when the phase began
  double mark_x_ = 0.0, mark_y_ = 0.0;  // where the phase began
  double slow_since_ = -1.0;
  double empty_since_ = -1.0;
  double stop_x_ = 0.0, stop_y_ = 0.0;  // the point where the position sensor stops over the zone
  double ux_ = 1.0, uy_ = 0.0;          // the direction in which it drives into the zone
  int loads_ = 0;
  int gear_ = 0;               // the gear last selected
  bool trace_ = false;         // HUDSIM_AUTOPILOT_TRACE set: print each phase change on stderr
};

}  // namespace hudsim::engine
