// Loading: a Session owns the sources, the diagnostics and the parsed files of one load; it follows
// imports (relative paths, cycle detection), checks files against their kind's schema and lowers
// them into typed descriptions.
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <map>
#include <set>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "dsl/dsl_desc.h"
#include "dsl/dsl_diag.h"
#include "dsl/dsl_override.h"
#include "dsl/dsl_schema.h"
#include "dsl/dsl_syntax.h"

namespace hudsim::dsl {

struct LoadedFile {
  File ast;
  std::string canonical;               // key for cycle detection and sharing
  std::vector<int> imports;            // indices (into Session::files) of imported files
  std::vector<SourceRange> import_ranges;
  bool parse_ok = false;               // no lexer/parser error in this file
  bool checked = false;                // schema check done
  bool check_ok = false;
};

class Session {
 public:
  Session() : diags(sources) {}
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  SourceManager sources;
  Diagnostics diags;
  // Context for the kinds that refer to others, set by the load_* functions before lowering:
  // the sensor catalogue of the machine in use and the HUD layout of the scenario.
  const SensorCatalogue* sensors = nullptr;
  const HudLayout* hud = nullptr;
  const WorldDesc* world = nullptr;  // the scenario's world: its zones and piles are places
  // Changes to the content before it is checked (dsl_override.h): numbers set by value path, and a
  // machine file loaded in place of the one a scenario imports.
  std::vector<ValueOverride> overrides;
  std::string machine_replacement;
  // A ConditionScope over `sensors` (every signal name accepted when there is no catalogue).
  ConditionScope condition_scope() const;

  // Serves `path` from memory instead of the file system (tests, fuzzing). With
  // set_filesystem(false), only such files exist.
  void add_virtual_file(const std::string& path, std::string text);
  void set_filesystem(bool enabled) { filesystem_ = enabled; }

  // Loads (parses) a file and, recursively, its imports. Returns the index of the loaded file or
  // -1 when it could not be read (E001/E018 reported at `from`).
  int load(const std::string& path, SourceRange from = {});
  LoadedFile& loaded(int index) { return files_[static_cast<size_t>(index)]; }
  const LoadedFile& loaded(int index) const { return files_[static_cast<size_t>(index)]; }
  int loaded_count() const { return static_cast<int>(files_.size()); }
  // The loaded file of a source index (-1 when the source is not a loaded file).
  int loaded_of_source(int source) const;
  // The first import of a file that has the given kind (-1 when none).
  int import_of(int index, Kind kind) const;

  // Checks a loaded file against its kind's schema (once); true when it has no errors.
  bool check(int index);
  // Checks and lowers a loaded file of kind KindOf<Desc> into `desc`.
  template <class Desc>
  bool lower(int index, Desc& desc) {
    return lower_kind(index, KindOf<Desc>::kind, &desc);
  }
  bool lower_kind(int index, Kind kind, void* desc);

  // File helpers.
  bool file_exists(const std::string& path) const;
  // Reads a regular file of at most kMaxFileSize bytes (never more: a device or a growing file is
  // not read unbounded). False with the reason in `why` ("not found", "is a folder", ...).
  bool read_file(const std::string& path, std::string& text, std::string* why = nullptr) const;
  // Empty when `path` is a readable regular file within the size limit, else why not.
  std::string unreadable(const std::string& path) const;
  std::string dir_of_source(int source) const;
  // Resolves `relative` against the folder of source file `source`.
  std::string resolve(int source, std::string_view relative) const;

  // The range of the word at file:line:col (1-based), for findings located by line and column.
  SourceRange range_at(const std::string& file, int line, int column) const;

  // Schema machinery used by Block.
  const Expr* default_expr(const Key& key);
  // Lowering reads the same few keys over and over (20,000 bodies: mass, com, inertia, ... each
  // time): a key marked lately is found in a small direct-mapped table without hashing.
  void mark_queried(const Key* key) {
    const Key*& recent = recently_queried_[(reinterpret_cast<std::uintptr_t>(key) >> 4) % kRecentlyQueried];
    if (recent == key) return;
    recent = key;
    queried_.insert(key);
  }

 private:
  void report_unread(const Entry& e, const Section* section);
  // `unread`: per section already seen, its keys that no getter asked for.
  void report_unread(const Entry& e, const Section* section,
                     std::unordered_map<const Section*, std::vector<const Key*>>& unread);
  std::deque<LoadedFile> files_;
  std::map<std::string, int> by_canonical_;
  std::vector<std::string> stack_;  // canonical paths being loaded (cycle detection)
  std::map<std::string, std::string> virtual_files_;
  bool filesystem_ = true;
  std::map<const Key*, Expr> defaults_;
  std::unordered_set<const Key*> queried_;  // every Block getter marks its key: hashed, not ordered
  static constexpr std::size_t kRecentlyQueried = 64;
  std::array<const Key*, kRecentlyQueried> recently_queried_{};  // each also in queried_
  SourceManager default_sources_;
};

// ---------------------------------------------------------------- one call per content kind
// Each loads the file and its imports, checks and lowers; false when any error was reported
// (session.diags holds them).
bool load_machine(Session& session, const std::string& path, MachineDesc& out);
bool load_world(Session& session, const std::string& path, WorldDesc& out);
bool load_hud(Session& session, const std::string& path, HudLayout& out);
bool load_input_map(Session& session, const std::string& path, InputMapDesc& out);

// A scenario with everything it imports.
struct ContentTree {
  ScenarioDesc scenario;
  MachineDesc machine;
  WorldDesc world;
  HudLayout hud;
  BatchDesc batch;  // a batch file (load_any)
  int batch_file = -1;
  InputMapDesc controls;  // a lone controls file (hudlint)
  int scenario_file = -1, machine_file = -1, world_file = -1, hud_file = -1, controls_file = -1;  // Session::loaded indices
};
bool load_scenario(Session& session, const std::string& path, ContentTree& out);
// A batch file (`hudsim 1 batch`, dsl/desc_batch.h).
bool load_batch(Session& session, const std::string& path, BatchDesc& out);

// Loads any content file by its header's kind (hudlint). Returns the loaded index or -1.
int load_any(Session& session, const std::string& path, ContentTree& out);

}  // namespace hudsim::dsl
