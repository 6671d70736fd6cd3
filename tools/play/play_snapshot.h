// What the physics thread hands the drawing thread in `hudsim play`, 60 times a simulated second
// through a TripleBuffer (play_triple_buffer.h): the bodies' poses, the sand surface and particles,
// every signal's value, and what the scenario shows on the HUD. The slots' buffers are sized once
// before the session starts, so publishing copies and never allocates (strings keep their capacity).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/engine_scenario.h"
#include "hud/scene/scene_types.h"

namespace hudsim::play {

struct PlaySnapshot {
  std::uint64_t attempt = 0;   // 1 for the first run, +1 for each restart
  double t = 0.0;              // s, simulated
  bool paused = false;
  std::vector<scene::BodyPose> poses;
  std::vector<float> sand;       // surface heights (the sand grid; empty: no sand field)
  std::vector<float> particles;  // (n x 3)
  std::size_t particle_count = 0;
  std::vector<double> signals;   // the bus's values (SignalId index)
  // The scenario's HUD state (engine/engine_scenario.h).
  std::vector<std::uint8_t> visible, blink;
  std::vector<std::uint32_t> highlight_rgb;
  std::string title, message;
  bool banner = false, banner_blink = false;
  std::string banner_text, banner_detail, banner_image;
  dsl::AlarmPriority banner_priority = dsl::AlarmPriority::warning;
  double score = 0.0;
  engine::Outcome outcome = engine::Outcome::kRunning;
};

}  // namespace hudsim::play
