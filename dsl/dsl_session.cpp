#include "dsl/dsl_session.h"

#include <fmt/format.h>

#include "dsl/dsl_check.h"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace hudsim::dsl {

namespace fs = std::filesystem;

void Session::add_virtual_file(const std::string& path, std::string text) {
  virtual_files_[fs::path(path).lexically_normal().string()] = std::move(text);
}

bool Session::file_exists(const std::string& path) const { return unreadable(path).empty(); }

std::string Session::unreadable(const std::string& path) const {
  std::string key = fs::path(path).lexically_normal().string();
  if (virtual_files_.count(key)) return {};
  if (!filesystem_) {
    // In memory a folder is the prefix of the files in it.
    auto it = virtual_files_.lower_bound(key + "/");
    return it != virtual_files_.end() && it->first.rfind(key + "/", 0) == 0 ? "is a folder, not a file" : "not found";
  }
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) return "not found";
  if (fs::is_directory(st)) return "is a folder, not a file";
  if (!fs::is_regular_file(st)) return "is not a regular file (a device, a pipe or a socket)";
  const auto size = fs::file_size(path, ec);
  if (ec) return "cannot be read";
  if (size > kMaxFileSize)
    return fmt::format("is {:.1f} MB, larger than the limit of {} MB for a content file", static_cast<double>(size) / (1 << 20),
                       kMaxFileSize >> 20);
  return {};
}

bool Session::read_file(const std::string& path, std::string& text, std::string* why) const {
  std::string key = fs::path(path).lexically_normal().string();
  if (auto it = virtual_files_.find(key); it != virtual_files_.end()) {
    text = it->second;
    return true;
  }
  std::string reason = unreadable(path);
  if (reason.empty()) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      reason = "cannot be read (permission denied?)";
    } else {
      // At most the limit plus one byte: a file that grew past the limit since it was measured is refused.
      std::error_code ec;
      const auto size = static_cast<std::size_t>(fs::file_size(path, ec));
      std::string buffer(std::min<std::size_t>(ec ? kMaxFileSize + 1 : size + 1, kMaxFileSize + 1), '\0');
      in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
      if (in.bad()) {
        reason = "cannot be read";
      } else {
        buffer.resize(static_cast<std::size_t>(in.gcount()));
        if (buffer.size() > kMaxFileSize)
          reason = fmt::format("is larger than the limit of {} MB for a content file", kMaxFileSize >> 20);
        else
          text = std::move(buffer);
      }
    }
  }
  if (why) *why = reason;
  return reason.empty();
}

std::string Session::dir_of_source(int source) const {
  if (source < 0 || source >= sources.size()) return ".";
  fs::path p(sources.file(source).path);
  return p.has_parent_path() ? p.parent_path().string() : std::string(".");
}

std::string Session::resolve(int source, std::string_view relative) const {
  fs::path rel{std::string(relative)};
  if (rel.is_absolute()) return rel.lexically_normal().string();
  fs::path base = dir_of_source(source);
  return (base / rel).lexically_normal().string();
}

int Session::loaded_of_source(int source) const {
  for (size_t i = 0; i < files_.size(); ++i)
    if (files_[i].ast.source == source) return static_cast<int>(i);
  return -1;
}

int Session::import_of(int index, Kind kind) const {
  for (int i : loaded(index).imports)
    if (loaded(i).ast.kind == kind_name(kind)) return i;
  return -1;
}

namespace {
bool kind_from_name(std::string_view name, Kind& out) {
  for (Kind k : all_kinds())
    if (name == kind_name(k)) {
      out = k;
      return true;
    }
  return false;
}
// Which kinds a file of kind `importer` may import, and how many of each.
bool may_import(std::string_view importer, std::string_view imported) {
  if (importer == "scenario") return imported == "machine" || imported == "world" || imported == "hud";
  if (importer == "hud") return imported == "machine";
  return false;
}
}  // namespace

