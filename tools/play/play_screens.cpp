#include "tools/play/play_screens.h"

#include <fmt/format.h>

#include <cmath>

namespace hudsim::play {

std::string PlayStats::format() const {
  std::string why;
  for (const engine::SlowStep& st : slow)
    why += fmt::format("\n  overrun at step {}: {:.1f} us wall, {:.1f} us on the CPU, {} page faults, switches {} voluntary "
                       "and {} involuntary: {}", st.step, st.wall_ns * 1e-3, st.cpu_ns * 1e-3,
                       st.minor_faults + st.major_faults, st.voluntary_switches, st.involuntary_switches, st.cause());
  return why.empty() ? base() : base() + why;
}

std::string PlayStats::base() const {
  return fmt::format(
      "step time over {} steps of h = {:.0f} us: median {:.1f} us, p99 {:.1f} us, max {:.1f} us; overruns of h: {}; "
      "steps started more than h/10 late: {}\nframes: {} at {:.1f} frames per second (frame time median {:.1f} ms, p99 {:.1f} ms)",
      steps, h_us, step_median_us, step_p99_us, step_max_us, overruns, late_starts, frames, fps, frame_median_ms,
      frame_p99_ms);
}

PlayScreens::PlayScreens(cv::Size size) : size_(size) { list_.aspect = double(size.width) / size.height; }

void PlayScreens::text(double x, double y, double em, const std::string& s, dsl::HudColor c, hud::HAnchor h) {
  hud::Primitive p;
  p.kind = hud::PrimKind::text;
  p.style.color = c;
  p.center = {x * list_.aspect, y};
  p.text = s;
  p.em = em;
  p.h = h;
  p.v = hud::VAnchor::baseline;
  list_.prims.push_back(std::move(p));
}

const cv::Mat& PlayScreens::draw() {
  layer_.create(size_, CV_8UC4);
  layer_.setTo(cv::Scalar::all(0));
  raster_.draw(list_, palette_, layer_);
  image_.create(size_, CV_8UC3);
  image_.setTo(cv::Scalar(46, 34, 26));  // a dark blue-grey slate
  hud::composite_over(layer_, image_, cv::Rect({0, 0}, size_));
  list_.clear();
  return image_;
}

const cv::Mat& PlayScreens::start(const std::string& trainee, const std::string& scenario, const std::string& machine,
                                  const std::string& controls, bool scripted) {
  const dsl::HudColor white = palette_.primary, green = palette_.recommended, amber = palette_.warning;
  text(0.5, 0.16, 0.075, "hudsim play", white, hud::HAnchor::center);
  text(0.5, 0.26, 0.045, "trainee: " + trainee, green, hud::HAnchor::center);
  text(0.5, 0.33, 0.038, scenario, white, hud::HAnchor::center);
  text(0.5, 0.385, 0.03, "machine: " + machine, white, hud::HAnchor::center);
  const char* keys[] = {"arrows: steer, throttle, brake      Space: clutch      E / Q: gear up / down      N: neutral",
                        "W / S: lift      A / D: tilt      B: parking brake      K: acknowledge an alarm",
                        "P: pause      R: restart      C or F1-F3: camera      Esc: quit",
                        "game controller: sticks, triggers and shoulder buttons (see the controls file)"};
  double y = 0.5;
  for (const char* k : keys) text(0.5, y, 0.027, k, white, hud::HAnchor::center), y += 0.05;
  text(0.5, y + 0.02, 0.024, "controls: " + controls, white, hud::HAnchor::center);
  text(0.5, 0.88, 0.05, scripted ? "input script: starting" : "press Enter to start", amber, hud::HAnchor::center);
  return draw();
}

const cv::Mat& PlayScreens::end(const std::string& trainee, const PlayResult& r, const PlayStats& s) {
  const dsl::HudColor white = palette_.primary, green = palette_.recommended, red = palette_.danger, amber = palette_.warning;
  const report::RunReport& rep = r.report;
  const bool ok = r.exit_code == 0;
  std::string head = rep.outcome.empty() ? std::string("ended") : rep.outcome;
  if (!rep.breakdown.empty()) head += " (" + rep.breakdown + ")";
  text(0.5, 0.1, 0.06, head, ok ? green : red, hud::HAnchor::center);
  text(0.5, 0.165, 0.032, fmt::format("{}: score {:.1f}{}   in {:.1f} s", trainee, rep.score,
                                      rep.passed ? " (passed)" : !std::isnan(rep.pass_mark) ? fmt::format(" (pass: {:.0f})", rep.pass_mark) : "",
                                      rep.sim_time_s),
       white, hud::HAnchor::center);
  if (!rep.breakdown_message.empty()) text(0.5, 0.215, 0.028, rep.breakdown_message, amber, hud::HAnchor::center);
  double y = 0.29;
  text(0.08, y, 0.03, "score", white);
  y += 0.05;
  for (const auto& line : rep.score_lines) {
    if (y > 0.68) break;
    text(0.1, y, 0.024, line.name, white);
    text(0.35, y, 0.02, line.detail.substr(0, 70), white);
    text(0.92, y, 0.024, fmt::format("{:+.1f}", line.points), line.points < 0 ? red : green, hud::HAnchor::right);
    y += 0.037;
  }
  y = std::max(y + 0.02, 0.72);
  text(0.08, y, 0.026,
       fmt::format("sand delivered {:.0f} kg   fuel used {:.1f} %   largest roll {:.1f} deg   tasks {}   cycles {}",
                   std::isnan(rep.sand_delivered_kg) ? 0.0 : rep.sand_delivered_kg,
                   std::isnan(rep.fuel_used_pct) ? 0.0 : rep.fuel_used_pct,
                   std::isnan(rep.max_roll_deg) ? 0.0 : rep.max_roll_deg, rep.tasks_completed, rep.cycles),
       white);
  text(0.08, y + 0.05, 0.024,
       fmt::format("step time: median {:.1f} us, p99 {:.1f} us of h = {:.0f} us; overruns {} of {} steps", s.step_median_us,
                   s.step_p99_us, s.h_us, s.overruns, s.steps),
       s.overruns ? amber : green);
  text(0.08, y + 0.09, 0.024,
       fmt::format("drawing: {} frames, {:.1f} frames a second (median {:.1f} ms, p99 {:.1f} ms)", s.frames, s.fps,
                   s.frame_median_ms, s.frame_p99_ms),
       white);
  text(0.5, 0.96, 0.034, "Enter: play again      Esc: quit", amber, hud::HAnchor::center);
  return draw();
}

void PlayScreens::pause_over(cv::Mat& view) {
  view *= 0.45;
  text(0.5, 0.5, 0.09, "PAUSED", palette_.warning, hud::HAnchor::center);
  text(0.5, 0.6, 0.035, "P: continue      R: restart      Esc: quit", palette_.primary, hud::HAnchor::center);
  layer_.create(size_, CV_8UC4);
  layer_.setTo(cv::Scalar::all(0));
  raster_.draw(list_, palette_, layer_);
  hud::composite_over(layer_, view, cv::Rect({0, 0}, size_));
  list_.clear();
}

}  // namespace hudsim::play
