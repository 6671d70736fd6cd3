// The sound of `hudsim play`, synthesised sample by sample (no samples on disk):
//   engine      harmonics of the firing frequency f = (engine speed / 2 pi) (cylinders / 2) (a
//               four-stroke engine fires every other turn), its half-order rumble and a little noise;
//               louder and brighter with load (the governor's fuel command)
//   hydraulics  the pump's whine at its piston frequency while valves are open, louder and noisier
//               when the relief valve blows
//   alarms      tones per priority: danger a fast two-tone, warning a steady beep, info a slow chime
// The parameters are atomics written by the drawing thread and read by the audio callback, which
// smooths them per sample: a late frame only holds the last values, the sound never stutters.
#pragma once

#include <atomic>
#include <cstdint>
#include <span>

namespace hudsim::play {

struct SoundParams {
  std::atomic<float> engine_speed{0.0f};  // rad/s
  std::atomic<float> load{0.0f};          // 0..1
  std::atomic<float> valves{0.0f};        // 0..1, the largest spool opening
  std::atomic<float> relief{0.0f};        // 0..1, relief flow over its rated flow
  std::atomic<int> alarm{0};              // 0 none, 1 info, 2 warning, 3 danger
  std::atomic<float> volume{0.6f};        // master, 0..1
  std::atomic<bool> muted{false};         // paused, start and end screens
};

struct SynthConfig {
  int cylinders = 4;
  int pump_pistons = 9;
  double sample_rate = 48000.0;
};

class EngineSynth {
 public:
  explicit EngineSynth(SynthConfig config = {}) : config_(config) {}
  // Fills `out` (mono, -1..1) from the current parameters. No allocation, no lock.
  void render(const SoundParams& params, std::span<float> out);
  // The engine's firing frequency in Hz at an engine speed in rad/s.
  double firing_frequency(double engine_speed) const;
  const SynthConfig& config() const { return config_; }

 private:
  SynthConfig config_;
  double speed_ = 0, load_ = 0, valves_ = 0, relief_ = 0, gain_ = 0;  // smoothed
  double engine_phase_ = 0, pump_phase_ = 0, alarm_phase_ = 0, alarm_clock_ = 0;
  std::uint32_t noise_ = 0x9e3779b9u;
  double noise_lp_ = 0;
};

}  // namespace hudsim::play
