// Contact benchmarks: box-box tests per second (SAT verdict, SAT with contact, and the
// brute-force edge-clipping reference as the baseline), and the ODE broadphase plus narrow
// phase (and penalty response) for 1,000 boxes, against an all-pairs SAT baseline.
#include "physics/contact/contact_element.h"
#include "physics/contact/contact_sat.h"
#include "tests/physics/contact/contact_test_util.h"

#include <benchmark/benchmark.h>

#include <atomic>
#include <cstdlib>

// Heap-allocation counter: malloc (which operator new and ODE's dAlloc use) is interposed in this
// program only, counting calls while g_counting is set, to check "no allocation in the step"
// including ODE's dSpaceCollide.
extern "C" void* __libc_malloc(std::size_t);
extern "C" void* __libc_calloc(std::size_t, std::size_t);
extern "C" void* __libc_realloc(void*, std::size_t);
namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace
extern "C" void* malloc(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) ++g_allocations;
  return __libc_malloc(n);
}
extern "C" void* calloc(std::size_t n, std::size_t m) {
  if (g_counting.load(std::memory_order_relaxed)) ++g_allocations;
  return __libc_calloc(n, m);
}
extern "C" void* realloc(void* p, std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) ++g_allocations;
  return __libc_realloc(p, n);
}

namespace {

using namespace hudsim::physics;
using namespace hudsim::physics::contact;

std::vector<std::pair<Obb, Obb>> random_pairs(std::size_t n) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> ext(0.05, 1.0), pos(-1.1, 1.1);
  std::vector<std::pair<Obb, Obb>> out;
  for (std::size_t i = 0; i < n; ++i) {
    Obb a{Vec3(pos(rng), pos(rng), pos(rng)), testing::random_rotation(rng), Vec3(ext(rng), ext(rng), ext(rng))};
    Obb b{Vec3(pos(rng), pos(rng), pos(rng)), testing::random_rotation(rng), Vec3(ext(rng), ext(rng), ext(rng))};
    out.emplace_back(a, b);
  }
  return out;
}

const std::vector<std::pair<Obb, Obb>>& pairs() {
  static const auto p = random_pairs(4096);  // about 40 % overlap
  return p;
}

void BM_SatOverlapVerdict(benchmark::State& state) {
  const auto& p = pairs();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(sat_overlap(p[i].first, p[i].second));
    i = (i + 1) & 4095;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SatOverlapVerdict);

void BM_SatCollideWithContact(benchmark::State& state) {
  const auto& p = pairs();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(sat_collide(p[i].first, p[i].second));
    i = (i + 1) & 4095;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SatCollideWithContact);

void BM_BruteForceReferenceVerdict(benchmark::State& state) {
  const auto& p = pairs();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(testing::reference_overlap(p[i].first, p[i].second));
    i = (i + 1) & 4095;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_BruteForceReferenceVerdict);

// 1,000 boxes, one per free body, scattered in a 25 m x 25 m x 2 m region above a ground slab
// and a flat height field.
struct Scene {
  std::unique_ptr<ContactElement> element;
  std::vector<BodyKinematics> kin;
  Loads loads;
  std::vector<Obb> world;
};

Scene make_scene(int n, Broadphase::Kind kind) {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> pos(-12.5, 12.5), height(0.0, 2.0), ext(0.1, 0.6);
  hudsim::dsl::ContactDesc d;
  ContactBodies bodies;
  bodies.names.push_back("ground");
  Scene s;
  s.kin.resize(static_cast<std::size_t>(n) + 1);
  for (int i = 0; i < n; ++i) {
    std::string name = "b";
    name += std::to_string(i);
    bodies.names.push_back(name);
    d.boxes.push_back({.body = name, .name = name, .half_extents = {ext(rng), ext(rng), ext(rng)}});
    BodyKinematics& k = s.kin[static_cast<std::size_t>(i) + 1];
    k.p_WBcm = Vec3(pos(rng), pos(rng), height(rng));
    k.R_WB = testing::random_rotation(rng);
    k.w_WB = Vec3(0.1, -0.2, 0.3);
    k.v_WO = Vec3(0.5, 0, -0.1) - k.w_WB.cross(k.p_WBcm);
  }
  d.boxes.push_back({.body = "ground", .name = "slab", .p_BC = {0, 0, -1}, .half_extents = {20, 20, 1}});
  s.element = std::make_unique<ContactElement>(compile_contact(d, bodies), std::make_shared<PlaneHeightField>(0.0), kind);
  s.loads.resize(s.kin.size(), 0);
  return s;
}

