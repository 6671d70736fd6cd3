// libFuzzer target: any bytes as a content file (and as its own import) must load, check, lower
// and lint without crashing, hanging, leaking an exception or tripping ASan/UBSan.
// The first byte picks the kind of the file name; the rest is the text.
#include <cstddef>
#include <cstdint>
#include <string>

#include "dsl/dsl.h"
#include "dsl/dsl_lint.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const char* kNames[] = {"f.scenario", "f.hud", "f.machine", "f.world"};
  if (size == 0) return 0;
  std::string name = kNames[data[0] % 4];
  std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  hudsim::dsl::Session session;
  session.set_filesystem(false);
  session.add_virtual_file(name, text);
  // Imports of the other kinds resolve to the same text, so trees and cycles get exercised.
  for (const char* other : kNames) session.add_virtual_file(std::string("../x/") + other, text);
  hudsim::dsl::ContentTree tree;
  int index = hudsim::dsl::load_any(session, name, tree);
  if (index >= 0 && !session.diags.has_errors()) {
    hudsim::dsl::LintContext context{session, tree, index};
    hudsim::dsl::run_lints(context);
  }
  (void)session.diags.render_text();
  (void)session.diags.render_json();
  (void)session.diags.render_sarif("hudlint", "fuzz");
  // Compiled conditions evaluate on arbitrary values.
  for (const auto& t : tree.scenario.tasks) {
    hudsim::dsl::ConditionEvaluator e(t.done);
    double values[64] = {};
    e.bind([](std::string_view) { return 0; });
    for (int i = 0; i < 4; ++i) e.update(values, i * 0.1);
  }
  return 0;
}
