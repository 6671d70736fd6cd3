// Content language benchmarks: load + check + lower the default scenario tree (budget 100 ms),
// parse 1 MB of content (budget 50 ms) and a 20,000-body chain machine (2.9 MB, issue 19: budget
// 60 ms). Run: build/bin/dsl_bench
#include <benchmark/benchmark.h>

#include <fmt/format.h>

#include "dsl/dsl.h"
#include "dsl/dsl_lint.h"

#include "tests/bench/chain_machine.h"

using namespace hudsim::dsl;

namespace {

// About 1 MB of machine content: a sensor catalogue with unique names, comments and all value kinds.
std::string megabyte_of_content() {
  std::string text = "hudsim 1 machine\n// synthetic content for the parser benchmark\nmachine \"Big\" {\n  sensors {\n";
  int i = 0;
  while (text.size() < (1u << 20)) {
    text += fmt::format(
        "    sensor group{}.signal{} {{  // sensor number {}\n"
        "      unit = \"km/h\"  range = -15..{} km/h\n"
        "      doc = \"a synthetic sensor with a long enough description to look like real content\"\n"
        "      discrete = off\n"
        "    }}\n",
        i / 100, i, i, 40 + i % 50);
    ++i;
  }
  text += "  }\n}\n";
  return text;
}

using hudsim::bench::chain_machine;

void BM_LoadDefaultScenarioTree(benchmark::State& state) {
  const std::string path = std::string(HUDSIM_CONTENT_DIR) + "/scenarios/default.scenario";
  for (auto _ : state) {
    Session session;
    ContentTree tree;
    bool ok = load_scenario(session, path, tree);
    if (!ok) state.SkipWithError("the default scenario does not load");
    benchmark::DoNotOptimize(tree.scenario.tasks.data());
  }
}
BENCHMARK(BM_LoadDefaultScenarioTree)->Unit(benchmark::kMillisecond);

void BM_LintDefaultScenarioTree(benchmark::State& state) {
  const std::string path = std::string(HUDSIM_CONTENT_DIR) + "/scenarios/default.scenario";
  for (auto _ : state) {
    std::string out, summary;
    int code = run_hudlint({path}, LintOptions{}, out, summary);
    if (code != 0) state.SkipWithError("the default scenario does not lint clean");
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_LintDefaultScenarioTree)->Unit(benchmark::kMillisecond);

// parse_file of `text`, a machine file.
void parse(benchmark::State& state, const std::string& text) {
  for (auto _ : state) {
    SourceManager sources;
    Diagnostics diags(sources);
    int src = sources.add("bench.machine", text);
    File f = parse_file(sources, src, diags);
    if (diags.has_errors()) state.SkipWithError("the benchmark's machine has errors");
    benchmark::DoNotOptimize(f.entries.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(text.size()));
}

// Session::load (parse, finite numbers), the check and the lowering of `text`, a machine file, from
// memory: what hudlint does with a file before the lints and the build check.
void load(benchmark::State& state, const std::string& text) {
  for (auto _ : state) {
    Session session;
    session.set_filesystem(false);
    session.add_virtual_file("bench.machine", text);
    MachineDesc m;
    if (!load_machine(session, "bench.machine", m)) state.SkipWithError("the benchmark's machine has errors");
    benchmark::DoNotOptimize(m.mechanism.joints.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(text.size()));
}

void BM_Parse1MB(benchmark::State& state) { parse(state, megabyte_of_content()); }
BENCHMARK(BM_Parse1MB)->Unit(benchmark::kMillisecond);

void BM_ParseChain20k(benchmark::State& state) { parse(state, chain_machine(20000)); }
BENCHMARK(BM_ParseChain20k)->Unit(benchmark::kMillisecond);

void BM_LoadCheckLower1MB(benchmark::State& state) { load(state, megabyte_of_content()); }
BENCHMARK(BM_LoadCheckLower1MB)->Unit(benchmark::kMillisecond);

void BM_LoadChain20k(benchmark::State& state) { load(state, chain_machine(20000)); }
BENCHMARK(BM_LoadChain20k)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