void run_element(benchmark::State& state, Broadphase::Kind kind) {
  Scene s = make_scene(static_cast<int>(state.range(0)), kind);
  ElementContext ctx;
  ctx.bodies = s.kin;
  s.element->evaluate(ctx, {}, {}, s.loads);  // warm-up
  g_allocations = 0;
  g_counting = true;
  for (int i = 0; i < 10; ++i) s.element->evaluate(ctx, {}, {}, s.loads);
  g_counting = false;
  state.counters["allocs_per_step"] = static_cast<double>(g_allocations.load()) / 10.0;
  for (auto _ : state) {
    s.loads.clear();
    s.element->evaluate(ctx, {}, {}, s.loads);
    benchmark::DoNotOptimize(s.loads.wrenches().data());
  }
  const auto& st = s.element->stats();
  state.counters["pairs"] = st.candidate_pairs;
  state.counters["box_contacts"] = st.box_contacts;
  state.counters["terrain_points"] = st.terrain_contacts;
  state.counters["buffer_growths"] = st.pair_buffer_growths;
}

void BM_ContactStepHashSpace(benchmark::State& state) { run_element(state, Broadphase::Kind::kHash); }
void BM_ContactStepSweepAndPrune(benchmark::State& state) { run_element(state, Broadphase::Kind::kSweepAndPrune); }
BENCHMARK(BM_ContactStepHashSpace)->Arg(1000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ContactStepSweepAndPrune)->Arg(1000)->Unit(benchmark::kMicrosecond);

// The ODE broadphase alone on the same boxes: proxy update plus dSpaceCollide.
void BM_BroadphaseOnly(benchmark::State& state) {
  Scene s = make_scene(static_cast<int>(state.range(0)), Broadphase::Kind::kHash);
  ElementContext ctx;
  ctx.bodies = s.kin;
  s.element->evaluate(ctx, {}, {}, s.loads);
  const auto boxes = s.element->world_boxes();
  auto flags = std::make_unique<bool[]>(boxes.size());
  for (std::size_t i = 0; i < boxes.size(); ++i) flags[i] = (i + 1 == boxes.size());  // the slab is static
  Broadphase bp(std::span<const bool>(flags.get(), boxes.size()), static_cast<Broadphase::Kind>(state.range(1)));
  if (state.range(2) != 99) bp.set_hash_levels(static_cast<int>(state.range(2)), static_cast<int>(state.range(3)));
  std::vector<ProxyPair> out;
  out.reserve(16 * boxes.size());
  for (std::size_t i = 0; i < boxes.size(); ++i) bp.set_aabb(i, boxes[i].p, boxes[i].aabb_half());
  bp.collide(out);  // warm-up
  g_allocations = 0;
  g_counting = true;
  for (int i = 0; i < 10; ++i) bp.collide(out);
  g_counting = false;
  state.counters["allocs_per_collide"] = static_cast<double>(g_allocations.load()) / 10.0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < boxes.size(); ++i) bp.set_aabb(i, boxes[i].p, boxes[i].aabb_half());
    bp.collide(out);
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["pairs"] = static_cast<double>(out.size());
}
// Args: boxes, kind (0 hash, 1 sweep-and-prune), hash levels min, max (99: ODE default).
BENCHMARK(BM_BroadphaseOnly)->Args({1000, 0, 99, 99})->Args({1000, 0, -2, 2})->Args({1000, 0, -1, 5})->Args({1000, 1, 99, 99})->Unit(benchmark::kMicrosecond);

// Baseline: the same 1,000 world boxes, SAT on all n (n - 1) / 2 pairs, no broadphase.
void BM_AllPairsSatNoBroadphase(benchmark::State& state) {
  Scene s = make_scene(static_cast<int>(state.range(0)), Broadphase::Kind::kHash);
  ElementContext ctx;
  ctx.bodies = s.kin;
  s.element->evaluate(ctx, {}, {}, s.loads);
  const auto boxes = s.element->world_boxes();
  int contacts = 0;
  for (auto _ : state) {
    contacts = 0;
    for (std::size_t i = 0; i < boxes.size(); ++i)
      for (std::size_t j = i + 1; j < boxes.size(); ++j) contacts += sat_overlap(boxes[i], boxes[j]);
    benchmark::DoNotOptimize(contacts);
  }
  state.counters["box_contacts"] = contacts;
}
BENCHMARK(BM_AllPairsSatNoBroadphase)->Arg(1000)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
