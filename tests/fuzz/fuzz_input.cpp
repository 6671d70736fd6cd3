// libFuzzer target `input_fuzz`: any bytes as one of the two input formats that drive a machine:
//   first byte even: the driver's input CSV (`hudsim run --input`, engine/engine_input.h)
//   first byte odd:  an input script of `hudsim play --input-script` (tools/play/play_input_script.h),
//                    played through the controls file content/controls/default.controls
// Parsing either accepts or throws a located TextError; an accepted file plays step by step
// into valid controls.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "dsl/dsl.h"
#include "engine/engine_input.h"
#include "engine/engine_text.h"
#include "tools/play/play_input_script.h"

namespace {

using namespace hudsim;

dsl::InputMapDesc controls_map;  // loaded once (LLVMFuzzerInitialize)

// Every control a source fills is within its field's range.
void check(const engine::Controls& c) {
  const auto fields = engine::control_fields();
  for (std::size_t f = 0; f < fields.size(); ++f) {
    const double v = engine::get_control(c, f);
    const bool keep = fields[f].kind == engine::ControlKind::kGear && v == engine::Controls::kKeepGear;
    if (!std::isfinite(v) || (!keep && (v < fields[f].min || v > fields[f].max))) {
      std::fprintf(stderr, "control %.*s = %g outside %g..%g\n", static_cast<int>(fields[f].name.size()),
                   fields[f].name.data(), v, fields[f].min, fields[f].max);
      std::abort();
    }
  }
}

// Steps a source over [0, t_end] in at most 200 steps and once past the end.
void play(engine::InputSource& source, double t_end) {
  engine::SignalBus bus;
  engine::Controls c;
  const double h = std::isfinite(t_end) && t_end > 0 ? t_end / 199.0 : 0.01;
  for (int step = 0; step <= 200; ++step) {
    source.fill(step, step * h, bus, c);
    check(c);
  }
  (void)source.describe();
}

void driver_csv(std::string_view text) {
  engine::InputTable table;
  try {
    table = engine::parse_input_table(text, "f.csv");
  } catch (const engine::TextError& e) {
    if (e.file() != "f.csv") std::abort();
    return;
  }
  const double t_end = table.times.back();
  engine::InputFileSource source(std::move(table));
  play(source, t_end);
}

void play_script(std::string_view text) {
  play::InputScript script;
  try {
    script = play::parse_input_script(text, "f.script");
  } catch (const engine::TextError& e) {
    if (e.file() != "f.script") std::abort();
    return;
  }
  (void)script.quit_time();
  play::ScriptInputSource source(script, controls_map, 0.0013);
  play(source, script.events.back().t);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  dsl::Session session;
  if (!dsl::load_input_map(session, HUDSIM_CONTENT_DIR "/controls/default.controls", controls_map)) {
    std::fputs(session.diags.render_text().c_str(), stderr);
    std::abort();
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
  if (data[0] % 2 == 0) driver_csv(text);
  else play_script(text);
  return 0;
}
