// The batch kind (dsl/desc_batch.h): the axes of many runs, their sweeps over value paths
// (dsl/dsl_override.h), the per-run limits and the Slurm resources.
#include <glob.h>

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "dsl/dsl.h"

namespace hudsim::dsl {
namespace {

const Section sweep_section{
    "sweep",
    "A parameter swept over its values: a list, or `count` values evenly from `from` to `to`.",
    {
        prop("values", list_of(any_quantity()), "the values, each of the swept key's dimension"),
        prop("from", any_quantity(), "the first value (with `to` and `count`)"),
        prop("to", any_quantity(), "the last value"),
        prop("count", integer().between(1, 10000), "how many values from `from` to `to` (2 or more: both ends)"),
    }};

const Section slurm_section{
    "slurm",
    "Resources of each run on a Slurm cluster (`hudsim batch --backend slurm`; flags override them).",
    {
        prop("partition", text(), "the partition (default: the cluster's default)"),
        prop("cpus", integer().between(1, 1024), "CPUs per run").defaults("1"),
        prop("time", number(dims::time).at_least(0.0), "time limit per run, rounded up to minutes (0: the timeout, else the partition's)")
            .defaults("0 s"),
        prop("mem", text(), "memory per run in Slurm's syntax, e.g. \"1G\" (default: the cluster's)"),
    }};

// Globs (relative to the batch file) to files, each pattern's matches sorted; a pattern that
// matches nothing is an error at it. "autopilot" stays a word when `autopilot_word`.
std::vector<std::string> expand(Block& b, std::string_view key, bool autopilot_word) {
  std::vector<std::string> out;
  const Expr* x = b.expr(key);
  if (!x) return out;
  std::vector<const Expr*> items;
  if (x->kind == ExprKind::List)
    for (const auto& a : x->args) items.push_back(&a);
  else
    items.push_back(x);
  for (const Expr* item : items) {
    if (autopilot_word && item->text == "autopilot") {
      out.push_back("autopilot");
      continue;
    }
    const std::string pattern = b.resolve(item->text);
    glob_t g{};
    const int rc = ::glob(pattern.c_str(), GLOB_NOSORT, nullptr, &g);
    std::vector<std::string> found;
    if (rc == 0)
      for (size_t i = 0; i < g.gl_pathc; ++i) found.push_back(g.gl_pathv[i]);
    globfree(&g);
    if (found.empty() && b.session().file_exists(pattern)) found.push_back(pattern);  // served from memory (tests)
    if (found.empty()) {
      b.error(item->range, fmt::format("'{}' matches no file", item->text), "E036").note(fmt::format("looked for {}", pattern));
      continue;
    }
    std::sort(found.begin(), found.end());
    out.insert(out.end(), found.begin(), found.end());
  }
  if (items.empty()) b.error(x->range, fmt::format("'{}' is empty", key), "E038").help("name at least one, or leave the key out");
  return out;
}

// `count` values from `from` to `to` with their unit (evenly spaced in the unit as written).
std::vector<Expr> spaced(const Expr& from, const Expr& to, int count) {
  std::vector<Expr> out;
  for (int i = 0; i < count; ++i) {
    const double s = count == 1 ? 0.0 : static_cast<double>(i) / (count - 1);
    Expr v = from;
    v.written = from.written + s * (to.written - from.written);
    v.number = from.number + s * (to.number - from.number);
    if (i == count - 1 && count > 1) {
      v.written = to.written;
      v.number = to.number;
    }
    v.range = from.range.to(to.range);
    out.push_back(v);
  }
  return out;
}

void lower_sweep(Block& s, BatchDesc& d) {
  SweepDesc sweep;
  const Expr* label = s.label(0);
  const Expr* values = s.expr("values");
  const bool ranged = s.has("from") || s.has("to") || s.has("count");
  if (!label) return;
  if (!resolve_value_path(s.session(), label->text, label->range, sweep.target)) return;
  sweep.target.where = label->range;
  const Key& key = *sweep.target.key;
  if (values && ranged) {
    s.error(s.where("from"), "a sweep takes `values` or `from`, `to` and `count`, not both");
    return;
  }
  if (values) {
    if (values->kind == ExprKind::List)
      for (const auto& v : values->args) sweep.values.push_back(v);
    else
      sweep.values.push_back(*values);
  } else if (ranged) {
    if (!s.has("from") || !s.has("to") || !s.has("count")) {
      s.error(s.range(), fmt::format("the sweep of '{}' needs `from`, `to` and `count`", label->text));
      return;
    }
    const Expr& from = *s.expr("from");
    const Expr& to = *s.expr("to");
    if (from.dim != to.dim) {
      s.error(to.range, "`from` and `to` of a sweep have different dimensions", "E011");
      return;
    }
    sweep.values = spaced(from, to, s.integer("count"));
  }
  if (sweep.values.empty()) {
    s.session()
        .diags.error("E038", values ? values->range : s.key_range(), fmt::format("the sweep of '{}' has no values", label->text))
        .help("give `values = [a, b, ...]` or `from`, `to` and `count`");
    return;
  }
  bool ok = true;
  for (const Expr& v : sweep.values) ok = check_value(s.session(), v, key.value, label->text) && ok;
  for (const SweepDesc& other : d.sweeps)
    if (other.target.path == sweep.target.path) {
      s.error(label->range, fmt::format("'{}' is swept twice", label->text), "E014");
      ok = false;
    }
  if (ok) d.sweeps.push_back(std::move(sweep));
}

void lower_batch(Block& root, BatchDesc& d) {
  d.name = root.entry() ? root.label_text(0) : "";
  d.source_file = root.session().sources.file(root.file()).path;
  d.scenarios = expand(root, "scenarios", false);
  d.machines = expand(root, "machines", false);
  d.drivers = expand(root, "drivers", true);
  if (const Expr* seeds = root.expr("seeds")) {
    if (seeds->kind == ExprKind::List) {
      for (const auto& s : seeds->args) d.seeds.push_back(static_cast<std::int64_t>(s.number));
      if (seeds->args.empty()) root.session().diags.error("E038", seeds->range, "'seeds' is empty").help("name at least one seed, or leave the key out");
    } else {
      d.seeds.push_back(static_cast<std::int64_t>(seeds->number));
    }
  }
  d.zip = root.text("combine") == "zip";
  for (Block s : root.all("sweep")) lower_sweep(s, d);
  if (d.zip)  // zipped sweeps run their i-th values together: all must have as many values
    for (size_t i = 1; i < d.sweeps.size(); ++i) {
      const SweepDesc& first = d.sweeps.front();
      const size_t n0 = first.values.size(), n = d.sweeps[i].values.size();
      if (n != n0)
        root.session()
            .diags.error("E039", d.sweeps[i].target.where,
                         fmt::format("combine = zip: the sweep of '{}' has {} value{}, the sweep of '{}' {}",
                                     d.sweeps[i].target.path, n, n == 1 ? "" : "s", first.target.path, n0))
            .note("zipped sweeps run their first values together, then their second, ...: give each as many values",
                  first.target.where)
            .help("or write `combine = product` for every combination");
    }
  d.until = root.number("until");
  d.timeout = root.number("timeout");
  d.metric = root.text("metric");
  d.trainee = root.text("trainee");
  Block slurm = root.child("slurm");
  d.slurm.partition = slurm.text("partition");
  d.slurm.cpus = slurm.integer("cpus");
  d.slurm.time = slurm.number("time");
  d.slurm.mem = slurm.text("mem");
}

const bool registered = register_schema<BatchDesc>(
    "batch", "Many runs of `hudsim run`: the product of the axes, with sweeps over content values.",
    {
        prop("scenarios", list_of(text()), "scenario files, relative to this file; globs (*, ?, [..]) expand").required(),
        prop("machines", list_of(text()), "machine files run in place of each scenario's own (default: its own); globs expand"),
        prop("drivers", list_of(text()), "\"autopilot\" or controls files (CSV, engine/engine_input.h); globs expand")
            .defaults("[\"autopilot\"]"),
        prop("seeds", list_of(integer().between(0, 2147483647.0)), "sensor-noise seeds (default: the machine's own)"),
        prop("combine", one_of({"product", "zip"}), "the sweeps: every combination, or their i-th values together")
            .defaults("product"),
        block("sweep", {label("path", name(), "a value path, e.g. machine.vehicle.fuel.tank (dsl/dsl_override.h)")}, sweep_section,
              "a content value swept over a list or a range")
            .many(),
        prop("until", number(dims::time).at_least(0.0), "simulated time per run (0: the scenario's time limit)").defaults("0 s"),
        prop("timeout", number(dims::time).at_least(0.0), "wall time per run, after which it is killed and marked timeout (0: none)")
            .defaults("0 s"),
        prop("metric", one_of({"score", "sand_delivered_kg", "fuel_used_pct", "max_roll_deg", "duration_s"}),
             "the figure batch.html plots against each swept value")
            .defaults("score"),
        prop("trainee", text(), "the trainee name of the runs in the results database").defaults("\"batch\""),
        block("slurm", {}, slurm_section, "resources per run on a Slurm cluster"),
    },
    &lower_batch);

}  // namespace
}  // namespace hudsim::dsl
