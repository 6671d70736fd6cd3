// libFuzzer target `signals_fuzz`: any bytes as a signals file of hudsnap (CSV, or JSON when it
// starts with '['; format in hud/hud_signals_file.h), read against a HUD layout of content/ as
// hudsnap reads it (the machine's sensors are the known signals). The first byte picks the layout:
// even content/scenarios/default.scenario, odd content/scenarios/compact.scenario. Reading either
// accepts or throws SignalsFileError; the frames of an accepted file draw (primitives only: the
// raster step is OpenCV's, not fuzzed).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "dsl/dsl.h"
#include "hud/hud_primitives.h"
#include "hud/hud_signals_file.h"

namespace {

using namespace hudsim;

struct Layout {
  std::unique_ptr<hud::HudModel> model;
  std::vector<std::string> known;  // the machine's sensors
};
Layout layouts[2];  // loaded once (LLVMFuzzerInitialize)

Layout load(const char* scenario) {
  dsl::Session session;
  dsl::ContentTree tree;
  if (!dsl::load_scenario(session, std::string(HUDSIM_CONTENT_DIR) + "/scenarios/" + scenario, tree)) {
    std::fputs(session.diags.render_text().c_str(), stderr);
    std::abort();
  }
  Layout l;
  l.model = std::make_unique<hud::HudModel>(tree.hud);
  for (const auto& s : tree.machine.sensors.sensors) l.known.push_back(s.name);
  return l;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  layouts[0] = load("default.scenario");
  layouts[1] = load("compact.scenario");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const Layout& layout = layouts[data[0] % 2];
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  std::vector<hud::SignalsRow> rows;
  std::vector<std::string> notes;
  try {
    rows = hud::read_signals(*layout.model, "f.csv", text, layout.known, &notes);
  } catch (const hud::SignalsFileError& e) {
    if (std::string_view(e.what()).substr(0, 5) != "f.csv") std::abort();  // every message is located
    return 0;
  }
  const hud::HudModel& model = *layout.model;
  hud::DrawList list;
  for (std::size_t i = 0; i < rows.size() && i < 4; ++i) {
    const hud::SignalsRow& r = rows[i];
    if (r.values.size() != model.signals().size() || !std::isfinite(r.time)) std::abort();
    for (double v : r.values)
      if (!std::isfinite(v)) std::abort();
    hud::FrameInput in;
    in.values = r.values;
    in.time = r.time;
    list.clear();
    hud::build_frame(model, 16.0 / 9.0, in, list);
    (void)hud::frame_file_name(r.time, static_cast<int>(i));
  }
  return 0;
}
