// Writes the fuzz targets' dictionaries and seed corpora at build time, from the language's own
// tables and from content/ (nothing here is maintained by hand but the few words of the grammar
// and of the engine's line formats, which have no table):
//   fuzz_corpus_gen CONTENT_DIR GOLDEN_DIR OUT_DIR
//   OUT_DIR/<target>.dict        content, recording, input, signals
//   OUT_DIR/seeds/<target>/...   one file per seed
// content:   every content file of content/ as a case (tests/dsl/golden format) with every file it
//            imports or names (images), plus every golden case of tests/dsl/golden/*.in
// recording: recordings of the driver inputs of content/inputs/ (ControlsRecorder, format_recording),
//            version 2 with a trace and the same as version 1
// input:     the driver input CSVs (byte 0) and play's input scripts (byte 1) of content/inputs/
// signals:   the signals files of content/inputs/ (byte 0: default layout, 1: compact), and each
//            also as JSON
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "dsl/dsl.h"
#include "engine/engine_input.h"
#include "engine/engine_recording.h"
#include "engine/engine_text.h"
#include "hud/hud_primitives.h"
#include "hud/hud_signals_file.h"
#include "tools/play/play_input_script.h"

namespace fs = std::filesystem;
using namespace hudsim;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream out(p, std::ios::binary);
  out << text;
  if (!out) {
    std::fprintf(stderr, "fuzz_corpus_gen: cannot write %s\n", p.c_str());
    std::exit(1);
  }
}

// A libFuzzer dictionary: one "word" a line, sorted, without repeats.
class Dict {
 public:
  void add(std::string_view w) {
    if (!w.empty() && w.size() <= 64) words_.insert(std::string(w));
  }
  std::string text() const {
    std::string out;
    for (const auto& w : words_) {
      out += '"';
      for (unsigned char c : w) {
        if (c == '"' || c == '\\') out += fmt::format("\\{}", static_cast<char>(c));
        else if (c < 0x20 || c >= 0x7f) out += fmt::format("\\x{:02X}", c);
        else out += static_cast<char>(c);
      }
      out += "\"\n";
    }
    return out;
  }

 private:
  std::set<std::string> words_;
};

// Every key, label choice and value choice of a section, recursively.
void add_section(Dict& d, const dsl::Section& s, std::set<const dsl::Section*>& seen) {
  if (!seen.insert(&s).second) return;
  for (const dsl::Key& k : s.keys) {
    d.add(k.name);
    for (auto c : k.value.choices) d.add(c);
    for (const dsl::Label& l : k.labels)
      for (auto c : l.type.choices) d.add(c);
    if (k.section) add_section(d, *k.section, seen);
  }
}

struct Layout {
  std::unique_ptr<hud::HudModel> model;
  std::vector<std::string> known;
};

Layout load_layout(const fs::path& scenario) {
  dsl::Session session;
  dsl::ContentTree tree;
  if (!dsl::load_scenario(session, scenario.string(), tree)) {
    std::fputs(session.diags.render_text().c_str(), stderr);
    std::exit(1);
  }
  Layout l;
  l.model = std::make_unique<hud::HudModel>(tree.hud);
  for (const auto& s : tree.machine.sensors.sensors) l.known.push_back(s.name);
  return l;
}

bool is_content(const fs::path& p) {
  for (auto k : dsl::content_kinds())
    if (p.extension() == "." + std::string(k)) return true;
  return false;
}

// A content file as a case: the file, then every file of the load (imports), then the other files
// of content/ its strings name (images, meshes, a batch's scenarios), each after `--- path`
// (relative to content/).
std::string content_case(const fs::path& rel) {
  dsl::Session session;
  dsl::ContentTree tree;
  dsl::load_any(session, rel.string(), tree);
  std::string out;
  std::set<std::string> included;
  auto include = [&](const std::string& path, const std::string& text) {
    if (!included.insert(path).second) return;
    out += "--- " + path + "\n" + text;
    if (!text.empty() && text.back() != '\n') out += '\n';
  };
  for (int i = 0; i < session.sources.size(); ++i) include(session.sources.file(i).path, session.sources.file(i).text);
  for (int i = 0; i < session.sources.size(); ++i) {
    const std::string& text = session.sources.file(i).text;
    for (std::size_t q = text.find('"'); q != std::string::npos; q = text.find('"', q + 1)) {
      const std::size_t e = text.find('"', q + 1);
      if (e == std::string::npos) break;
      const std::string named = session.resolve(i, std::string_view(text).substr(q + 1, e - q - 1));
      q = e;
      std::error_code ec;
      // Content files (a batch's scenarios) and small files (images) as they are; a larger file
      // (a mesh) only needs to exist for the language.
      if (named.empty() || !fs::is_regular_file(named, ec)) continue;
      include(named, is_content(named) || fs::file_size(named, ec) <= 4096 ? slurp(named) : std::string());
    }
  }
  return out;
}

