// HUD frame cost at 1280x720 with the full default layout (content/hud/default.hud) (budget: <= 2 ms per frame, one core).
//   BM_HudDrawList     layout + values -> primitives only
//   BM_HudFrameCold    primitives -> pixels with the static cache off (every face, tick, label redrawn)
//   BM_HudFrameCached  the product path: cached static layer + moving parts
//   BM_HudFirstFrame   a new renderer per frame (font load, empty text cache): the worst case
//   BM_HudComposite    copying a 1280x720 view and compositing the layer over it
//   BM_CopyBgra720p    baseline: one copy of a 1280x720 BGRA image (the floor of any cached frame)
// Values sweep every frame (needles move, digits change), so the text cache sees new strings.
#include <benchmark/benchmark.h>

#include "../hud/hud_test_layouts.h"
#include "hud/hud.h"

namespace {

using namespace hudsim::hud;
using namespace hudsim::hud::testing;

const cv::Size kSize{1280, 720};

struct Fixture {
  HudModel model{load_default_hud()};
  std::vector<double> values = values_for(model, {{"fuel.level", 0.3}, {"gear", 2}, {"bucket.height", 0.8}});
  int k = 0;
  FrameInput next() {
    ++k;
    double t = 0.016 * k;
    values[static_cast<std::size_t>(model.slot("engine.speed"))] = (900 + (k * 37) % 1500) * kRpm;
    values[static_cast<std::size_t>(model.slot("vehicle.speed"))] = ((k * 13) % 300) * 0.01;
    values[static_cast<std::size_t>(model.slot("bucket.mass"))] = (k * 7) % 600;
    values[static_cast<std::size_t>(model.slot("cabin.roll"))] = 0.2 * std::sin(t);
    values[static_cast<std::size_t>(model.slot("bucket.tilt"))] = 0.5 * std::sin(0.7 * t);
    FrameInput in;
    in.values = values;
    in.time = t;
    return in;
  }
};

void BM_HudDrawList(benchmark::State& state) {
  Fixture f;
  DrawList list;
  for (auto _ : state) {
    build_frame(f.model, 16.0 / 9.0, f.next(), list);
    benchmark::DoNotOptimize(list.prims.data());
  }
}
BENCHMARK(BM_HudDrawList)->Unit(benchmark::kMicrosecond);

void BM_HudFrameCold(benchmark::State& state) {
  Fixture f;
  HudRenderer r(f.model);
  r.set_cache_enabled(false);
  for (auto _ : state) benchmark::DoNotOptimize(r.render(f.next(), kSize).data);
}
BENCHMARK(BM_HudFrameCold)->Unit(benchmark::kMicrosecond);

void BM_HudFrameCached(benchmark::State& state) {
  Fixture f;
  HudRenderer r(f.model);
  for (auto _ : state) benchmark::DoNotOptimize(r.render(f.next(), kSize).data);
  state.counters["static_builds"] = r.static_builds();
}
BENCHMARK(BM_HudFrameCached)->Unit(benchmark::kMicrosecond);

void BM_HudFirstFrame(benchmark::State& state) {
  Fixture f;
  for (auto _ : state) {
    HudRenderer r(f.model);
    benchmark::DoNotOptimize(r.render(f.next(), kSize).data);
  }
}
BENCHMARK(BM_HudFirstFrame)->Unit(benchmark::kMicrosecond);

void BM_HudComposite(benchmark::State& state) {
  Fixture f;
  HudRenderer r(f.model);
  const cv::Mat& layer = r.render(f.next(), kSize);
  cv::Mat view(kSize, CV_8UC3, cv::Scalar(180, 200, 220)), work;
  for (auto _ : state) {
    view.copyTo(work);
    composite_over(layer, work, {0, 0, kSize.width, kSize.height});
    benchmark::DoNotOptimize(work.data);
  }
}
BENCHMARK(BM_HudComposite)->Unit(benchmark::kMicrosecond);

void BM_CopyBgra720p(benchmark::State& state) {
  cv::Mat a(kSize, CV_8UC4, cv::Scalar(1, 2, 3, 4)), b;
  for (auto _ : state) {
    a.copyTo(b);
    benchmark::DoNotOptimize(b.data);
  }
}
BENCHMARK(BM_CopyBgra720p)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
