#include "dsl/dsl_lint.h"

#include <fmt/format.h>
#include <fnmatch.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>

namespace hudsim::dsl {

namespace fs = std::filesystem;

SignalInfo LintContext::signal(std::string_view name) const {
  SignalInfo info;
  if (const SensorDesc* d = tree.machine.sensors.find(std::string(name))) {
    info.known = true;
    info.dim = d->dim;
    info.lo = d->lo;
    info.hi = d->hi;
    info.unit = d->unit;
  }
  return info;
}

namespace {
std::map<std::string, LintCheck>& lint_registry() {
  static std::map<std::string, LintCheck> checks;
  return checks;
}
bool is_content(const fs::path& p) {
  auto e = p.extension().string();
  return e == ".machine" || e == ".world" || e == ".hud" || e == ".scenario" || e == ".batch" || e == ".controls";
}
// A folder run's exclusion patterns, against the path below the folder and the file name.
bool excluded(const fs::path& file, const fs::path& folder, const std::vector<std::string>& patterns) {
  const std::string below = file.lexically_relative(folder).generic_string();
  const std::string name = file.filename().string();
  for (const auto& p : patterns)
    if (fnmatch(p.c_str(), below.c_str(), 0) == 0 || fnmatch(p.c_str(), name.c_str(), 0) == 0) return true;
  return false;
}
}  // namespace

bool register_lint(std::string_view name, LintCheck check) {
  lint_registry()[std::string(name)] = std::move(check);
  return true;
}

void run_lints(LintContext& context) {
  for (auto& [name, check] : lint_registry()) check(context);
}

int run_hudlint(const std::vector<std::string>& paths, const LintOptions& options, std::string& out,
                std::string& summary) {
  if (options.format != "text" && options.format != "json" && options.format != "sarif") {
    summary = fmt::format("hudlint: unknown format '{}' (text, json or sarif)", options.format);
    return 2;
  }
  if (paths.empty()) {
    summary = "hudlint: no input (usage: hudlint [--strict] [--max-warnings N] [--format text|json|sarif] PATH...)";
    return 2;
  }
  // Collect the files: scenarios first (they pull in the rest), then the others.
  std::vector<std::string> files;
  bool unreadable = false;
  std::vector<std::string> missing;
  for (const auto& p : paths) {
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      std::vector<std::string> found;
      for (auto it = fs::recursive_directory_iterator(p, ec); !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
        if (it->is_regular_file() && is_content(it->path()) && !excluded(it->path(), p, options.exclude))
          found.push_back(it->path().string());
      std::sort(found.begin(), found.end());
      files.insert(files.end(), found.begin(), found.end());
    } else if (fs::is_regular_file(p, ec)) {
      files.push_back(p);
    } else {
      unreadable = true;
      missing.push_back(p);
    }
  }
  std::stable_partition(files.begin(), files.end(), [](const std::string& f) { return fs::path(f).extension() == ".scenario"; });

  auto owned = std::make_unique<Session>();
  Session& session = *owned;
  for (const auto& m : missing) session.diags.error("E001", {}, fmt::format("cannot read '{}': no such file or folder", m)).file = m;
  std::vector<std::unique_ptr<ContentTree>> trees;
  for (const auto& f : files) {
    auto tree = std::make_unique<ContentTree>();
    int before = session.diags.error_count();
    int index = load_any(session, fs::path(f).lexically_normal().string(), *tree);
    if (index < 0) {
      unreadable = true;
      continue;
    }
    // Lint trees that loaded cleanly (lints read the lowered descriptions), then run the build
    // check over those the lints left without errors: the one checking path (dsl_check.h).
    if (session.diags.error_count() == before) check_tree(session, *tree, index, options.checks);
    trees.push_back(std::move(tree));
  }
  const int silenced = session.diags.apply_suppressions();
  if (options.strict) session.diags.promote_warnings();
  if (options.format == "json") out = session.diags.render_json();
  else if (options.format == "sarif") out = session.diags.render_sarif("hudlint", "0.1");
  else out = session.diags.render_text();
  int errors = session.diags.error_count(), warnings = session.diags.warning_count();
  summary = fmt::format("hudlint: {} error{}, {} warning{} in {} file{}", errors, errors == 1 ? "" : "s", warnings,
                        warnings == 1 ? "" : "s", session.loaded_count(), session.loaded_count() == 1 ? "" : "s");
  if (silenced > 0) summary += fmt::format(" ({} silenced by `hudlint: allow`)", silenced);
  if (options.leave_to_exit) {
    owned.release();  // NOLINT(bugprone-unused-return-value): released on purpose, see LintOptions
    for (auto& t : trees) t.release();  // NOLINT(bugprone-unused-return-value)
  }
  if (unreadable) return 2;
  if (errors > 0) return 1;
  if (options.max_warnings >= 0 && warnings > options.max_warnings) {
    summary += fmt::format(" (more than --max-warnings {})", options.max_warnings);
    return 1;
  }
  return 0;
}

}  // namespace hudsim::dsl