// A recording of a driver input file: its controls every 0.05 s, a trace of two signals.
engine::Recording record(const engine::InputTable& table, const std::string& source) {
  engine::Recording r;
  r.plugin = "engine-test-cart";
  r.h = 0.05;
  r.steps = static_cast<std::int64_t>(table.times.back() / r.h) + 2;
  r.source = source;
  r.state_hash = 0x0123456789abcdefULL;
  r.program = "0.1 (fuzz seed)";
  r.build = "x86-64 clang 14";
  r.content = {{"../machines/tractor.machine", 0x89ab0123cdef4567ULL}, {"default.scenario", 0x1111222233334444ULL}};
  r.seed = 7;
  engine::InputFileSource source_of(table);
  engine::ControlsRecorder recorder;
  recorder.reserve(r.steps);
  engine::SignalBus bus;
  engine::Controls c;
  r.trace.every = 20;
  r.trace.names = {"engine.speed", "bucket.height"};
  for (std::int64_t n = 0; n < r.steps; ++n) {
    source_of.fill(n, static_cast<double>(n) * r.h, bus, c);
    recorder.record(n, c);
    if ((n + 1) % r.trace.every == 0) {
      r.trace.steps.push_back(n + 1);
      r.trace.values.push_back(100.0 + c.throttle * 150.0);
      r.trace.values.push_back(c.loader_lift * 0.5);
    }
  }
  r.changes = recorder.changes();
  return r;
}

// The same recording in version 1 (no program, build, content, seed or trace).
std::string version_1(const engine::Recording& r) {
  engine::Recording v1 = r;
  v1.content.clear();
  v1.seed = -1;
  v1.trace = {};
  std::string text = engine::format_recording(v1), out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("hudsim-recording", 0) == 0) line = "hudsim-recording 1";
    if (line.rfind("program ", 0) == 0 || line.rfind("build ", 0) == 0) continue;
    out += line + "\n";
  }
  return out;
}