int Session::load(const std::string& path, SourceRange from) {
  std::string normal = fs::path(path).lexically_normal().string();
  std::string canonical = normal;
  if (filesystem_ && !virtual_files_.count(normal)) {
    std::error_code ec;
    auto c = fs::weakly_canonical(normal, ec);
    if (!ec) canonical = c.string();
  }
  for (size_t i = 0; i < stack_.size(); ++i) {
    if (stack_[i] != canonical) continue;
    std::string chain;
    for (size_t j = i; j < stack_.size(); ++j) chain += fs::path(stack_[j]).filename().string() + " -> ";
    chain += fs::path(canonical).filename().string();
    diags.error("E019", from, fmt::format("import cycle: {}", chain))
        .help("a file may not import itself, directly or through other files");
    return -1;
  }
  if (auto it = by_canonical_.find(canonical); it != by_canonical_.end()) return it->second;

  std::string text, why;
  if (!read_file(normal, text, &why)) {
    if (from.valid() && why == "not found")
      diags.error("E018", from, fmt::format("imported file '{}' not found", normal));
    else if (from.valid())
      diags.error("E056", from, fmt::format("imported file '{}' {}", normal, why))
          .help("an import names a content file (machine, world, hud)");
    else
      diags.error("E001", from, why == "not found" ? fmt::format("cannot read file '{}'", normal)
                                                   : fmt::format("cannot read file '{}': it {}", normal, why)).file = normal;
    by_canonical_[canonical] = -1;
    return -1;
  }
  int source = sources.add(normal, std::move(text));
  files_.emplace_back();
  int index = static_cast<int>(files_.size()) - 1;
  by_canonical_[canonical] = index;
  files_[static_cast<size_t>(index)].canonical = canonical;
  int errors_before = diags.error_count();
  File ast = parse_file(sources, source, diags);
  if (!overrides.empty()) apply_overrides(*this, ast);
  check_finite_numbers(diags, ast);
  files_[static_cast<size_t>(index)].ast = std::move(ast);
  files_[static_cast<size_t>(index)].parse_ok = diags.error_count() == errors_before;

  stack_.push_back(canonical);
  // Follow imports (top-level `import "path"` entries).
  std::vector<std::string> kinds_seen;
  const size_t count = files_[static_cast<size_t>(index)].ast.entries.size();
  for (size_t i = 0; i < count; ++i) {
    const Entry& e = files_[static_cast<size_t>(index)].ast.entries[i];
    if (e.key != "import" || e.labels.size() != 1 || e.labels[0].kind != ExprKind::String) continue;
    e.used = true;
    std::string target = resolve(source, e.labels[0].text);
    SourceRange where = e.labels[0].range;
    int imported = load(target, where);
    if (imported < 0) continue;
    // A batch's machine axis: the scenario's machine import is served by another machine file.
    if (!machine_replacement.empty() && files_[static_cast<size_t>(index)].ast.kind == "scenario" &&
        files_[static_cast<size_t>(imported)].ast.kind == "machine") {
      imported = load(machine_replacement, where);
      if (imported < 0) continue;
      if (files_[static_cast<size_t>(imported)].ast.kind != "machine") {
        diags.error("E020", where, fmt::format("the machine in place of this import, {}, is a {} file", machine_replacement,
                                               files_[static_cast<size_t>(imported)].ast.kind));
        continue;
      }
    }
    const LoadedFile& importer = files_[static_cast<size_t>(index)];
    const LoadedFile& child = files_[static_cast<size_t>(imported)];
    if (!importer.ast.header_ok || !child.ast.header_ok) continue;
    const std::string& kind = child.ast.kind;
    if (!may_import(importer.ast.kind, kind)) {
      diags.error("E020", where, fmt::format("a {} file cannot import a {} file", importer.ast.kind, kind))
          .note(importer.ast.kind == "scenario" ? "a scenario imports one machine, one world and one hud"
                : importer.ast.kind == "hud"    ? "a hud may import the machine whose sensors it shows"
                                                : fmt::format("a {} file imports nothing: it is complete on its own "
                                                              "(to make a variant, copy the file)",
                                                              importer.ast.kind));
      continue;
    }
    bool twice = false;
    for (const auto& k : kinds_seen) twice = twice || k == kind;
    if (twice) {
      diags.error("E020", where, fmt::format("second {} import", kind))
          .note(fmt::format("a {} file imports at most one {} file", importer.ast.kind, kind));
      continue;
    }
    kinds_seen.push_back(kind);
    files_[static_cast<size_t>(index)].imports.push_back(imported);
    files_[static_cast<size_t>(index)].import_ranges.push_back(where);
  }
  stack_.pop_back();
  return index;
}

bool Session::check(int index) {
  LoadedFile& f = loaded(index);
  if (f.checked) return f.check_ok;
  f.checked = true;
  Kind kind;
  if (!f.ast.header_ok || f.ast.aborted || !kind_from_name(f.ast.kind, kind)) {
    f.check_ok = false;
    return false;
  }
  int before = diags.error_count();
  check_entries(*this, f.ast.entries, file_section(kind), f.ast.header_range, fmt::format("{} file", f.ast.kind));
  // A file with syntax errors is checked (for more diagnostics) but never lowered.
  f.check_ok = diags.error_count() == before && f.parse_ok;
  return f.check_ok;
}

