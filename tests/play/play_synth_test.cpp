// The synthesiser offline: the engine sound's strongest frequency is the firing frequency (a DFT
// of a rendered second), the output is finite and bounded, alarms sound at their tones, and
// silence is silence.
#include "tools/play/play_synth.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using hudsim::play::EngineSynth;
using hudsim::play::SoundParams;

namespace {

constexpr double kTwoPi = 6.283185307179586;

// |X(f)| of x at frequency f (a single DFT bin at any frequency).
double magnitude(const std::vector<float>& x, double f, double fs) {
  double re = 0, im = 0;
  for (std::size_t n = 0; n < x.size(); ++n) {
    const double a = kTwoPi * f * static_cast<double>(n) / fs;
    re += x[n] * std::cos(a), im -= x[n] * std::sin(a);
  }
  return std::hypot(re, im) / static_cast<double>(x.size());
}

// The frequency of the largest DFT magnitude on a 1 Hz grid in [lo, hi].
double dominant(const std::vector<float>& x, double lo, double hi, double fs) {
  double best = lo, best_m = -1;
  for (double f = lo; f <= hi; f += 1.0)
    if (double m = magnitude(x, f, fs); m > best_m) best_m = m, best = f;
  return best;
}

std::vector<float> render(EngineSynth& s, const SoundParams& p, double seconds) {
  std::vector<float> x(static_cast<std::size_t>(seconds * s.config().sample_rate));
  s.render(p, x);
  return x;
}

}  // namespace

TEST(EngineSynth, TheEngineSoundsAtItsFiringFrequency) {
  for (double rpm : {900.0, 1500.0, 2200.0}) {
    EngineSynth synth;  // four cylinders: firing frequency rpm / 30
    SoundParams p;
    p.engine_speed = static_cast<float>(rpm * kTwoPi / 60.0);
    p.load = 0.6f;
    render(synth, p, 0.5);  // the parameters glide in
    const auto x = render(synth, p, 1.0);
    const double f = synth.firing_frequency(p.engine_speed);
    EXPECT_NEAR(f, rpm / 30.0, 1e-3);
    EXPECT_NEAR(dominant(x, 10.0, 400.0, synth.config().sample_rate), std::round(f), 1.0) << rpm << " rpm";
  }
}

TEST(EngineSynth, OutputIsFiniteAndBoundedForAnyParameters) {
  // Out-of-range parameters are clamped; a non-finite one reads its rest value (NaN load: no load).
  EngineSynth synth;
  SoundParams p;
  p.engine_speed = 1e9f;
  p.load = std::nanf("");
  p.valves = 5.0f;
  p.relief = -3.0f;
  p.alarm = 7;
  p.volume = 5.0f;  // clamped to 1
  const auto x = render(synth, p, 0.5);
  double peak = 0;
  for (float v : x) {
    ASSERT_TRUE(std::isfinite(v));
    peak = std::max(peak, static_cast<double>(std::fabs(v)));
  }
  EXPECT_LE(peak, 1.0);
  EXPECT_GT(peak, 0.01);  // it does make a sound
}

TEST(EngineSynth, AlarmsSoundAtTheirTonesAndTheValvesWhine) {
  EngineSynth synth;
  SoundParams p;
  p.alarm = 2;  // warning: 660 Hz beeps, engine off
  render(synth, p, 0.2);
  auto x = render(synth, p, 1.0);
  EXPECT_NEAR(dominant(x, 400.0, 1000.0, synth.config().sample_rate), 660.0, 1.0);  // above the engine, around the tones
  p.alarm = 0;
  p.engine_speed = static_cast<float>(1500.0 * kTwoPi / 60.0);
  p.load = 0.0f;
  render(synth, p, 0.5);
  const auto quiet = render(synth, p, 1.0);
  p.valves = 1.0f;
  render(synth, p, 0.5);
  x = render(synth, p, 1.0);
  const double pump = 1500.0 / 60.0 * 9.0;  // nine pistons: 225 Hz
  EXPECT_GT(magnitude(x, pump, 48000.0), 5.0 * magnitude(quiet, pump, 48000.0));
}

TEST(EngineSynth, MutedIsSilent) {
  EngineSynth synth;
  SoundParams p;
  p.engine_speed = 150.0f;
  p.muted = true;
  const auto x = render(synth, p, 0.5);
  for (float v : x) ASSERT_EQ(v, 0.0f);
}
