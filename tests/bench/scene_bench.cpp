// scene_bench: the scene + HUD frame of the default scenario, as the trainee sees it (the cabin
// camera, the full default HUD on the windshield), on the headless GL context. Not a timed test:
// prints ms_per_frame= and the triangle count, per camera and size. Two runs of N frames: the
// product's (the GL work asynchronous, as `hudsim run` draws), then one with a glFinish after each
// pass (SceneOptions::time_passes) that splits the frame into shadow, 3D, resolve, read-back, HUD
// render and HUD composite.
//   build/bin/scene_bench [--frames N] [--size WxH] [--camera C] [--samples S] [--shadow SIZE (0: none)]
//                         [--passes 0|1 (the second run; default 1)] [--save PNG (the last frame)]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "hud/hud.h"
#include "tools/scenario_hud.h"
#include "tools/scene_view.h"

using namespace hudsim;

int main(int argc, char** argv) {
  int frames = 40, samples = 4, shadow = 1024, passes = 1;
  std::string size_text = "1280x720", camera = "cabin", save;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--frames")) frames = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--size")) size_text = argv[i + 1];
    else if (!std::strcmp(argv[i], "--camera")) camera = argv[i + 1];
    else if (!std::strcmp(argv[i], "--samples")) samples = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--shadow")) shadow = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--passes")) passes = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--save")) save = argv[i + 1];
  }
  frames = std::max(1, frames);
  try {
    const tools::JobContent content = tools::load_job_content(tools::kDefaultScenario);
    physics::MachinePlugin plugin;
    plugin.load(content.machine, content.world);
    hud::HudModel model(content.hud);
    hud::HudRenderer hud_renderer(model);
    std::vector<double> values(model.signals().size(), 0.0);
    using Clock = std::chrono::steady_clock;
    auto ms_between = [](Clock::time_point a, Clock::time_point b) {
      return std::chrono::duration<double, std::milli>(b - a).count();
    };
    // CPU time of the whole process (the llvmpipe threads too): steadier than wall time when the
    // machine is shared, as it is while others build.
    auto cpu_ms = [] {
      timespec ts{};
      clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
      return 1e3 * double(ts.tv_sec) + 1e-6 * double(ts.tv_nsec);
    };
    auto median = [](std::vector<double> v) {
      std::sort(v.begin(), v.end());
      return v.empty() ? 0.0 : v[v.size() / 2];
    };
    for (int run = 0; run < (passes ? 2 : 1); ++run) {
      tools::SceneOutputOptions o;
      o.camera = camera;
      o.size = tools::parse_frame_size(size_text, "--size");
      o.render.samples = samples;
      o.render.shadow_size = shadow;
      o.render.time_passes = run == 1;
      tools::SceneRecorder rec(content, plugin, o);
      // Per frame: total, HUD render, shadow, 3D, resolve, read-back, HUD composite.
      std::vector<double> col[7], cpu;
      for (int k = -3; k < frames; ++k) {  // 3 frames of warm-up (shader compilation, first upload)
        const double c0 = cpu_ms();
        const auto t0 = Clock::now();
        for (std::size_t s = 0; s < values.size(); ++s) values[s] = 50.0 + 10.0 * std::sin(0.1 * k + s);
        hud::FrameInput in;
        in.values = values;
        in.time = 0.1 * k;
        const cv::Mat& layer = hud_renderer.render(in, rec.hud_area().size());
        const auto t1 = Clock::now();
        rec.capture(0.1 * k, 0.1, layer);
        const auto t2 = Clock::now();
        const double c1 = cpu_ms();
        if (k < 0) continue;
        cpu.push_back(c1 - c0);
        const auto& tm = rec.renderer().timings();
        const double v[7] = {ms_between(t0, t2), ms_between(t0, t1), tm.shadow_ms, tm.draw_ms,
                             tm.resolve_ms,      tm.readback_ms,     rec.last_compose_ms()};
        for (int c = 0; c < 7; ++c) col[c].push_back(v[c]);
      }
      if (run == 0 && !save.empty()) cv::imwrite(save, rec.last_frame());
      const double best = *std::min_element(col[0].begin(), col[0].end());
      if (run == 0) {
        std::printf("scene_bench: %s camera, %s, %d samples, shadow %d, on %s\n", camera.c_str(), size_text.c_str(),
                    samples, shadow, rec.gl_renderer().c_str());
        std::printf("ms_per_frame=%.2f (median of %d frames; the fastest %.2f: the machine is shared)\n", median(col[0]),
                    frames, best);
        std::printf("cpu_ms_per_frame=%.2f (median CPU time of all the process's threads; 2 cores)\n", median(cpu));
        std::printf("triangles=%zu (scene total %zu)\n", rec.renderer().timings().triangles,
                    rec.renderer().triangle_count());
      } else {
        std::printf("passes (glFinish after each, medians): total %.2f = HUD render %.2f, shadow %.2f, 3D %.2f, "
                    "resolve %.2f, read-back %.2f, HUD composite %.2f, rest %.2f (fastest total %.2f)\n",
                    median(col[0]), median(col[1]), median(col[2]), median(col[3]), median(col[4]), median(col[5]),
                    median(col[6]),
                    median(col[0]) - median(col[1]) - median(col[2]) - median(col[3]) - median(col[4]) -
                        median(col[5]) - median(col[6]),
                    best);
      }
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "scene_bench: error: %s\n", e.what());
    return 2;
  }
}