const Expr* Session::default_expr(const Key& key) {
  if (auto it = defaults_.find(&key); it != defaults_.end()) return &it->second;
  if (key.default_text.empty()) return nullptr;
  // Defaults are parsed in a private source manager so they never appear in diagnostics.
  int source = default_sources_.add(fmt::format("<default of {}>", key.name), std::string(key.default_text));
  Diagnostics scratch(default_sources_);
  Expr x;
  if (!parse_expr(default_sources_, source, scratch, x)) return nullptr;
  // Ranges of a default point nowhere.
  std::function<void(Expr&)> clear = [&](Expr& e) {
    e.range = {};
    for (auto& a : e.args) clear(a);
  };
  clear(x);
  return &defaults_.emplace(&key, std::move(x)).first->second;
}

void Session::report_unread(const Entry& e, const Section* section) {
  std::unordered_map<const Section*, std::vector<const Key*>> unread;
  report_unread(e, section, unread);
}

void Session::report_unread(const Entry& e, const Section* section,
                            std::unordered_map<const Section*, std::vector<const Key*>>& unread) {
  if (!e.used) {
    diags.error("E017", e.key_range, fmt::format("'{}' is accepted by the schema but no loader reads it", e.key))
        .note("this is a bug in hudsim's schema tables: the entry would be silently ignored");
    return;
  }
  if (!section || !e.has_block) return;
  // The keys of a section that no getter asked for are the same for each of its blocks (the
  // lowering is over): looked up once per section, not once per block (a chain has 40,000).
  auto [it, first] = unread.try_emplace(section);
  if (first)
    for (const Key& k : section->keys)
      if (!queried_.count(&k)) it->second.push_back(&k);
  for (const Key* k : it->second)
    diags.error("E017", e.key_range,
                fmt::format("key '{}' of '{}' is declared in the schema but its loader never reads it", k->name, e.key))
        .note("this is a bug in hudsim's schema tables or lowering functions");
  for (const Entry& c : e.children) {
    const Key* k = section->find(c.key);
    report_unread(c, k ? k->section : nullptr, unread);
  }
}

bool Session::lower_kind(int index, Kind kind, void* desc) {
  if (index < 0) return false;
  if (!check(index)) return false;
  LoadedFile& f = loaded(index);
  if (f.ast.kind != kind_name(kind)) {
    diags.error("E020", f.ast.header_range,
                fmt::format("expected a {} file, got a {} file", kind_name(kind), f.ast.kind));
    return false;
  }
  const Entry* root = nullptr;
  for (const Entry& e : f.ast.entries)
    if (e.key == kind_name(kind)) root = &e;
  if (!root) return false;
  root->used = true;
  const Section& section = kind_section(kind);
  const Key* root_key = file_section(kind).find(kind_name(kind));
  Block block(this, root, &section, root_key, f.ast.source);
  int before = diags.error_count();
  for (const Fragment* frag : fragments(kind)) frag->lower(block, desc);
  report_unread(*root, &section);
  return diags.error_count() == before;
}

SourceRange Session::range_at(const std::string& file, int line, int column) const {
  for (int i = 0; i < sources.size(); ++i) {
    const SourceFile& f = sources.file(i);
    if (f.path != file || line < 1 || static_cast<size_t>(line) > f.line_starts.size() || column < 1) continue;
    uint32_t begin = f.line_starts[static_cast<size_t>(line) - 1];
    // Columns count code points.
    for (int c = 1; c < column && begin < f.text.size() && f.text[begin] != '\n'; ++begin)
      if ((static_cast<unsigned char>(f.text[begin + 1]) & 0xC0) != 0x80) ++c;
    uint32_t end = begin;
    while (end < f.text.size() && f.text[end] != ' ' && f.text[end] != '\n' && f.text[end] != '\t') ++end;
    return {i, begin, end > begin ? end : begin + 1};
  }
  return {};
}

ConditionScope Session::condition_scope() const {
  ConditionScope scope;
  if (!sensors) return scope;
  const SensorCatalogue* catalogue = sensors;
  scope.signal = [catalogue](std::string_view name) {
    SignalInfo info;
    if (const SensorDesc* d = catalogue->find(std::string(name))) {
      info.known = true;
      info.dim = d->dim;
      info.lo = d->lo;
      info.hi = d->hi;
      info.unit = d->unit;
    }
    return info;
  };
  for (const auto& d : catalogue->sensors) scope.signal_names.push_back(d.name);
  return scope;
}