// The rows of a signals file as JSON (SI values, by the layout's slots).
std::string as_json(const hud::HudModel& model, const std::vector<hud::SignalsRow>& rows) {
  std::string out = "[";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    out += fmt::format("{}\n  {{\"time\": {}", i ? "," : "", engine::format_exact(rows[i].time));
    for (std::size_t s = 0; s < model.signals().size(); ++s)
      out += fmt::format(", \"{}\": {}", model.signals()[s], engine::format_exact(rows[i].values[s]));
    out += "}";
  }
  return out + "\n]\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fputs("usage: fuzz_corpus_gen CONTENT_DIR GOLDEN_DIR OUT_DIR\n", stderr);
    return 2;
  }
  const fs::path content = fs::absolute(argv[1]), golden = fs::absolute(argv[2]), out = fs::absolute(argv[3]);
  const fs::path seeds = out / "seeds";
  fs::remove_all(seeds);
  fs::current_path(content);  // content paths in seeds are relative to content/

  // ---- content: the language's tables
  Dict content_dict;
  std::set<const dsl::Section*> seen;
  for (dsl::Kind k : dsl::all_kinds()) {
    content_dict.add(dsl::kind_name(k));
    content_dict.add(fmt::format("hudsim {} {}", dsl::kLanguageVersion, dsl::kind_name(k)));
    add_section(content_dict, dsl::file_section(k), seen);
  }
  for (const auto& u : dsl::unit_table()) content_dict.add(u.name);
  for (const auto& [name, rgb] : dsl::colour_names()) content_dict.add(name);
  // The words and multi-character tokens of the grammar (dsl/dsl_syntax.h) and the case separator.
  for (const char* w : {"and", "or", "not", "in", "for", "deadband", "enter", "leave", "when", "import", "true",
                        "false", "on", "off", "zone", "pile", "place", "distance", "to", "abs", "..", "<=", ">=", "==",
                        "!=", "//", "\n--- ", "hudlint: allow"})
    content_dict.add(w);

  // ---- content seeds: every content file with what it imports, and the golden cases
  std::vector<fs::path> content_files;
  for (const auto& e : fs::recursive_directory_iterator("."))
    if (e.is_regular_file() && is_content(e.path())) content_files.push_back(e.path().lexically_normal());
  std::sort(content_files.begin(), content_files.end());
  for (const fs::path& f : content_files) {
    std::string name = f.string();
    std::replace(name.begin(), name.end(), '/', '_');
    write(seeds / "content" / name, content_case(f));
  }
  for (const auto& e : fs::directory_iterator(golden))
    if (e.path().extension() == ".in") write(seeds / "content" / ("golden_" + e.path().filename().string()), slurp(e.path()));

  // Signal names of the content's machines (conditions and gauges name them).
  Dict signals_dict;
  Layout layouts[2] = {load_layout("scenarios/default.scenario"), load_layout("scenarios/compact.scenario")};
  for (const Layout& l : layouts) {
    for (const auto& s : l.known) content_dict.add(s), signals_dict.add(s);
    for (const auto& s : l.model->signals()) signals_dict.add(s);
  }

  // ---- input and recording: the controls table, key and pad names, the line formats' words
  Dict input_dict, recording_dict;
  for (const auto& f : engine::control_fields()) input_dict.add(f.name), recording_dict.add(f.name);
  for (const auto& k : dsl::key_names()) input_dict.add(k.name);
  for (auto n : dsl::pad_axis_names()) input_dict.add(n);
  for (auto n : dsl::pad_button_names()) input_dict.add(n);
  for (const char* w : {"hold", "step", "linear", "t", "key", "pad", "joy", "axis", "button", "down", "up", "press",
                        "camera", "cabin", "chase", "top", "quit"})
    input_dict.add(w);
  for (const char* w : {"hudsim-recording", "plugin", "h", "steps", "source", "hash", "program", "build", "content",
                        "seed", "controls", "end", "trace", "0x", "engine-test-cart"})
    recording_dict.add(w);
  for (const char* w : {"time", "[", "]", "{\"time\": ", "\": ", "\"time\""}) signals_dict.add(w);
  for (const auto& u : dsl::unit_table()) signals_dict.add(fmt::format("[{}]", u.name));

  // ---- seeds of content/inputs/: driver inputs, scripts and signals files
  int recordings = 0;
  for (const auto& e : fs::directory_iterator("inputs")) {
    const std::string text = slurp(e.path());
    const std::string name = e.path().filename().string();
    if (e.path().extension() == ".script") {
      play::parse_input_script(text, name);  // throws (the build fails) if a shipped script is bad
      write(seeds / "input" / name, std::string(1, '\x01') + text);
      continue;
    }
    try {
      engine::InputTable table = engine::parse_input_table(text, name);
      write(seeds / "input" / name, std::string(1, '\x00') + text);
      engine::Recording r = record(table, "the input file '" + name + "'");
      write(seeds / "recording" / (name + ".v2.recording"), engine::format_recording(r));
      write(seeds / "recording" / (name + ".v1.recording"), version_1(r));
      ++recordings;
      continue;
    } catch (const engine::TextError&) {
    }
    for (int l = 0; l < 2; ++l) {
      try {
        auto rows = hud::read_signals(*layouts[l].model, name, text, layouts[l].known);
        write(seeds / "signals" / name, std::string(1, static_cast<char>(l)) + text);
        write(seeds / "signals" / (name + ".json"), std::string(1, static_cast<char>(l)) + as_json(*layouts[l].model, rows));
        break;
      } catch (const hud::SignalsFileError&) {
      }
    }
  }
  if (recordings == 0) {
    std::fputs("fuzz_corpus_gen: no driver input in content/inputs/ to record\n", stderr);
    return 1;
  }

  write(out / "content.dict", content_dict.text());
  write(out / "recording.dict", recording_dict.text());
  write(out / "input.dict", input_dict.text());
  write(out / "signals.dict", signals_dict.text());
  std::printf("fuzz_corpus_gen: dictionaries and seeds in %s\n", out.c_str());
  return 0;
}
