// What a recording depends on and the replay's drift report.
#include "tools/replay/replay_check.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "engine/engine_test_plugin.h"
#include "tools/hudsim_engine_job.h"

namespace hudsim::tools {
namespace {

namespace fs = std::filesystem;

TEST(ReplayCheck, Fnv1a64KnownValues) {
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ull);
}

TEST(ReplayCheck, ThisBuildNamesItsArithmetic) {
  const BuildInfo& b = this_build();
  EXPECT_FALSE(b.program.empty());
  EXPECT_TRUE(b.arch == "x86-64-v3" || b.arch == "baseline" || b.arch == "aarch64") << b.arch;
  EXPECT_FALSE(b.compiler.empty());
  EXPECT_EQ(b.build(), b.arch + " " + b.compiler);
}

// The default scenario's load reads the scenario, machine, world and HUD files and the meshes.
TEST(ReplayCheck, ContentFilesOfTheDefaultScenario) {
  const JobContent c = load_job_content(kDefaultScenario);
  std::vector<std::string> paths;
  for (const auto& f : c.files) paths.push_back(f.path);
  ASSERT_GE(paths.size(), 4u);
  EXPECT_EQ(paths[0], "default.scenario");
  for (const char* p : {"../machines/tractor.machine", "../worlds/sand_yard.world", "../hud/default.hud"})
    EXPECT_NE(std::find(paths.begin(), paths.end(), p), paths.end()) << p;
  EXPECT_TRUE(std::any_of(paths.begin(), paths.end(), [](const auto& p) { return p.find("../meshes/tractor/") == 0; }));
  for (const auto& f : c.files) EXPECT_NE(f.hash, 0u);
}

struct TempContent {
  fs::path dir;
  explicit TempContent(const std::string& name) {
    dir = fs::path(HUDSIM_BUILD_DIR) / "replay_check_test" / name;
    fs::remove_all(dir);
    fs::create_directories(dir / "scenarios");
    fs::create_directories(dir / "machines");
    write("scenarios/a.scenario", "scenario text");
    write("machines/m.machine", "machine text");
  }
  void write(const std::string& rel, const std::string& text) const { std::ofstream(dir / rel, std::ios::binary) << text; }
  std::string scenario() const { return (dir / "scenarios/a.scenario").string(); }
};

engine::Recording recorded(const TempContent& t) {
  engine::Recording r;
  r.program = this_build().program;
  r.build = this_build().build();
  r.content = {{"a.scenario", fnv1a64("scenario text")}, {"../machines/m.machine", fnv1a64("machine text")}};
  (void)t;
  return r;
}

TEST(ReplayCheck, NothingDiffersWhenAllIsAsRecorded) {
  TempContent t("same");
  EXPECT_TRUE(provenance_differences(recorded(t), t.scenario(), this_build()).empty());
}

TEST(ReplayCheck, AnEditedFileIsNamedWithBothHashes) {
  TempContent t("edited");
  t.write("machines/m.machine", "machine text, edited");
  const auto d = provenance_differences(recorded(t), t.scenario(), this_build());
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NE(d[0].find("content file "), std::string::npos) << d[0];
  EXPECT_NE(d[0].find("machines/m.machine changed since the recording (hash "), std::string::npos) << d[0];
  EXPECT_NE(d[0].find(fmt::format("0x{:016x} recorded", fnv1a64("machine text"))), std::string::npos) << d[0];
  fs::remove(t.dir / "machines/m.machine");
  const auto gone = provenance_differences(recorded(t), t.scenario(), this_build());
  ASSERT_EQ(gone.size(), 1u);
  EXPECT_NE(gone[0].find("machines/m.machine was read by the recorded run and is missing now"), std::string::npos) << gone[0];
}

TEST(ReplayCheck, AnotherFlavourIsSaidPlainly) {
  TempContent t("flavour");
  engine::Recording r = recorded(t);
  BuildInfo now = this_build();
  now.arch = "baseline";
  r.build = "x86-64-v3 " + now.compiler;
  const auto d = provenance_differences(r, t.scenario(), now);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0], fmt::format("recorded on x86-64-v3 {0}, replaying on baseline {0}: results may differ in the last bits "
                              "(the instruction sets differ: FMA rounds once)",
                              now.compiler));
  r.program = "0.0 (git old)";
  EXPECT_EQ(provenance_differences(r, t.scenario(), now).size(), 2u);
}

TEST(ReplayCheck, VersionOneRecordingsSayWhatTheyLack) {
  TempContent t("v1");
  engine::Recording r;
  r.version = 1;
  const auto d = provenance_differences(r, t.scenario(), this_build());
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NE(d[0].find("only the final state hash is compared"), std::string::npos);
}

engine::SignalTrace trace(std::vector<std::string> names, std::int64_t every, std::size_t rows, double slope) {
  engine::SignalTrace t;
  t.every = every;
  t.names = std::move(names);
  for (std::size_t r = 0; r < rows; ++r) {
    t.steps.push_back(static_cast<std::int64_t>(r + 1) * every);
    for (std::size_t c = 0; c < t.names.size(); ++c) t.values.push_back(static_cast<double>(c) + slope * static_cast<double>(r));
  }
  return t;
}