// ---------------------------------------------------------------- per kind
// Each load_* is good only when nothing at all went wrong: an error while following the imports (a
// machine importing a world, E020) counts as much as one in the file's own lowering.
bool load_machine(Session& session, const std::string& path, MachineDesc& out) {
  const int before = session.diags.error_count();
  int index = session.load(path);
  return session.lower(index, out) && session.diags.error_count() == before;
}
bool load_world(Session& session, const std::string& path, WorldDesc& out) {
  const int before = session.diags.error_count();
  int index = session.load(path);
  return session.lower(index, out) && session.diags.error_count() == before;
}
bool load_hud(Session& session, const std::string& path, HudLayout& out) {
  const int before = session.diags.error_count();
  int index = session.load(path);
  if (index < 0) return false;
  bool ok = true;
  MachineDesc machine;
  if (int m = session.import_of(index, Kind::Machine); m >= 0) {
    ok = session.lower(m, machine) && ok;
    session.sensors = &machine.sensors;
  }
  ok = session.lower(index, out) && ok;
  session.sensors = nullptr;
  return ok && session.diags.error_count() == before;
}

bool load_input_map(Session& session, const std::string& path, InputMapDesc& out) {
  const int before = session.diags.error_count();
  int index = session.load(path);
  return session.lower(index, out) && session.diags.error_count() == before;
}

namespace {
bool lower_tree(Session& session, int index, ContentTree& out) {
  out.scenario_file = index;
  if (!session.loaded(index).ast.header_ok) return false;
  bool ok = true;
  out.machine_file = session.import_of(index, Kind::Machine);
  out.world_file = session.import_of(index, Kind::World);
  out.hud_file = session.import_of(index, Kind::Hud);
  if (out.machine_file >= 0) {
    ok = session.lower(out.machine_file, out.machine) && ok;
    session.sensors = &out.machine.sensors;
  }
  if (out.world_file >= 0) {
    ok = session.lower(out.world_file, out.world) && ok;
    session.world = &out.world;
  }
  bool hud_ok = out.hud_file >= 0 && session.lower(out.hud_file, out.hud);
  ok = (out.hud_file < 0 || hud_ok) && ok;
  session.hud = hud_ok ? &out.hud : nullptr;  // gauge names are checked only against a HUD that loaded
  const LoadedFile& f = session.loaded(index);
  for (auto [kind, slot] : {std::pair{Kind::Machine, out.machine_file}, std::pair{Kind::Hud, out.hud_file}})
    if (slot < 0 && f.ast.header_ok) {
      session.diags.error("E033", f.ast.header_range, fmt::format("the scenario imports no {} file", kind_name(kind)))
          .help(fmt::format("add `import \"../{}/....{}\"`", kind == Kind::Machine ? "machines" : "hud", kind_name(kind)));
      ok = false;
    }
  return session.lower(index, out.scenario) && ok;
}
}  // namespace

bool load_scenario(Session& session, const std::string& path, ContentTree& out) {
  const int before = session.diags.error_count();
  int index = session.load(path);
  if (index < 0) return false;
  bool ok = lower_tree(session, index, out);
  session.sensors = nullptr;  // they point into `out`
  session.hud = nullptr;
  session.world = nullptr;
  return ok && session.diags.error_count() == before;
}

bool load_batch(Session& session, const std::string& path, BatchDesc& out) {
  const int before = session.diags.error_count();
  int index = session.load(path);
  return session.lower(index, out) && session.diags.error_count() == before;
}

int load_any(Session& session, const std::string& path, ContentTree& out) {
  int index = session.load(path);
  if (index < 0) return -1;
  const File& ast = session.loaded(index).ast;
  if (!ast.header_ok) return index;
  if (ast.kind == "scenario") lower_tree(session, index, out);
  else if (ast.kind == "machine") { out.machine_file = index; session.lower(index, out.machine); }
  else if (ast.kind == "world") { out.world_file = index; session.lower(index, out.world); }
  else if (ast.kind == "batch") { out.batch_file = index; session.lower(index, out.batch); }
  else if (ast.kind == "controls") { out.controls_file = index; session.lower(index, out.controls); }
  else if (ast.kind == "hud") {
    out.hud_file = index;
    if (int m = session.import_of(index, Kind::Machine); m >= 0) {
      out.machine_file = m;
      session.lower(m, out.machine);
      session.sensors = &out.machine.sensors;
    }
    session.lower(index, out.hud);
  }
  session.sensors = nullptr;  // they point into `out`
  session.hud = nullptr;
  session.world = nullptr;
  return index;
}

}  // namespace hudsim::dsl
