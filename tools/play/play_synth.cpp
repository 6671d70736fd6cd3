#include "tools/play/play_synth.h"

#include <algorithm>
#include <cmath>

namespace hudsim::play {

namespace {
constexpr double kTwoPi = 6.283185307179586;
}

double EngineSynth::firing_frequency(double engine_speed) const {
  return std::max(0.0, engine_speed) / kTwoPi * (config_.cylinders / 2.0);
}

void EngineSynth::render(const SoundParams& p, std::span<float> out) {
  const double fs = config_.sample_rate;
  const auto finite = [](float v, double lo, double hi) { return std::isfinite(v) ? std::clamp<double>(v, lo, hi) : lo; };
  const double speed_t = finite(p.engine_speed.load(std::memory_order_relaxed), 0.0, 1000.0);
  const double load_t = finite(p.load.load(std::memory_order_relaxed), 0.0, 1.0);
  const double valves_t = finite(p.valves.load(std::memory_order_relaxed), 0.0, 1.0);
  const double relief_t = finite(p.relief.load(std::memory_order_relaxed), 0.0, 1.0);
  const double gain_t = p.muted.load(std::memory_order_relaxed) ? 0.0 : finite(p.volume.load(std::memory_order_relaxed), 0.0, 1.0);
  const int alarm = std::clamp(p.alarm.load(std::memory_order_relaxed), 0, 3);
  // Parameters glide with a 20 ms time constant (no zipper noise when a frame updates them).
  const double glide = 1.0 - std::exp(-1.0 / (0.02 * fs));
  for (float& sample : out) {
    speed_ += glide * (speed_t - speed_);
    load_ += glide * (load_t - load_);
    valves_ += glide * (valves_t - valves_);
    relief_ += glide * (relief_t - relief_);
    gain_ += glide * (gain_t - gain_);
    // White noise (xorshift), low-passed for the engine's roughness and the relief valve's hiss.
    noise_ ^= noise_ << 13, noise_ ^= noise_ >> 17, noise_ ^= noise_ << 5;
    const double white = static_cast<double>(noise_) / 2147483648.0 - 1.0;
    noise_lp_ += 0.15 * (white - noise_lp_);

    const double f = firing_frequency(speed_);
    engine_phase_ = std::fmod(engine_phase_ + f / fs, 2.0);  // 0..2: two firing periods (the half order)
    const double a = kTwoPi * engine_phase_;
    const double running = std::min(1.0, speed_ / 50.0);  // silent when stopped
    const double bright = 0.15 + 0.35 * load_;
    double engine = 0.0;
    engine += std::sin(a);                       // firing frequency
    engine += bright * std::sin(2.0 * a);        // harmonics, stronger under load
    engine += 0.5 * bright * std::sin(3.0 * a);
    engine += 0.25 * bright * std::sin(4.0 * a);
    engine += 0.2 * std::sin(0.5 * a);           // half order: the uneven firing's rumble
    engine = (engine / 2.2 + 0.15 * noise_lp_) * running * (0.45 + 0.55 * load_);

    const double pump_f = std::max(0.0, speed_) / kTwoPi * config_.pump_pistons;
    pump_phase_ = std::fmod(pump_phase_ + pump_f / fs, 1.0);
    const double whine_level = running * (0.12 * valves_ + 0.3 * relief_);
    const double whine = whine_level * (std::sin(kTwoPi * pump_phase_) + 0.3 * std::sin(2.0 * kTwoPi * pump_phase_)) / 1.3 +
                         0.25 * relief_ * running * white;

    double tone = 0.0;
    if (alarm > 0) {
      alarm_clock_ = std::fmod(alarm_clock_ + 1.0 / fs, 4.0);
      double freq = 0.0, on = 0.0;
      if (alarm == 3) {  // danger: 880 / 660 Hz alternating four times a second
        freq = std::fmod(alarm_clock_ * 4.0, 2.0) < 1.0 ? 880.0 : 660.0;
        on = 1.0;
      } else if (alarm == 2) {  // warning: 660 Hz, 0.25 s on, 0.25 s off
        freq = 660.0;
        on = std::fmod(alarm_clock_ * 2.0, 1.0) < 0.5 ? 1.0 : 0.0;
      } else {  // info: a 523 Hz chime once a second, decaying
        freq = 523.25;
        on = std::exp(-6.0 * std::fmod(alarm_clock_, 1.0));
      }
      alarm_phase_ = std::fmod(alarm_phase_ + freq / fs, 1.0);
      tone = 0.3 * on * std::sin(kTwoPi * alarm_phase_);
    } else {
      alarm_clock_ = 0.0;
    }
    const double mix = gain_ * (0.6 * engine + whine + tone);
    sample = static_cast<float>(std::clamp(mix, -1.0, 1.0));
  }
}

}  // namespace hudsim::play
