#include "tools/play/play_window.h"

#include <SDL.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <cmath>
#include <fmt/format.h>
#include <optional>
#include <thread>

#include "hud/hud.h"
#include "hud/scene/scene.h"
#include "tools/play/play_audio.h"
#include "tools/play/play_devices.h"
#include "tools/play/play_screens.h"
#include "tools/scenario_hud.h"
#include "tools/scene_view.h"

#ifndef HUDSIM_CONTENT_DIR
#define HUDSIM_CONTENT_DIR "content"
#endif

namespace hudsim::play {

namespace {

using Clock = std::chrono::steady_clock;

constexpr const char* kDisplayHint =
    "play needs a display: run it on a desktop, or headless under a virtual X server "
    "(`xvfb-run -a hudsim play ...`; Debian packages xvfb and xauth, which tools/setup.sh installs)";

// The SDL window and its surface. The scene is drawn on the headless GL context (as `hudsim run
// --frames` draws it) and read back, because the HUD is composited on the CPU (OpenCV) anyway; the
// finished frame is then copied onto the window's surface (X11: a shared-memory image). Presenting
// through a GL window instead would cost a texture upload and a full-screen textured draw: on
// Mesa's llvmpipe that draw alone took ~20 ms of CPU a frame at 1280x720, as much as the whole
// single-sampled scene, against ~2 ms for the copy.
class Window {
 public:
  Window(cv::Size size, bool fullscreen, std::string& why) {
    if (SDL_InitSubSystem(SDL_INIT_VIDEO) != 0) {
      why = fmt::format("SDL cannot open the video subsystem ({}); {}", SDL_GetError(), kDisplayHint);
      return;
    }
    // The window's own framebuffer (X11: MIT-SHM), not SDL's "texture framebuffer": that one makes
    // an OpenGL context of its own (SDL even makes one to test the driver), which fails beside the
    // scene's EGL context on this thread (GLX BadAccess).
    SDL_SetHint(SDL_HINT_FRAMEBUFFER_ACCELERATION, "0");
    Uint32 flags = SDL_WINDOW_RESIZABLE;
    if (fullscreen) flags |= SDL_WINDOW_FULLSCREEN_DESKTOP;
    window_ = SDL_CreateWindow("hudsim play", SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, size.width, size.height, flags);
    if (!window_) {
      why = fmt::format("SDL cannot make a window ({}); {}", SDL_GetError(), kDisplayHint);
      return;
    }
    if (!SDL_GetWindowSurface(window_)) {
      why = fmt::format("SDL cannot give the window a surface ({}); {}", SDL_GetError(), kDisplayHint);
      return;
    }
    ok_ = true;
  }
  ~Window() {
    if (window_) SDL_DestroyWindow(window_);
  }
  bool ok() const { return ok_; }

  // Copies a BGR frame onto the window, letterboxed (scaled to the largest rectangle of its aspect,
  // centred) when the window's size differs, and shows it.
  void present(const cv::Mat& bgr) {
    SDL_Surface* surface = SDL_GetWindowSurface(window_);  // a new one after a resize
    if (!surface || bgr.empty() || bgr.type() != CV_8UC3) return;
    const cv::Size size(surface->w, surface->h);
    const cv::Mat* frame = &bgr;
    if (size != bgr.size()) {
      fitted_.create(size, CV_8UC3);
      fitted_.setTo(cv::Scalar::all(0));
      const double scale = std::min(double(size.width) / bgr.cols, double(size.height) / bgr.rows);
      const cv::Size inner(std::max(1, int(bgr.cols * scale)), std::max(1, int(bgr.rows * scale)));
      cv::resize(bgr, fitted_(cv::Rect((size.width - inner.width) / 2, (size.height - inner.height) / 2, inner.width,
                                       inner.height)),
                 inner, 0, 0, cv::INTER_LINEAR);
      frame = &fitted_;
    }
    if (SDL_MUSTLOCK(surface) && SDL_LockSurface(surface) != 0) return;
    const SDL_PixelFormat* f = surface->format;
    if (f->BytesPerPixel == 4 && f->Rmask == 0x00ff0000u && f->Gmask == 0x0000ff00u && f->Bmask == 0x000000ffu) {
      cv::Mat target(size, CV_8UC4, surface->pixels, static_cast<std::size_t>(surface->pitch));  // B, G, R, X bytes
      cv::cvtColor(*frame, target, cv::COLOR_BGR2BGRA);
    } else {  // any other format: SDL converts
      SDL_ConvertPixels(size.width, size.height, SDL_PIXELFORMAT_BGR24, frame->data, static_cast<int>(frame->step),
                        f->format, surface->pixels, surface->pitch);
    }
    if (SDL_MUSTLOCK(surface)) SDL_UnlockSurface(surface);
    SDL_UpdateWindowSurface(window_);
  }

