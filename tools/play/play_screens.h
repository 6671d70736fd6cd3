// The start and end screens of `hudsim play` and the pause plate, drawn with the HUD's rasterizer
// (hud/hud_raster.h: the same font, halos and palette as the HUD) into BGR images the window
// presents like a scene frame.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "hud/hud.h"
#include "tools/play/play_session.h"

namespace hudsim::play {

// Step-time and frame-time figures of an attempt, as the end screen and --stats print them.
struct PlayStats {
  double step_median_us = 0, step_p99_us = 0, step_max_us = 0;
  std::int64_t steps = 0, overruns = 0, late_starts = 0;
  double h_us = 0;
  std::vector<engine::SlowStep> slow;  // the overruns' details (thread CPU time, faults, switches)
  std::int64_t frames = 0;
  double fps = 0, frame_median_ms = 0, frame_p99_ms = 0;
  std::string format() const;  // one paragraph, then a line per overrun
 private:
  std::string base() const;
};

class PlayScreens {
 public:
  explicit PlayScreens(cv::Size size);
  // The title screen: trainee, scenario, machine, the keys, "press Enter".
  const cv::Mat& start(const std::string& trainee, const std::string& scenario, const std::string& machine,
                       const std::string& controls, bool scripted);
  // The end screen: outcome, score breakdown, step-time statistics, "Enter: again, Esc: quit".
  const cv::Mat& end(const std::string& trainee, const PlayResult& r, const PlayStats& stats);
  // Darkens `view` in place and writes PAUSED over it.
  void pause_over(cv::Mat& view);

 private:
  void text(double x, double y, double em, const std::string& s, dsl::HudColor c, hud::HAnchor h = hud::HAnchor::left);
  const cv::Mat& draw();
  cv::Size size_;
  hud::Rasterizer raster_;
  hud::DrawList list_;
  dsl::HudPalette palette_;
  cv::Mat layer_, image_;
};

}  // namespace hudsim::play
