// The classical washout filter of a 2-DOF (roll, pitch) motion platform:
//   onset cues           the cabin's roll and pitch through a critically damped second-order
//                        high-pass H_hp(s) = s^2 / (s + w_o)^2: a change of attitude is felt at once
//                        and washes out, so the platform returns to level within its stroke
//   tilt coordination    the cabin's specific force along x (forward) and y (left) through a critically
//                        damped second-order low-pass H_lp(s) = w_t^2 / (s + w_t)^2, shown as a tilt
//                        pitch = asin(f_x / g), roll = asin(f_y / g) (gravity stands in for sustained
//                        acceleration), rate-limited below the trainee's rotation threshold
//   limits               the sum is limited in rate, then in angle
// Each filter is discretised exactly for inputs held between samples (zero-order hold: the state
// transition of the continuous system over one sample), so at the sample times a step response is
// the transfer function's, to rounding (tests/play/play_washout_test.cpp).
#pragma once

#include "dsl/desc_input_map.h"

namespace hudsim::play {

// y'' + 2 w y' + w^2 y = w^2 u, sampled every T with u held: the low-pass y and the high-pass
// u - y - (2 / w) y' of the same states.
class CriticalSecondOrder {
 public:
  CriticalSecondOrder() = default;
  CriticalSecondOrder(double w, double T);
  // Advances one sample with input u (held over the sample); returns the low-pass output after it.
  double step(double u);
  double low() const { return y_; }
  double high(double u) const { return u - y_ - 2.0 / w_ * v_; }
  void reset(double u);  // at rest at input u

 private:
  double w_ = 1.0;
  double p11_ = 1, p12_ = 0, p21_ = 0, p22_ = 1, g1_ = 0, g2_ = 0;  // transition and input matrices
  double y_ = 0, v_ = 0;
};

struct MotionInput {
  double roll = 0.0, pitch = 0.0;     // rad: the cabin's attitude (right side down, nose up positive)
  double f_x = 0.0, f_y = 0.0;        // m/s^2: the cabin's horizontal acceleration along its heading
                                      // (forward) and to its left
};
struct MotionSetpoint {
  double roll = 0.0, pitch = 0.0;           // rad (right side down, nose up positive)
  double roll_rate = 0.0, pitch_rate = 0.0; // rad/s
};

class Washout {
 public:
  Washout(const dsl::MotionDesc& desc, double T);
  MotionSetpoint step(const MotionInput& in);
  void reset();
  double period() const { return T_; }

 private:
  dsl::MotionDesc d_;
  double T_;
  CriticalSecondOrder onset_roll_, onset_pitch_, tilt_x_, tilt_y_;
  bool primed_ = false;
  double tilt_roll_ = 0, tilt_pitch_ = 0;
  MotionSetpoint out_;
};

}  // namespace hudsim::play
