// Driver programs: input sources that compute the controls from what the machine reports on the
// signal bus. The autopilot comes later; the built-in scripted driver below gives the main job and
// the tests a closed-loop driver today.
#pragma once

#include <string>

#include "engine/engine_input.h"

namespace hudsim::engine {

// A fixed 20 s programme reading `vehicle.speed` (m/s):
//    0 -  1 s  neutral, parking brake on
//    1 -  2 s  gear 1, throttle ramps up
//    2 - 10 s  hold 5 m/s (proportional throttle), shift up once at 4 s
//   10 - 13 s  brake to a stop
//   13 - 14 s  stand, select reverse
//   14 - 18 s  hold 2 m/s in reverse
//   18 s -     brake to a stop, neutral, parking brake on
class ScriptedDriver final : public InputSource {
 public:
  static constexpr double kDuration = 20.0;  // s: the programme's length
  std::string describe() const override;
  void bind(const SignalBus& bus) override;
  void fill(std::int64_t step, double t, const SignalBus& bus, Controls& out) override;

 private:
  SignalId speed_;
  double previous_t_ = -1.0;
};

}  // namespace hudsim::engine
