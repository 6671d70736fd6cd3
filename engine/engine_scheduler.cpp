#include "engine/engine_scheduler.h"

#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

namespace hudsim::engine {

std::string_view stage_name(Stage s) {
  switch (s) {
    case Stage::kInput: return "input";
    case Stage::kPhysics: return "physics";
    case Stage::kSensors: return "sensors";
    case Stage::kScenario: return "scenario";
    case Stage::kHud: return "hud";
    case Stage::kRecord: return "record";
  }
  return "?";
}

std::int64_t Rate::period(double h) const {
  if (k > 0) return k;
  if (k < 0) throw std::invalid_argument(fmt::format("rate: every {} steps is not a positive step count", k));
  if (!(hz_ > 0.0) || !std::isfinite(hz_))
    throw std::invalid_argument(fmt::format("rate: {} Hz is not a positive finite rate", hz_));
  if (!(h > 0.0)) throw std::invalid_argument("rate: the step h must be positive");
  double steps = 1.0 / (hz_ * h);
  if (steps > 1e12) throw std::invalid_argument(fmt::format("rate: {} Hz is too slow for h = {} s", hz_, h));
  return std::max<std::int64_t>(1, std::llround(steps));
}

Scheduler::Scheduler(double h) : h_(h) {
  if (!(h > 0.0) || !std::isfinite(h)) throw std::invalid_argument(fmt::format("scheduler: step h = {} s must be positive", h));
}

System& Scheduler::add(SystemDecl decl, std::unique_ptr<System> system) {
  if (!system) throw std::logic_error(fmt::format("system '{}': no system given", decl.name));
  for (const auto& e : entries_)
    if (e.decl.name == decl.name) throw std::logic_error(fmt::format("duplicate system '{}'", decl.name));
  if (!entries_.empty() && decl.stage < entries_.back().decl.stage)
    throw std::logic_error(fmt::format("system '{}' (stage {}) declared after '{}' (stage {}): stages must be declared in order",
                                       decl.name, stage_name(decl.stage), entries_.back().decl.name,
                                       stage_name(entries_.back().decl.stage)));
  std::int64_t k;
  try {
    k = decl.rate.period(h_);
  } catch (const std::invalid_argument& e) {
    throw std::logic_error(fmt::format("system '{}': {}", decl.name, e.what()));
  }
  if (decl.phase < 0 || decl.phase >= k)
    throw std::logic_error(fmt::format("system '{}': phase {} is outside 0..{}", decl.name, decl.phase, k - 1));
  entries_.push_back(Entry{std::move(decl), k, 0, std::move(system)});
  return *entries_.back().system;
}

System& Scheduler::add(SystemDecl decl, std::function<void(const StepContext&)> f) {
  return add(std::move(decl), std::make_unique<FunctionSystem>(std::move(f)));
}

void Scheduler::run_step(const StepContext& ctx) {
  for (auto& e : entries_) {
    if (e.period == 1 || ctx.step % e.period == e.decl.phase) {
      e.system->update(ctx);
      ++e.runs;
    }
  }
}

void Scheduler::run_step_until(const StepContext& ctx, Stage last) {
  for (auto& e : entries_) {
    if (e.decl.stage > last) break;  // entries are in stage order
    if (e.period == 1 || ctx.step % e.period == e.decl.phase) {
      e.system->update(ctx);
      ++e.runs;
    }
  }
}

void Scheduler::run_step_after(const StepContext& ctx, Stage last) {
  for (auto& e : entries_) {
    if (e.decl.stage <= last) continue;
    if (e.period == 1 || ctx.step % e.period == e.decl.phase) {
      e.system->update(ctx);
      ++e.runs;
    }
  }
}

const Scheduler::Entry& Scheduler::entry(std::string_view name) const {
  for (const auto& e : entries_)
    if (e.decl.name == name) return e;
  throw std::out_of_range(fmt::format("no system named '{}'", name));
}

std::int64_t Scheduler::period(std::string_view name) const { return entry(name).period; }
double Scheduler::effective_rate(std::string_view name) const {
  return 1.0 / (static_cast<double>(entry(name).period) * h_);
}
std::int64_t Scheduler::run_count(std::string_view name) const { return entry(name).runs; }

std::string Scheduler::describe() const {
  std::string out;
  int i = 0;
  for (const auto& e : entries_)
    out += fmt::format("{:2}. {:<16} {:<8} every {:>5} steps ({:.4g} Hz)\n", ++i, e.decl.name, stage_name(e.decl.stage),
                       e.period, 1.0 / (static_cast<double>(e.period) * h_));
  return out;
}

}  // namespace hudsim::engine