 private:
  SDL_Window* window_ = nullptr;
  bool ok_ = false;
  cv::Mat fitted_;
};

// The HUD of a snapshot, as the HUD system of `hudsim run` renders it (tools/scenario_job.cpp).
class SnapshotHud {
 public:
  SnapshotHud(const dsl::HudLayout& layout, const PlaySession& session, const dsl::ScenarioDesc& sc)
      : model_(layout), renderer_(model_) {
    for (const auto& name : model_.signals()) slots_.push_back(session.signal_index(name));
    values_.resize(slots_.size());
    for (const auto& b : sc.breakdowns)
      if (!b.image.empty()) renderer_.preload_image(b.image);
    for (const auto& a : sc.alarms)
      if (!a.image.empty()) renderer_.preload_image(a.image);
  }
  const cv::Mat& render(const PlaySnapshot& s, cv::Size size) {
    for (std::size_t i = 0; i < slots_.size(); ++i)
      values_[i] = slots_[i] && *slots_[i] < s.signals.size() ? s.signals[*slots_[i]] : 0.0;
    const std::size_t gauges = model_.gauge_count();
    highlight_.assign(gauges, hud::Highlight::none);
    const bool phase_on = std::fmod(std::max(0.0, s.t) * 2.0, 1.0) < 0.6;
    for (std::size_t g = 0; g < gauges; ++g) {
      if (g < s.highlight_rgb.size()) highlight_[g] = tools::highlight_of(s.highlight_rgb[g]);
      if (g < s.blink.size() && s.blink[g]) highlight_[g] = phase_on ? hud::Highlight::warning : hud::Highlight::none;
    }
    hud::FrameInput in;
    in.values = values_;
    in.time = s.t;
    if (s.visible.size() == gauges) in.visible = s.visible;
    in.highlight = highlight_;
    in.title = s.title;
    in.message = s.message;
    if (s.banner) {
      in.banner.active = true;
      in.banner.text = s.banner_text;
      in.banner.detail = s.banner_detail;
      in.banner.image = s.banner_image;
      in.banner.priority = s.banner_priority == dsl::AlarmPriority::danger    ? dsl::BannerPriority::danger
                           : s.banner_priority == dsl::AlarmPriority::warning ? dsl::BannerPriority::warning
                                                                              : dsl::BannerPriority::info;
      in.banner.blink = s.banner_blink;
    }
    return renderer_.render(in, size);
  }

 private:
  hud::HudModel model_;
  hud::HudRenderer renderer_;
  std::vector<std::optional<std::size_t>> slots_;
  std::vector<double> values_;
  std::vector<hud::Highlight> highlight_;
};

// Sound parameters from a snapshot's signals.
class SoundFeed {
 public:
  SoundFeed(const PlaySession& session, const tools::JobContent& content) {
    speed_ = session.signal_index("engine.speed");
    load_ = session.signal_index("engine.fuel_command");
    for (const auto& v : content.machine.hydraulics.directional_valves)
      if (auto i = session.signal_index("hydraulics." + v.name + ".spool")) valves_.push_back(*i);
    for (const auto& r : content.machine.hydraulics.relief_valves)
      if (auto i = session.signal_index("hydraulics." + r.name + ".flow")) reliefs_.push_back({*i, r.rated_flow});
  }
  void update(const PlaySnapshot& s, SoundParams& p) const {
    const auto get = [&](std::size_t i) { return i < s.signals.size() && std::isfinite(s.signals[i]) ? s.signals[i] : 0.0; };
    p.engine_speed.store(speed_ ? static_cast<float>(get(*speed_)) : 0.0f);
    p.load.store(load_ ? static_cast<float>(get(*load_)) : 0.0f);
    double valves = 0.0, relief = 0.0;
    for (auto i : valves_) valves = std::max(valves, std::fabs(get(i)));
    for (const auto& [i, rated] : reliefs_) relief = std::max(relief, rated > 0 ? std::fabs(get(i)) / rated : 0.0);
    p.valves.store(static_cast<float>(std::min(1.0, valves)));
    p.relief.store(static_cast<float>(std::min(1.0, relief)));
    int alarm = 0;
    if (s.banner)
      alarm = s.banner_priority == dsl::AlarmPriority::danger ? 3 : s.banner_priority == dsl::AlarmPriority::warning ? 2 : 1;
    p.alarm.store(s.banner_blink || s.outcome == engine::Outcome::kBreakdown ? alarm : 0);
  }
  std::size_t valves() const { return valves_.size(); }
  std::size_t reliefs() const { return reliefs_.size(); }

