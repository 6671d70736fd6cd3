#include "tools/batch/batch_plan.h"

#include <fmt/format.h>

namespace hudsim::tools::batch {

std::string PlannedRun::params() const {
  std::string out;
  for (const auto& v : values) out += (out.empty() ? "" : "; ") + v.path + "=" + v.text;
  return out;
}

std::string Plan::text() const {
  std::string out = fmt::format("batch {}\n", name);
  for (const auto& r : runs)
    out += fmt::format("{} scenario={} machine={} driver={} seed={} {}\n", r.id, r.scenario, r.machine.empty() ? "-" : r.machine,
                       r.driver, r.seed, r.params());
  return out;
}

Plan make_plan(const dsl::BatchDesc& b) {
  Plan plan;
  plan.name = b.name;
  plan.until = b.until;
  plan.timeout = b.timeout;
  plan.metric = b.metric;
  plan.trainee = b.trainee;
  plan.slurm = b.slurm;
  for (const auto& s : b.sweeps) plan.sweeps.push_back(s.target.path);
  // The sweeps' combinations: the product (the first sweep varies slowest) or the i-th values.
  std::vector<std::vector<SweptValue>> combos;
  auto swept = [&](size_t s, size_t i) {
    const dsl::Expr& x = b.sweeps[s].values[i];
    return SweptValue{b.sweeps[s].target.path, dsl::value_text(x), x.written, x.has_unit ? x.text : std::string()};
  };
  if (b.sweeps.empty()) {
    combos.emplace_back();
  } else if (b.zip) {
    for (size_t i = 0; i < b.sweeps.front().values.size(); ++i) {
      std::vector<SweptValue> c;
      for (size_t s = 0; s < b.sweeps.size(); ++s) c.push_back(swept(s, i));
      combos.push_back(std::move(c));
    }
  } else {
    std::vector<size_t> at(b.sweeps.size(), 0);
    while (true) {
      std::vector<SweptValue> c;
      for (size_t s = 0; s < b.sweeps.size(); ++s) c.push_back(swept(s, at[s]));
      combos.push_back(std::move(c));
      size_t s = b.sweeps.size();
      while (s > 0 && ++at[s - 1] == b.sweeps[s - 1].values.size()) at[--s] = 0;
      if (s == 0) break;
    }
  }
  const std::vector<std::string> machines = b.machines.empty() ? std::vector<std::string>{""} : b.machines;
  const std::vector<std::int64_t> seeds = b.seeds.empty() ? std::vector<std::int64_t>{-1} : b.seeds;
  for (const auto& scenario : b.scenarios)
    for (const auto& machine : machines)
      for (const auto& driver : b.drivers)
        for (const auto seed : seeds)
          for (const auto& c : combos) {
            PlannedRun r;
            r.id = fmt::format("r{:04d}", plan.runs.size());
            r.scenario = scenario;
            r.machine = machine;
            r.driver = driver;
            r.seed = seed;
            r.values = c;
            plan.runs.push_back(std::move(r));
          }
  return plan;
}

std::vector<std::string> run_arguments(const Plan& plan, const PlannedRun& run, const std::string& report_dir,
                                       const std::string& results, const std::string& key) {
  std::vector<std::string> a = {"run", run.scenario, "--driver", run.driver, "--quiet", "--report", report_dir,
                                "--results", results, "--trainee", plan.trainee, "--batch", key, "--run-key", run.id};
  if (!run.values.empty()) a.insert(a.end(), {"--params", run.params()});
  if (run.seed >= 0) a.insert(a.end(), {"--seed", std::to_string(run.seed)});
  if (!run.machine.empty()) a.insert(a.end(), {"--machine", run.machine});
  if (plan.until > 0) a.insert(a.end(), {"--until", fmt::format("{}", plan.until)});
  for (const auto& v : run.values) a.insert(a.end(), {"--set", v.path + "=" + v.text});
  return a;
}

}  // namespace hudsim::tools::batch
