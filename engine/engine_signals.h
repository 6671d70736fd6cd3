// The signal bus: named scalar signals with units, registered at load and bound to slots.
// Writers and readers resolve a name to a SignalId once (at load); per step they only index.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace hudsim::engine {

struct SignalId {
  std::uint32_t index = UINT32_MAX;
  constexpr bool valid() const { return index != UINT32_MAX; }
  friend constexpr bool operator==(SignalId, SignalId) = default;
};

struct SignalInfo {
  std::string name;  // dotted, e.g. "engine.speed"
  std::string unit;  // display unit of the value as stored: SI ("rad/s", "m", "kg", "Pa", "1" for none)
  std::string doc;   // one line
};

class SignalBus {
 public:
  // Registers a signal (load time only). Throws std::logic_error after freeze() or on a duplicate name.
  SignalId add(SignalInfo info, double initial = 0.0);
  // Resolves a name (load time). Empty when no such signal exists.
  std::optional<SignalId> find(std::string_view name) const;
  // Ends registration: from now on only set/get are allowed.
  void freeze() { frozen_ = true; }
  bool frozen() const { return frozen_; }

  void set(SignalId id, double value) { values_[id.index] = value; }
  double get(SignalId id) const { return values_[id.index]; }

  std::size_t size() const { return values_.size(); }
  const SignalInfo& info(SignalId id) const { return infos_[id.index]; }
  std::span<const double> values() const { return values_; }
  std::span<const SignalInfo> infos() const { return infos_; }

 private:
  std::vector<SignalInfo> infos_;
  std::vector<double> values_;
  std::map<std::string, std::uint32_t, std::less<>> index_;  // name -> index, for find()
  bool frozen_ = false;
};

// Thrown when names cannot be bound: lists every unknown name (with a "did you mean"), and every
// unit that differs from the one the binder expects.
class SignalBindError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Binds names to SignalIds once, at load; a reader or writer then only indexes the bus per step.
//   SignalBinder b(bus, "hud gauge 'tach'");
//   b.bind("engine.speed", speed_id_, "rad/s").bind("vehicle.gear", gear_id_);
//   b.check();  // throws SignalBindError naming every problem
// Unknown names leave the id invalid; nothing is thrown before check(), so all problems are reported at once.
class SignalBinder {
 public:
  SignalBinder(const SignalBus& bus, std::string who) : bus_(bus), who_(std::move(who)) {}
  // expected_unit empty: any unit is accepted.
  SignalBinder& bind(std::string_view name, SignalId& out, std::string_view expected_unit = {});
  bool ok() const { return problems_.empty(); }
  const std::vector<std::string>& problems() const { return problems_; }
  void check() const;

 private:
  const SignalBus& bus_;
  std::string who_;
  std::vector<std::string> problems_;
};

// Resolves one name; throws SignalBindError ("<who>: unknown signal 'x' (did you mean 'y'?)").
SignalId bind_signal(const SignalBus& bus, std::string_view name, std::string_view who,
                     std::string_view expected_unit = {});

}  // namespace hudsim::engine
