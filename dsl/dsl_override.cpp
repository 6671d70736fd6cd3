#include "dsl/dsl_override.h"

#include <fmt/format.h>

#include "dsl/dsl_session.h"

namespace hudsim::dsl {

namespace {

std::vector<std::string_view> split_dots(std::string_view path, std::vector<uint32_t>& offsets) {
  std::vector<std::string_view> parts;
  size_t start = 0;
  for (size_t i = 0; i <= path.size(); ++i)
    if (i == path.size() || path[i] == '.') {
      parts.push_back(path.substr(start, i - start));
      offsets.push_back(static_cast<uint32_t>(start));
      start = i + 1;
    }
  return parts;
}

bool named_block(const Key& k) {
  return k.section && !k.labels.empty() && k.labels.front().type.kind == TypeKind::Name;
}

std::string key_list(const Section& s) {
  std::string out;
  for (const Key& k : s.keys) out += (out.empty() ? "" : ", ") + std::string(k.name);
  return out;
}

}  // namespace

bool resolve_value_path(Session& session, std::string_view path, SourceRange where, ValueOverride& out) {
  std::vector<uint32_t> offsets;
  const auto parts = split_dots(path, offsets);
  auto at = [&](size_t first, size_t count) -> SourceRange {
    if (!where.valid() || where.end - where.begin < path.size()) return where;
    const uint32_t b = where.begin + offsets[first];
    const uint32_t e = where.begin + offsets[first + count - 1] + static_cast<uint32_t>(parts[first + count - 1].size());
    return {where.file, b, e > b ? e : b + 1};
  };
  out.path = std::string(path);
  out.steps.clear();
  out.key = nullptr;
  for (const auto& p : parts)
    if (p.empty()) {
      session.diags.error("E037", where, fmt::format("value path '{}' has an empty part", path))
          .help("write the parts separated by single dots, e.g. machine.vehicle.fuel.tank");
      return false;
    }
  bool kind_ok = false;
  for (Kind k : {Kind::Machine, Kind::World, Kind::Hud, Kind::Scenario})
    if (parts[0] == kind_name(k)) {
      out.kind = k;
      kind_ok = true;
    }
  if (!kind_ok) {
    Diagnostic& d = session.diags.error("E037", at(0, 1), fmt::format("unknown value path '{}': '{}' is no content kind", path, parts[0]));
    auto near = nearest(parts[0], {"machine", "world", "hud", "scenario"});
    if (!near.empty()) d.help(fmt::format("did you mean '{}'?", near));
    d.note("a value path starts with the kind of the file it changes: machine, world, hud or scenario");
    return false;
  }
  const Section* section = &kind_section(out.kind);
  std::string where_name(parts[0]);
  size_t i = 1;
  while (true) {
    if (i >= parts.size()) {
      session.diags.error("E037", where, fmt::format("value path '{}' ends at the block '{}', not at a number", path, where_name))
          .note(fmt::format("the keys of '{}': {}", where_name, key_list(*section)));
      return false;
    }
    // The longest run of parts that is one key (keys may contain dots).
    const Key* key = nullptr;
    size_t used = 0;
    for (size_t n = parts.size() - i; n >= 1 && !key; --n) {
      std::string joined;
      for (size_t j = 0; j < n; ++j) joined += (j ? "." : "") + std::string(parts[i + j]);
      if (const Key* k = section->find(joined)) {
        key = k;
        used = n;
      }
    }
    if (!key) {
      Diagnostic& d = session.diags.error(
          "E037", at(i, 1), fmt::format("unknown value path '{}': no key '{}' in '{}'", path, parts[i], where_name));
      std::vector<std::string_view> names;
      for (const Key& k : section->keys) names.push_back(k.name);
      auto near = nearest(parts[i], names);
      if (!near.empty()) d.help(fmt::format("did you mean '{}'?", near));
      d.note(fmt::format("the keys of '{}': {}", where_name, key_list(*section)));
      return false;
    }
    PathStep step{std::string(key->name), {}};
    i += used;
    if (key->section) {
      if (named_block(*key)) {
        if (i >= parts.size()) {
          session.diags.error("E037", where, fmt::format("value path '{}' needs the name of a '{}' after it", path, key->name))
              .help(fmt::format("e.g. {}.NAME.KEY", path));
          return false;
        }
        step.label = std::string(parts[i]);
        ++i;
      } else if (!key->labels.empty()) {
        session.diags.error("E037", at(i - used, used),
                            fmt::format("value path '{}': '{}' is not entered by a name", path, key->name));
        return false;
      }
      out.steps.push_back(step);
      where_name = std::string(key->name);
      section = key->section;
      continue;
    }
    if (!key->has_value || !key->labels.empty() ||
        (key->value.kind != TypeKind::Number && key->value.kind != TypeKind::Integer) || key->value.list) {
      session.diags.error("E037", at(i - used, used),
                          fmt::format("value path '{}': '{}' is {}, not a number a sweep can set", path, key->name,
                                      key->has_value ? key->value.describe() : std::string("an entry with positional values")));
      return false;
    }
    if (i != parts.size()) {
      session.diags.error("E037", at(i, parts.size() - i),
                          fmt::format("value path '{}' goes on after the number '{}'", path, key->name));
      return false;
    }
    out.steps.push_back(step);
    out.key = key;
    return true;
  }
}

bool parse_override(Session& session, std::string_view text, ValueOverride& out) {
  const size_t eq = text.find('=');
  const int source = session.sources.add("--set", std::string(text));
  const SourceFile& f = session.sources.file(source);
  if (eq == std::string_view::npos || eq == 0) {
    session.diags.error("E037", {source, 0, static_cast<uint32_t>(text.size() ? text.size() : 1)},
                        fmt::format("--set expects PATH=VALUE, got '{}'", text))
        .help("e.g. --set machine.vehicle.fuel.tank=120L or --set 'scenario.fuel.start=30 %'");
    return false;
  }
  std::string_view path = text.substr(0, eq);
  while (!path.empty() && path.back() == ' ') path.remove_suffix(1);
  if (!resolve_value_path(session, path, {source, 0, static_cast<uint32_t>(path.size())}, out)) return false;
  // The value is parsed on its own (a lone expression), then its ranges are moved into the --set text.
  SourceManager scratch_sources;
  const int scratch = scratch_sources.add("--set", std::string(f.text.substr(eq + 1)));
  Diagnostics scratch_diags(scratch_sources);
  Expr x;
  const SourceRange value_range{source, static_cast<uint32_t>(eq + 1), static_cast<uint32_t>(text.size() > eq + 1 ? text.size() : eq + 2)};
  if (!parse_expr(scratch_sources, scratch, scratch_diags, x) || scratch_diags.has_errors()) {
    session.diags.error("E037", value_range, fmt::format("--set {}: the value '{}' is not a number with a unit", path, text.substr(eq + 1)));
    return false;
  }
  x.range = value_range;
  x.args.clear();
  out.value = x;
  out.where = {source, 0, static_cast<uint32_t>(path.size())};
  return check_value(session, out.value, out.key->value, out.key->name);
}

namespace {

Entry* find_child(std::vector<Entry>& entries, const PathStep& step) {
  for (Entry& e : entries)
    if (e.key == step.key && (step.label.empty() || (!e.labels.empty() && e.labels.front().text == step.label))) return &e;
  return nullptr;
}

void apply_one(Session& session, File& file, const ValueOverride& o) {
  Entry* root = nullptr;
  for (Entry& e : file.entries)
    if (e.key == kind_name(o.kind)) root = &e;
  if (!root) return;  // the schema check reports the missing block
  std::vector<Entry>* entries = &root->children;
  std::string inside;  // " in 'section'" below the top-level block
  for (size_t i = 0; i + 1 < o.steps.size(); ++i) {
    const PathStep& step = o.steps[i];
    Entry* child = find_child(*entries, step);
    if (!child) {
      if (!step.label.empty()) {
        std::string names;
        for (const Entry& e : *entries)
          if (e.key == step.key && !e.labels.empty()) names += (names.empty() ? "" : ", ") + e.labels.front().text;
        session.diags.error("E037", o.where,
                            fmt::format("value path '{}': the {} file {} has no {} '{}'{}", o.path, kind_name(o.kind),
                                        session.sources.file(file.source).path, step.key, step.label, inside))
            .note(names.empty() ? fmt::format("it has no {} at all there", step.key)
                                : fmt::format("the names of its {} entries there: {}", step.key, names));
        return;
      }
      // A block the file leaves out (all its keys at their defaults): added, empty.
      Entry added;
      added.key = step.key;
      added.key_range = o.where;
      added.range = o.where;
      added.has_block = true;
      added.block_range = o.where;
      entries->push_back(std::move(added));
      child = &entries->back();
    }
    inside = fmt::format(" in '{}'", step.key);
    entries = &child->children;
  }
  const PathStep& last = o.steps.back();
  Expr value = o.value;
  if (Entry* e = find_child(*entries, last)) {
    e->has_value = true;
    e->value = value;
    return;
  }
  Entry added;
  added.key = last.key;
  added.key_range = o.where;
  added.range = o.where;
  added.has_value = true;
  added.value = value;
  entries->push_back(std::move(added));
}

}  // namespace

void apply_overrides(Session& session, File& file) {
  if (!file.header_ok) return;
  for (const ValueOverride& o : session.overrides)
    if (file.kind == kind_name(o.kind)) apply_one(session, file, o);
}

std::string value_text(const Expr& x) {
  const std::string number = fmt::format("{}", x.written);
  return x.has_unit && !x.text.empty() ? number + " " + x.text : number;
}

}  // namespace hudsim::dsl
