// scene_bench: the scene + HUD frame of the default scenario, as the trainee sees it (the cabin
// camera, the full default HUD on the windshield), on the headless GL context. Not a timed test:
// prints ms_per_frame= and the triangle count, per camera and size.
//   build/bin/scene_bench [--frames N] [--size WxH] [--camera C] [--samples S] [--shadow SIZE (0: none)]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "hud/hud.h"
#include "tools/scenario_hud.h"
#include "tools/scene_view.h"

using namespace hudsim;

int main(int argc, char** argv) {
  int frames = 40, samples = 4, shadow = 1024;
  std::string size_text = "1280x720", camera = "cabin";
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--frames")) frames = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--size")) size_text = argv[i + 1];
    else if (!std::strcmp(argv[i], "--camera")) camera = argv[i + 1];
    else if (!std::strcmp(argv[i], "--samples")) samples = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--shadow")) shadow = std::atoi(argv[i + 1]);
  }
  try {
    const tools::JobContent content = tools::load_job_content(tools::kDefaultScenario);
    physics::MachinePlugin plugin;
    plugin.load(content.machine, content.world);
    tools::SceneOutputOptions o;
    o.camera = camera;
    o.size = tools::parse_frame_size(size_text, "--size");
    o.render.samples = samples;
    o.render.shadow_size = shadow;
    tools::SceneRecorder rec(content, plugin, o);
    hud::HudModel model(content.hud);
    hud::HudRenderer hud_renderer(model);
    std::vector<double> values(model.signals().size(), 0.0);
    using Clock = std::chrono::steady_clock;
    double hud_ms = 0, total_ms = 0, scene_ms = 0, shadow_ms = 0, resolve_ms = 0, best_ms = 1e300;
    for (int k = -3; k < frames; ++k) {  // 3 frames of warm-up (shader compilation, first upload)
      const auto t0 = Clock::now();
      for (std::size_t s = 0; s < values.size(); ++s) values[s] = 50.0 + 10.0 * std::sin(0.1 * k + s);
      hud::FrameInput in;
      in.values = values;
      in.time = 0.1 * k;
      const cv::Mat& layer = hud_renderer.render(in, rec.hud_area().size());
      const auto t1 = Clock::now();
      rec.capture(0.1 * k, 0.1, layer);
      const auto t2 = Clock::now();
      if (k < 0) continue;
      hud_ms += std::chrono::duration<double, std::milli>(t1 - t0).count();
      const double ms = std::chrono::duration<double, std::milli>(t2 - t0).count();
      total_ms += ms;
      best_ms = std::min(best_ms, ms);
      const auto& tm = rec.renderer().timings();
      shadow_ms += tm.shadow_ms, scene_ms += tm.draw_ms, resolve_ms += tm.resolve_ms;
    }
    const double n = frames > 0 ? frames : 1;
    std::printf("scene_bench: %s camera, %s, %d samples, on %s\n", camera.c_str(), size_text.c_str(), samples,
                rec.gl_renderer().c_str());
    std::printf("ms_per_frame=%.2f (HUD render %.2f, shadow %.2f, 3D draw %.2f, resolve+readback %.2f, rest %.2f)\n",
                total_ms / n, hud_ms / n, shadow_ms / n, scene_ms / n, resolve_ms / n,
                (total_ms - hud_ms - shadow_ms - scene_ms - resolve_ms) / n);
    std::printf("ms_min=%.2f (the fastest frame: the machine is shared)\n", best_ms);
    std::printf("triangles=%zu (scene total %zu)\n", rec.renderer().timings().triangles, rec.renderer().triangle_count());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "scene_bench: error: %s\n", e.what());
    return 2;
  }
}
