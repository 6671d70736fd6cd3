#include "tools/play/play_washout.h"

#include <algorithm>
#include <cmath>

namespace hudsim::play {

namespace {
constexpr double kG = 9.81;
double toward(double from, double to, double max_step) { return from + std::clamp(to - from, -max_step, max_step); }
}  // namespace

CriticalSecondOrder::CriticalSecondOrder(double w, double T) : w_(w) {
  // x = (y, y'), A = [[0, 1], [-w^2, -2w]], B = (0, w^2): e^{AT} = e^{-wT} [[1 + wT, T], [-w^2 T, 1 - wT]],
  // and the input's integral over the sample is (1 - e^{-wT} (1 + wT), w^2 T e^{-wT}).
  const double e = std::exp(-w * T);
  p11_ = e * (1.0 + w * T), p12_ = e * T;
  p21_ = -e * w * w * T, p22_ = e * (1.0 - w * T);
  g1_ = 1.0 - e * (1.0 + w * T), g2_ = w * w * T * e;
}

double CriticalSecondOrder::step(double u) {
  const double y = p11_ * y_ + p12_ * v_ + g1_ * u;
  const double v = p21_ * y_ + p22_ * v_ + g2_ * u;
  y_ = y, v_ = v;
  return y_;
}

void CriticalSecondOrder::reset(double u) { y_ = u, v_ = 0.0; }

Washout::Washout(const dsl::MotionDesc& desc, double T)
    : d_(desc),
      T_(T),
      onset_roll_(2.0 * M_PI * desc.onset_cutoff, T),
      onset_pitch_(2.0 * M_PI * desc.onset_cutoff, T),
      tilt_x_(2.0 * M_PI * desc.tilt_cutoff, T),
      tilt_y_(2.0 * M_PI * desc.tilt_cutoff, T) {}

void Washout::reset() {
  primed_ = false;
  tilt_roll_ = tilt_pitch_ = 0.0;
  out_ = {};
}

MotionSetpoint Washout::step(const MotionInput& in) {
  if (!primed_) {  // start at rest in the current attitude: no jolt at the start
    onset_roll_.reset(in.roll), onset_pitch_.reset(in.pitch);
    tilt_x_.reset(0.0), tilt_y_.reset(0.0);
    primed_ = true;
  }
  onset_roll_.step(in.roll);
  onset_pitch_.step(in.pitch);
  const double fx = tilt_x_.step(in.f_x), fy = tilt_y_.step(in.f_y);
  // Tilt coordination: forward acceleration pitches the nose up (the trainee is pressed into the seat);
  // acceleration to the left (a left turn) rolls the right side down (the trainee leans right).
  const double want_pitch = d_.tilt_gain * std::asin(std::clamp(fx / kG, -1.0, 1.0));
  const double want_roll = d_.tilt_gain * std::asin(std::clamp(fy / kG, -1.0, 1.0));
  const double tilt_step = d_.tilt_rate_limit * T_;
  tilt_pitch_ = toward(tilt_pitch_, want_pitch, tilt_step);
  tilt_roll_ = toward(tilt_roll_, want_roll, tilt_step);
  const double roll = d_.onset_gain * onset_roll_.high(in.roll) + tilt_roll_;
  const double pitch = d_.onset_gain * onset_pitch_.high(in.pitch) + tilt_pitch_;
  const double rate_step = d_.rate_limit * T_;
  MotionSetpoint next;
  next.roll = std::clamp(toward(out_.roll, roll, rate_step), -d_.roll_limit, d_.roll_limit);
  next.pitch = std::clamp(toward(out_.pitch, pitch, rate_step), -d_.pitch_limit, d_.pitch_limit);
  next.roll_rate = (next.roll - out_.roll) / T_;
  next.pitch_rate = (next.pitch - out_.pitch) / T_;
  out_ = next;
  return out_;
}

}  // namespace hudsim::play
