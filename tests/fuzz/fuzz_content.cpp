// libFuzzer target `content_fuzz`: any bytes as content of every kind (machine, world, hud,
// scenario, controls, batch) must load, check, lower and lint without crashing, hanging, leaking
// an exception or tripping ASan/UBSan; a HUD that loads must draw a frame.
//
// An input is a case in the golden tests' format (tests/dsl/golden/*.in): files after lines
// `--- path`, the first one loaded (without a `--- path` line the whole input is `case.scenario`),
// so a scenario comes with the machine, world and HUD it imports and the whole tree is exercised.
// Only these files exist: nothing is read from the disk.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "dsl/dsl.h"
#include "dsl/dsl_lint.h"
#include "hud/hud_primitives.h"

namespace {

using namespace hudsim;

struct CaseFile {
  std::string path;
  std::string text;
};

// Splits a case into files as tests/dsl/golden_test.cpp does: a line `--- path` starts a file; the
// lines before the first such line are the file `case.scenario`.
std::vector<CaseFile> split_case(std::string_view text) {
  std::vector<CaseFile> files;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(pos, end - pos);
    if (line.substr(0, 4) == "--- ") {
      files.push_back({std::string(line.substr(4)), {}});
    } else {
      if (files.empty()) files.push_back({"case.scenario", {}});
      files.back().text.append(text.substr(pos, end + 1 - pos));  // with its line break
    }
    pos = end + 1;
  }
  if (files.empty()) files.push_back({"case.scenario", {}});
  return files;
}

// Conditions evaluate on arbitrary values without trapping.
void evaluate(const dsl::ConditionProgram& program) {
  if (program.empty()) return;
  dsl::ConditionEvaluator e(program);
  e.bind([](std::string_view) { return 0; });
  const double values[] = {-1e9, -1.0, 0.0, 0.5, 1e9};
  for (int i = 0; i < 5; ++i) e.update(&values[i], i * 0.5);
}

// A lowered HUD compiles for drawing and draws a frame (the raster step is OpenCV's, not fuzzed).
void draw(const dsl::HudLayout& layout) {
  hud::HudModel model(layout);
  std::vector<double> values(model.signals().size(), 0.5);
  hud::FrameInput in;
  in.values = values;
  in.time = 1.25;
  hud::DrawList list;
  hud::build_frame(model, 16.0 / 9.0, in, list);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto files = split_case(text);
  dsl::Session session;
  session.set_filesystem(false);
  for (const CaseFile& f : files) session.add_virtual_file(f.path, f.text);
  dsl::ContentTree tree;
  const int index = dsl::load_any(session, files.front().path, tree);
  const bool clean = index >= 0 && !session.diags.has_errors();
  if (clean) {
    dsl::LintContext context{session, tree, index};
    dsl::run_lints(context);
  }
  session.diags.apply_suppressions();
  // hudlint's three formats; the last byte picks one (each costs as much as the load).
  switch (size ? data[size - 1] % 3 : 0) {
    case 0: (void)session.diags.render_text(); break;
    case 1: (void)session.diags.render_json(); break;
    default: (void)session.diags.render_sarif("hudlint", "fuzz"); break;
  }
  if (!clean) return 0;
  const dsl::ScenarioDesc& s = tree.scenario;
  evaluate(s.goal);
  for (const auto& t : s.tasks) evaluate(t.done);
  for (const auto& b : s.breakdowns) evaluate(b.when);
  for (const auto& c : s.conditions) evaluate(c.condition);
  if (tree.hud_file >= 0) draw(tree.hud);
  return 0;
}