TEST(Drift, IdenticalTracesHaveNoDrift) {
  const auto a = trace({"x", "y"}, 10, 50, 0.5);
  const DriftResult d = trace_drift(a, a, 0.001, nullptr);
  EXPECT_TRUE(d.identical());
  EXPECT_EQ(d.rows_compared, 50u);
  ASSERT_EQ(d.signals.size(), 2u);
  EXPECT_TRUE(std::isnan(d.signals[0].first_at_s));
}

TEST(Drift, LargestDeviationWhenAndFirstDeviation) {
  const auto a = trace({"engine.speed", "joint.boom.position"}, 10, 100, 0.0);
  auto b = a;
  // joint.boom.position drifts from row 30 (t = 0.31 s... rows are taken after 10 (r + 1) steps).
  for (std::size_t r = 30; r < 100; ++r) b.values[r * 2 + 1] += 1e-9 * static_cast<double>(r - 29);
  b.values[70 * 2 + 1] += 2e-6;  // the largest, at row 70
  const UnitOf units = [](const std::string& n) {
    return n == "engine.speed" ? DisplayUnit{"rpm", 2 * M_PI / 60} : DisplayUnit{"deg", M_PI / 180};
  };
  const DriftResult d = trace_drift(a, b, 0.001, units);
  EXPECT_FALSE(d.identical());
  ASSERT_EQ(d.signals.size(), 2u);
  EXPECT_TRUE(std::isnan(d.signals[0].first_at_s));  // engine.speed identical
  const auto& s = d.signals[1];
  EXPECT_EQ(s.unit, "deg");
  EXPECT_DOUBLE_EQ(s.first_at_s, 0.31);
  EXPECT_DOUBLE_EQ(s.max_at_s, 0.71);
  EXPECT_NEAR(s.max_deviation, (2e-6 + 41e-9) * 180 / M_PI, 1e-12);
  const std::string text = format_drift(d, 100);
  EXPECT_NE(text.find("2 signals): 1 identical, 1 differ"), std::string::npos) << text;
  EXPECT_NE(text.find("joint.boom.position"), std::string::npos) << text;
  EXPECT_NE(text.find("0.000117 deg"), std::string::npos) << text;
}

TEST(Drift, MissingSignalsRowsAndNonFiniteValuesAreNamed) {
  const auto a = trace({"x", "gone"}, 10, 20, 1.0);
  auto b = trace({"x", "new"}, 10, 15, 1.0);
  b.values[4 * 2] = std::nan("");
  const DriftResult d = trace_drift(a, b, 0.01, nullptr);
  EXPECT_FALSE(d.identical());
  ASSERT_EQ(d.signals.size(), 1u);
  EXPECT_TRUE(std::isinf(d.signals[0].max_deviation));
  EXPECT_DOUBLE_EQ(d.signals[0].first_at_s, 0.5);
  ASSERT_EQ(d.notes.size(), 3u);
  EXPECT_NE(d.notes[0].find("does not publish: gone"), std::string::npos) << d.notes[0];
  EXPECT_NE(d.notes[1].find("not recorded: new"), std::string::npos) << d.notes[1];
  EXPECT_NE(d.notes[2].find("5 recorded trace rows have no replayed row"), std::string::npos) << d.notes[2];
  EXPECT_NE(format_drift(d, 10).find("non-finite"), std::string::npos);
}

// The trace of a run: every signal every k steps, taken after the step; two runs give the same
// trace, and the trace survives the recording file bit for bit.
TEST(Trace, RecordsEverySignalAtItsRateAndRoundTrips) {
  const auto run = [] {
    auto sim = std::make_unique<engine::Simulation>(std::make_unique<engine::EngineTestCart>(),
                                                    std::make_unique<engine::ScriptedDriver>());
    sim->load({}, {});
    TraceRecorder& t = add_trace(*sim, 3000, 5.0);  // 5 Hz at h = 1.3 ms: every 154 steps
    sim->run_steps(3000);
    engine::Recording rec = sim->recording();
    stamp_recording(rec, {{"a.scenario", 1}}, &t);
    return rec;
  };
  const engine::Recording a = run(), b = run();
  EXPECT_EQ(a.trace.every, 154);
  ASSERT_EQ(a.trace.rows(), 20u);  // after steps 1, 155, ..., 2927
  EXPECT_EQ(a.trace.steps[0], 1);
  EXPECT_EQ(a.trace.steps[1], 155);
  EXPECT_EQ(a.trace.values.size(), a.trace.rows() * a.trace.names.size());
  EXPECT_TRUE(trace_drift(a.trace, b.trace, 0.0013, nullptr).identical());
  EXPECT_EQ(a.build, this_build().build());
  const engine::Recording back = engine::parse_recording(engine::format_recording(a), "mem");
  EXPECT_EQ(back.trace.names, a.trace.names);
  EXPECT_EQ(back.trace.steps, a.trace.steps);
  const DriftResult d = trace_drift(a.trace, back.trace, 0.0013, nullptr);
  EXPECT_TRUE(d.identical());
  EXPECT_EQ(d.rows_compared, 20u);
}

}  // namespace
}  // namespace hudsim::tools
