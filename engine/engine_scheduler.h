// Systems and the fixed-step scheduler.
//
// Time is an integer step counter n; t = n * h is computed, never accumulated. The physics runs every
// step (h, default 1.3 ms); every other system runs every k-th step, declared either as k or as a rate
// in Hz (k = round(1 / (rate * h)), at least 1; effective_rate() tells the rate actually obtained).
// A system with period k and phase p runs on the steps n with n % k == p.
//
// Order is explicit: systems run in the order they were added, and each declares its stage; adding a
// system of an earlier stage than the last one added is an error, so the declared order reads as
// input -> physics -> sensors -> scenario -> HUD -> recording.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "engine/engine_controls.h"

namespace hudsim::engine {

class Registry;
class SignalBus;

enum class Stage : std::uint8_t { kInput, kPhysics, kSensors, kScenario, kHud, kRecord };
std::string_view stage_name(Stage s);

// What a system sees in one step.
struct StepContext {
  std::int64_t step = 0;  // n: this step advances the state from t = n h to (n + 1) h
  double t = 0.0;         // n * h, s
  double h = 0.0;         // physics step, s
  Registry* registry = nullptr;
  SignalBus* bus = nullptr;
  Controls* controls = nullptr;
  bool* stop = nullptr;   // a system sets *stop = true to end the run after this step
};

// A system: a named function over the registry and the bus. update() must not allocate.
class System {
 public:
  virtual ~System() = default;
  virtual void update(const StepContext& ctx) = 0;
};

// A system from a callable (tests, small glue). Calling it does not allocate.
class FunctionSystem final : public System {
 public:
  explicit FunctionSystem(std::function<void(const StepContext&)> f) : f_(std::move(f)) {}
  void update(const StepContext& ctx) override { f_(ctx); }

 private:
  std::function<void(const StepContext&)> f_;
};

// How often a system runs: every k-th step, or at a rate in Hz converted to k for a given h.
struct Rate {
  static Rate every(std::int64_t k) { return Rate{k, 0.0}; }
  static Rate hz(double rate) { return Rate{0, rate}; }
  std::int64_t k = 1;   // when > 0
  double hz_ = 0.0;     // when k == 0
  // Steps per run for step h. Throws std::invalid_argument for a non-positive k or rate.
  std::int64_t period(double h) const;
};

struct SystemDecl {
  std::string name;
  Stage stage = Stage::kPhysics;
  Rate rate = Rate::every(1);
  std::int64_t phase = 0;  // runs when n % k == phase (0 <= phase < k)
};

class Scheduler {
 public:
  explicit Scheduler(double h);
  double h() const { return h_; }

  // Adds a system at the end of the declared order. Throws std::logic_error when its stage comes
  // before the last one's, on a duplicate name, or for a bad rate or phase.
  System& add(SystemDecl decl, std::unique_ptr<System> system);
  System& add(SystemDecl decl, std::function<void(const StepContext&)> f);

  // Runs the systems due at ctx.step, in declared order. Does not allocate.
  void run_step(const StepContext& ctx);
  // The same in two parts: the systems of stages up to `last` (the loop integration: input, physics,
  // sensors, scenario), then the later ones (HUD, recording).
  void run_step_until(const StepContext& ctx, Stage last);
  void run_step_after(const StepContext& ctx, Stage last);

  std::size_t size() const { return entries_.size(); }
  std::int64_t period(std::string_view name) const;
  double effective_rate(std::string_view name) const;  // Hz
  std::int64_t run_count(std::string_view name) const;
  // One line per system: order, name, stage, period, effective rate.
  std::string describe() const;

 private:
  struct Entry {
    SystemDecl decl;
    std::int64_t period = 1;
    std::int64_t runs = 0;
    std::unique_ptr<System> system;
  };
  const Entry& entry(std::string_view name) const;

  double h_;
  std::vector<Entry> entries_;
};

}  // namespace hudsim::engine
