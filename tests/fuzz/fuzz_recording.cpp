// libFuzzer target `recording_fuzz`: any bytes as a recording (`hudsim run --record`, `hudsim
// replay`; format in engine/engine_recording.h). Parsing either accepts or throws a located
// TextError; an accepted recording writes back to text that parses to the same recording, and its
// replay feeds valid controls.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <string_view>

#include "engine/engine_recording.h"
#include "engine/engine_signals.h"
#include "engine/engine_text.h"

namespace {

using namespace hudsim::engine;

bool same(const Recording& a, const Recording& b) {
  const SignalTrace &ta = a.trace, &tb = b.trace;
  // The trace is written only with a period and names (format_recording).
  const bool trace_written = ta.every > 0 && !ta.names.empty();
  const bool traces_equal = trace_written ? ta.every == tb.every && ta.names == tb.names && ta.steps == tb.steps &&
                                                ta.values.size() == tb.values.size()
                                          : tb.every == 0;
  if (!traces_equal) return false;
  for (std::size_t i = 0; trace_written && i < ta.values.size(); ++i)
    if (!(ta.values[i] == tb.values[i]) && !(ta.values[i] != ta.values[i] && tb.values[i] != tb.values[i])) return false;
  return a.plugin == b.plugin && a.h == b.h && a.steps == b.steps && a.state_hash == b.state_hash &&
         a.seed == b.seed && a.changes == b.changes && a.content.size() == b.content.size();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  Recording r;
  try {
    r = parse_recording(text, "f.recording");
  } catch (const TextError& e) {
    if (e.file() != "f.recording") std::abort();
    return 0;
  }
  // Written back (as the current version), it reads back the same.
  const std::string written = format_recording(r);
  Recording again;
  try {
    again = parse_recording(written, "written.recording");
  } catch (const TextError& e) {
    std::fprintf(stderr, "a parsed recording does not read back: %s\n--- written:\n%s", e.what(), written.c_str());
    std::abort();
  }
  if (!same(r, again)) {
    std::fprintf(stderr, "a parsed recording reads back differently\n--- written:\n%s", written.c_str());
    std::abort();
  }
  // The replay: every step that changes a control (at most a few hundred).
  ReplaySource replay(r.changes, "f.recording");
  SignalBus bus;
  Controls c;
  std::int64_t last = -1;
  int steps = 0;
  for (const ControlChange& change : r.changes) {
    if (change.step == last) continue;
    replay.fill(change.step, static_cast<double>(change.step) * r.h, bus, c);
    last = change.step;
    if (++steps == 256) break;
  }
  (void)replay.describe();
  return 0;
}