 private:
  std::optional<std::size_t> speed_, load_;
  std::vector<std::size_t> valves_;
  std::vector<std::pair<std::size_t, double>> reliefs_;
};

// The scene's samples per pixel when --msaa is not given: frame rate before smooth edges. On a
// software rasteriser 4x MSAA costs about 2.5 times the single-sampled frame (README, scene_bench),
// which would halve the frame rate of a 2-core machine; on a GPU it is almost free.
int default_samples(const std::string& gl_renderer) {
  for (const char* software : {"llvmpipe", "softpipe", "swrast", "Software Rasterizer"})
    if (gl_renderer.find(software) != std::string::npos) return 1;
  return 4;
}

PlayStats make_stats(const PlayResult& r, const std::vector<double>& frame_ms, double wall_s) {
  PlayStats s;
  const engine::TimingSummary& t = r.run.timing;
  s.steps = t.step.count;
  s.step_median_us = t.step.median_ns * 1e-3;
  s.step_p99_us = t.step.p99_ns * 1e-3;
  s.step_max_us = t.step.max_ns * 1e-3;
  s.overruns = t.overruns;
  s.slow = t.slow;
  s.late_starts = t.late_starts;
  s.h_us = t.h * 1e6;
  s.frames = static_cast<std::int64_t>(frame_ms.size());
  s.fps = wall_s > 0 ? static_cast<double>(frame_ms.size()) / wall_s : 0.0;
  if (!frame_ms.empty()) {
    std::vector<double> sorted = frame_ms;
    std::sort(sorted.begin(), sorted.end());
    s.frame_median_ms = sorted[sorted.size() / 2];
    s.frame_p99_ms = sorted[std::min(sorted.size() - 1, static_cast<std::size_t>(std::ceil(0.99 * sorted.size())) - 1)];
  }
  return s;
}

}  // namespace

int run_play(const PlayOptions& options_in) {
  PlayOptions o = options_in;
  if (o.scenario.empty()) o.scenario = tools::kDefaultScenario;
  if (o.controls.empty()) o.controls = HUDSIM_CONTENT_DIR "/controls/default.controls";
  scene::CameraKind camera_kind = tools::camera_from_name(o.camera);  // throws SceneUnavailable
  const cv::Size size = tools::parse_frame_size(o.frame_size, "--frame-size");
  const tools::JobContent content = tools::load_job_content(o.scenario);  // throws std::invalid_argument
  dsl::InputMapDesc map;
  {
    dsl::Session session;
    if (!dsl::load_input_map(session, o.controls, map)) throw std::invalid_argument(session.diags.render_text());
  }
  std::optional<InputScript> script;
  if (!o.input_script.empty()) script = load_input_script(o.input_script);  // throws engine::TextError

  std::string why;
  // The scene's GL context: headless (EGL, Mesa's surfaceless platform), current on this thread;
  const std::unique_ptr<scene::GlContext> gl = scene::GlContext::create_headless(why);
  if (!gl) throw tools::SceneUnavailable("play's scene view needs OpenGL 3.3: " + why);
  Window window(size, o.fullscreen, why);
  if (!window.ok()) throw tools::SceneUnavailable(why);
  PlaySession session(content, map, o, script ? &*script : nullptr);
  session.start_attempt();  // builds attempt 1 (its thread runs it at once; it waits for nothing)
  // The first attempt starts at once and would run behind the start screen: hold it paused there.
  if (!script) session.command(Command::kPause);

  const scene::SceneDesc desc = tools::make_scene_desc(content, session.plugin());
  scene::SceneOptions render;
  render.samples = o.msaa > 0 ? o.msaa : default_samples(gl->renderer());
  std::unique_ptr<scene::SceneRenderer> renderer;
  try {
    renderer = std::make_unique<scene::SceneRenderer>(desc, size, render);
  } catch (const std::exception& e) {
    throw tools::SceneUnavailable(fmt::format("the scene cannot start on {}: {}", gl->renderer(), e.what()));
  }
  scene::SceneCamera camera(camera_kind);
  camera.set_map_area(desc.map_area[0], desc.map_area[1], desc.map_area[2], desc.map_area[3]);
  const cv::Rect hud_area = scene::hud_area_in_view(content.hud.viewing, size);
  std::unique_ptr<SnapshotHud> hud;
  if (!content.hud.empty()) hud = std::make_unique<SnapshotHud>(content.hud, session, content.scenario);
  PlayScreens screens(size);
  Devices devices(map);
  SoundParams sound;
  std::unique_ptr<AudioOutput> audio;
  if (o.sound) {
    audio = std::make_unique<AudioOutput>(sound);
    if (!audio->ok()) fmt::print(stderr, "hudsim play: note: no sound: {}\n", audio->why());
  }
  const SoundFeed feed(session, content);
  fmt::print("hudsim play: trainee '{}', scenario '{}' ({}), {} on {}, devices: {}{}\n", o.trainee, content.scenario.name,
             o.scenario, script ? "the input script '" + o.input_script + "'" : std::string("live input"),
             fmt::format("{} at {} sample{} a pixel{}", gl->renderer(), render.samples, render.samples == 1 ? "" : "s",
                         o.msaa > 0 ? "" : " (--msaa 0: chosen for this renderer)"),
             devices.describe(), audio && audio->ok() ? ", sound through SDL's '" + audio->driver() + "' driver" : "");

  enum class Screen { kStart, kRunning, kEnd } screen = Screen::kStart;
  cv::Mat view;
  std::vector<double> frame_ms;
  frame_ms.reserve(1 << 16);
  std::size_t next_camera_event = 0;
  double last_t = -1.0;
  std::uint64_t last_attempt = 0;
  Clock::time_point run_began = Clock::now(), last_frame = Clock::now();
  const auto frame_period = std::chrono::duration<double>(1.0 / std::max(1.0, o.fps));
  PlayStats stats;
  bool quit = false, end_written = false;
  int exit_code = 1;
  const auto begin_run = [&] {
    frame_ms.clear();
    next_camera_event = 0;
    last_t = -1.0;
    renderer->clear_path();
    camera = scene::SceneCamera(camera_kind);
    camera.set_map_area(desc.map_area[0], desc.map_area[1], desc.map_area[2], desc.map_area[3]);
    run_began = last_frame = Clock::now();
    screen = Screen::kRunning;
    end_written = false;
  };
  const auto set_camera = [&](scene::CameraKind k) {
    camera_kind = k;
    camera = scene::SceneCamera(k);
    camera.set_map_area(desc.map_area[0], desc.map_area[1], desc.map_area[2], desc.map_area[3]);
    last_t = -1.0;
  };
  if (script) begin_run();

  while (!quit) {
    const Clock::time_point frame_began = Clock::now();
    SDL_Event e;
    while (SDL_PollEvent(&e)) {
      if (devices.handle(e)) continue;
      if (e.type == SDL_QUIT) quit = true;
      if (e.type != SDL_KEYDOWN || e.key.repeat) continue;
      const SDL_Scancode k = e.key.keysym.scancode;
      if (k == SDL_SCANCODE_ESCAPE) quit = true;
      if (screen == Screen::kStart && k == SDL_SCANCODE_RETURN) {
        session.command(Command::kPause);  // resumes the held first attempt
        begin_run();
      } else if (screen == Screen::kEnd && k == SDL_SCANCODE_RETURN) {
        session.start_attempt();
        begin_run();
      } else if (screen == Screen::kRunning) {
        if (k == SDL_SCANCODE_P) session.command(Command::kPause);
        if (k == SDL_SCANCODE_R) {
          session.start_attempt();
          begin_run();
        }
        if (k == SDL_SCANCODE_C)
          set_camera(camera_kind == scene::CameraKind::kCabin   ? scene::CameraKind::kChase
                     : camera_kind == scene::CameraKind::kChase ? scene::CameraKind::kTop
                                                                : scene::CameraKind::kCabin);
        if (k == SDL_SCANCODE_F1) set_camera(scene::CameraKind::kCabin);
        if (k == SDL_SCANCODE_F2) set_camera(scene::CameraKind::kChase);
        if (k == SDL_SCANCODE_F3) set_camera(scene::CameraKind::kTop);
      }
    }
    if (quit && screen == Screen::kRunning && !session.ended()) {
      session.command(Command::kQuit);  // the attempt ends and writes its report
      while (!session.ended()) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    devices.read(session.devices().write_slot());
    session.devices().publish();

    const cv::Mat* shown = nullptr;
    if (screen == Screen::kStart) {
      shown = &screens.start(o.trainee, content.scenario.name, content.machine.name, o.controls, false);
      sound.muted.store(true);
    } else if (screen == Screen::kRunning) {
      session.snapshots().take();
      const PlaySnapshot& s = session.snapshots().read_slot();
      if (s.attempt == session.attempt()) {
        if (s.attempt != last_attempt) last_attempt = s.attempt, last_t = -1.0;
        if (script)
          for (; next_camera_event < script->events.size() && script->events[next_camera_event].t <= s.t; ++next_camera_event)
            if (script->events[next_camera_event].kind == ScriptEvent::Kind::camera)
              set_camera(*scene::parse_camera(script->events[next_camera_event].camera));
        scene::SceneFrame frame;
        frame.poses = s.poses;
        frame.sand_height = s.sand;
        frame.particles = std::span<const float>(s.particles.data(), 3 * s.particle_count);
        frame.time = s.t;
        renderer->trace_path(frame);
        camera.update(desc, frame, last_t < 0 ? 0.0 : std::max(0.0, s.t - last_t));
        last_t = s.t;
        renderer->render(frame, camera).copyTo(view);
        if (hud) scene::compose_view(view, hud->render(s, hud_area.size()), hud_area);
        if (s.paused || session.paused()) screens.pause_over(view);
        feed.update(s, sound);
        sound.muted.store(s.paused || session.paused());
        shown = &view;
      }
      if (session.ended()) {
        session.join();
        const double wall = std::chrono::duration<double>(Clock::now() - run_began).count();
        stats = make_stats(session.result(), frame_ms, wall);
        const PlayResult& r = session.result();
        exit_code = r.exit_code;
        fmt::print("hudsim play: {}\n", r.outcome_line);
        fmt::print("{}\n", stats.format());
        fmt::print("physics thread: {}; memory {}\n",
                   session.realtime() ? "real-time scheduling (SCHED_FIFO, priority 10)"
                                      : "normal scheduling (no permission for SCHED_FIFO)",
                   session.memory_locked() ? "locked (mlockall)" : "not locked (no permission for mlockall)");
        if (map.motion.present && o.motion)
          fmt::print("motion platform: {} datagrams to {}:{} ({} not sent)\n", r.motion_sent, map.motion.host,
                     map.motion.port, r.motion_dropped);
        if (!o.screenshot.empty() && !view.empty() && !cv::imwrite(o.screenshot, view))
          fmt::print(stderr, "hudsim play: error: cannot write '{}'\n", o.screenshot);
        screen = Screen::kEnd;
        if (script || r.quit) quit = true;  // a scripted session, or Escape: the end screen's one frame
      }
    }
    if (screen == Screen::kEnd) {
      shown = &screens.end(o.trainee, session.result(), stats);
      sound.muted.store(true);
      if (!o.screenshot.empty() && !end_written) {
        const std::filesystem::path p(o.screenshot);
        const std::string end_file = (p.parent_path() / (p.stem().string() + "_end.png")).string();
        if (!cv::imwrite(end_file, *shown)) fmt::print(stderr, "hudsim play: error: cannot write '{}'\n", end_file);
        end_written = true;
      }
    }
    if (shown) window.present(*shown);
    const Clock::time_point now = Clock::now();
    if (screen == Screen::kRunning && shown) frame_ms.push_back(std::chrono::duration<double, std::milli>(now - last_frame).count());
    last_frame = now;
    const auto next = frame_began + std::chrono::duration_cast<Clock::duration>(frame_period);
    if (now < next) std::this_thread::sleep_until(next);
  }
  if (!session.ended()) {  // quit from the start screen: the held attempt ends without a report
    session.command(Command::kRestart);
    session.join();
    return 0;
  }
  session.join();
  return exit_code;
}

}  // namespace hudsim::play
