// What the scenario runtime shows, as a HUD frame's inputs: gauge visibility, highlights (a rule's
// colour as the palette role nearest to it), blinks (a 2 Hz highlight), the message area and the
// banner. Shared by `hudsim run` (the HUD system) and `hudsnap --task` (the instructor's preview).
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "engine/engine_scenario.h"
#include "hud/hud.h"

namespace hudsim::tools {

// The palette role of a scenario colour (0xRRGGBB, 0 = none): green-ish is `recommended`, red is
// `danger`, amber/orange/yellow is `warning`, anything else `primary`.
inline hud::Highlight highlight_of(std::uint32_t rgb) {
  if (rgb == 0) return hud::Highlight::none;
  const int r = (rgb >> 16) & 0xff, g = (rgb >> 8) & 0xff, b = rgb & 0xff;
  if (g > r && g > b) return hud::Highlight::recommended;
  if (r > 160 && g < 80) return hud::Highlight::danger;
  if (r > 160 && g >= 80) return hud::Highlight::warning;
  return hud::Highlight::primary;
}

// Fills `in` (visible, highlight, title, message, banner) from the runtime at time t; `highlight`
// is the caller's buffer (one per gauge), kept so that `in` may point into it.
inline void fill_frame(const engine::ScenarioRuntime& rt, std::size_t gauges, double t,
                       std::vector<hud::Highlight>& highlight, hud::FrameInput& in) {
  highlight.resize(gauges);
  const auto rgb = rt.highlight_rgb();
  const auto blink = rt.blinking();
  const bool phase_on = std::fmod(std::max(0.0, t) * 2.0, 1.0) < 0.6;  // scenario blinks at 2 Hz
  for (std::size_t g = 0; g < gauges; ++g) {
    highlight[g] = g < rgb.size() ? highlight_of(rgb[g]) : hud::Highlight::none;
    if (g < blink.size() && blink[g]) highlight[g] = phase_on ? hud::Highlight::warning : hud::Highlight::none;
  }
  if (rt.visible().size() == gauges) in.visible = rt.visible();
  in.highlight = highlight;
  in.title = rt.title();
  in.message = rt.message();
  in.banner = {};
  if (const engine::BannerState& b = rt.banner(); b.active) {
    in.banner.active = true;
    in.banner.text = *b.text;
    in.banner.detail = *b.detail;
    in.banner.image = *b.image;
    in.banner.priority = b.priority == dsl::AlarmPriority::danger    ? dsl::BannerPriority::danger
                         : b.priority == dsl::AlarmPriority::warning ? dsl::BannerPriority::warning
                                                                     : dsl::BannerPriority::info;
    in.banner.blink = b.blink;
  }
}

}  // namespace hudsim::tools
