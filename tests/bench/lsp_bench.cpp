// The language server's latency: a change to an open 1,000-line scenario (with its machine, world
// and HUD) or HUD layout (with its machine) until its publishDiagnostics is ready (budget 20 ms),
// and, as the baseline in the same run, hudlint on the same scenario from disk. Run: build/bin/lsp_bench
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "dsl/dsl_lint.h"
#include "tools/lsp/lsp_server.h"
#include "tools/lsp/lsp_uri.h"

using namespace hudsim;
using nlohmann::json;

namespace {

// A scenario of `lines` lines, next to the shipped ones: the default scenario's imports and
// conditions, then tasks of eight lines each.
std::string scenario_of(int lines) {
  std::string text =
      "hudsim 1 scenario\n"
      "import \"../machines/tractor.machine\"\nimport \"../worlds/sand_yard.world\"\nimport \"../hud/default.hud\"\n"
      "scenario \"Benchmark\" {\n"
      "  goal = sand.moved >= 1500 kg\n  time_limit = 10 min\n  fuel.start = 25 %\n"
      "  condition at_marks = bucket.height in 0.1..0.3 m deadband 0.02 m\n"
      "  condition over_revving = enter engine.speed >= 2200 rpm leave engine.speed <= 2000 rpm\n"
      "  breakdown rollover when abs(cabin.roll) >= 20 deg { message = \"ROLLOVER\" }\n";
  int count = 0;
  while (std::count(text.begin(), text.end(), '\n') + 8 < lines) {
    text += fmt::format(
        "  task t{0} \"Step {0}\" {{\n"
        "    show tach, lift\n"
        "    message = \"Lower the bucket, step {0}\"\n"
        "    when over_revving {{ highlight tach red; message = \"Ease off the throttle\" }}\n"
        "    when at_marks {{ highlight lift green }}\n"
        "    done when bucket.height in 0.1..0.3 m and bucket.mass >= {1} kg for 1 s\n"
        "    advances = on\n"
        "  }}\n",
        count, 100 + count % 200);
    ++count;
  }
  while (std::count(text.begin(), text.end(), '\n') + 1 < lines) text += "  // padding\n";
  text += "}\n";
  return text;
}

// A HUD layout of `lines` lines for the tractor: digital readouts of five lines each on a grid (the
// HUD's checks compare gauges pairwise: overlaps, banners, visibility). It draws them all at once, so
// hudlint warns of the clutter (W109): a file being written.
std::string hud_of(int lines) {
  std::string text =
      "hudsim 1 hud\nimport \"../machines/tractor.machine\"\nhud \"Benchmark\" {\n"
      "  viewing { eye_distance = 0.9 m  area = (1.10, 0.62) m  pixels_per_degree = 20 }\n";
  const char* sources[] = {"engine.speed", "vehicle.speed", "fuel.level", "bucket.mass", "bucket.height"};
  const char* ranges[] = {"0..2500 rpm", "0..40 km/h", "0..100 %", "0..2000 kg", "-0.5..3.5 m"};
  int count = 0;
  while (std::count(text.begin(), text.end(), '\n') + 6 < lines) {
    const int column = count % 16, row = count / 16;
    text += fmt::format(
        "  gauge g{0} digital {{\n"
        "    source = {1}  at = ({2:.4f}, {3:.4f})  size = 0.030\n"
        "    range = {4}  format = \"{{:.0f}}\"\n"
        "    caption = \"G{0}\"\n"
        "  }}\n",
        count, sources[count % 5], 0.03 + 0.06 * column, 0.03 + 0.04 * row, ranges[count % 5]);
    ++count;
  }
  while (std::count(text.begin(), text.end(), '\n') + 1 < lines) text += "  // padding\n";
  text += "}\n";
  return text;
}

const std::string kPath = std::string(HUDSIM_CONTENT_DIR) + "/scenarios/lsp_bench_1000.scenario";
const std::string kHudPath = std::string(HUDSIM_CONTENT_DIR) + "/hud/lsp_bench_1000.hud";

json message(const std::string& method, json params, int id = -1) {
  json m = {{"jsonrpc", "2.0"}, {"method", method}, {"params", std::move(params)}};
  if (id >= 0) m["id"] = id;
  return m;
}

// One keystroke in the open document `text` at (line, character) (a digit toggled between 0 and 1),
// then the lint and the publishDiagnostics as written to the editor.
void change_benchmark(benchmark::State& state, const std::string& path, const std::string& text, int line, int character) {
  const std::string uri = lsp::path_to_uri(path);
  lsp::Server server;
  server.handle(message("initialize", {{"capabilities", json::object()}}, 1));
  server.handle(message("textDocument/didOpen", {{"textDocument", {{"uri", uri}, {"version", 1}, {"text", text}}}}));
  const auto opened = server.flush();
  int errors = 0, warnings = 0;
  for (const json& m : opened)
    for (const json& d : m["params"]["diagnostics"]) ++(d["severity"] == 1 ? errors : warnings);
  if (opened.empty() || errors > 0) state.SkipWithError(fmt::format("the benchmark file has {} errors", errors).c_str());
  int version = 1;
  size_t bytes = 0;
  for (auto _ : state) {
    ++version;
    const json range = {{"start", {{"line", line}, {"character", character}}}, {"end", {{"line", line}, {"character", character + 1}}}};
    server.handle(message("textDocument/didChange",
                          {{"textDocument", {{"uri", uri}, {"version", version}}},
                           {"contentChanges", {{{"range", range}, {"text", version % 2 ? "0" : "1"}}}}}));
    for (const json& m : server.flush()) bytes += m.dump().size();
  }
  benchmark::DoNotOptimize(bytes);
  state.counters["lines"] = static_cast<double>(std::count(text.begin(), text.end(), '\n'));
  const lsp::LintResult* lint = server.workspace().result(uri);
  state.counters["files"] = lint ? static_cast<double>(lint->paths.size()) : 0.0;
  state.counters["last_lint_ms"] = lint ? lint->milliseconds : 0.0;  // of the last change: the lint alone
  state.counters["warnings"] = warnings;
}

// The scenario: the first task's mass ("100 kg" on line 17).
void BM_LspChange1000Lines(benchmark::State& state) {
  change_benchmark(state, kPath, scenario_of(1000), 16,
                   static_cast<int>(std::string("    done when bucket.height in 0.1..0.3 m and bucket.mass >= 10").size()));
}
BENCHMARK(BM_LspChange1000Lines)->Unit(benchmark::kMillisecond);

// The HUD: the first gauge's size ("0.030" on line 6).
void BM_LspChange1000LineHud(benchmark::State& state) {
  change_benchmark(state, kHudPath, hud_of(1000), 5,
                   static_cast<int>(std::string("    source = engine.speed  at = (0.0300, 0.0300)  size = 0.03").size()));
}
BENCHMARK(BM_LspChange1000LineHud)->Unit(benchmark::kMillisecond);

// The baseline: hudlint on the same 1,000 lines, read from disk.
void BM_Hudlint1000Lines(benchmark::State& state) {
  const std::string path = (std::filesystem::temp_directory_path() / "lsp_bench_1000.scenario").string();
  // Written next to the shipped scenarios' folder structure: imports resolve against the content folder.
  std::string text = scenario_of(1000);
  const std::string dir = std::string(HUDSIM_CONTENT_DIR) + "/scenarios/";
  for (const char* import : {"../machines/tractor.machine", "../worlds/sand_yard.world", "../hud/default.hud"}) {
    const size_t at = text.find(import);
    text.replace(at, std::string(import).size(), dir + import);
  }
  std::ofstream(path) << text;
  for (auto _ : state) {
    std::string out, summary;
    const int code = dsl::run_hudlint({path}, dsl::LintOptions{}, out, summary);
    if (code != 0) state.SkipWithError(("the benchmark scenario does not lint clean: " + out).c_str());
    benchmark::DoNotOptimize(out.data());
  }
  std::remove(path.c_str());
}
BENCHMARK(BM_Hudlint1000Lines)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
