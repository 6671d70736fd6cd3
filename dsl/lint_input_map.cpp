// hudlint checks of controls files: a device input bound to more than one control (W124: one key
// that steers and brakes at once is a typo more often than a wish), and a driving control the
// keyboard cannot reach (W125: a trainee without a gamepad could not drive).
#include <fmt/format.h>

#include "dsl/dsl_lint.h"

namespace hudsim::dsl {
namespace {

SourceRange at(const Session& s, const std::string& file, const InputBindingDesc& b) {
  return s.range_at(file, b.line, b.column);
}

void check_twice(LintContext& c, const std::vector<InputBindingDesc>& list, const std::string& file, const char* device) {
  for (std::size_t i = 0; i < list.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (list[i].source == list[j].source && list[i].code == list[j].code && list[i].control != list[j].control) {
        c.session.diags.warning("W124", at(c.session, file, list[i]),
                                fmt::format("{} '{}' drives {} and, above, {}", device, list[i].input, list[i].control,
                                            list[j].control))
            .note(fmt::format("bound first at line {}", list[j].line));
        break;
      }
}

void lint_input_map(LintContext& c) {
  if (c.tree.controls_file != c.root) return;
  const InputMapDesc& m = c.tree.controls;
  check_twice(c, m.keys, m.source_file, "key");
  check_twice(c, m.gamepad, m.source_file, "gamepad input");
  for (const auto& j : m.joysticks) check_twice(c, j.bindings, m.source_file, "joystick input");
  if (m.keys.empty()) return;  // a file for devices only
  for (const char* control : {"steering", "throttle", "brake"}) {
    bool bound = false;
    for (const auto& k : m.keys) bound = bound || k.control == control;
    if (!bound)
      c.session.diags.warning("W125", c.session.range_at(m.source_file, m.keys.front().line, m.keys.front().column),
                              fmt::format("no key drives {}", control))
          .help("a trainee at the keyboard cannot drive without it");
  }
}

const bool registered = register_lint("input_map", &lint_input_map);

}  // namespace
}  // namespace hudsim::dsl
