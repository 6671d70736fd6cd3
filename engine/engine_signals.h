// The signal bus: named scalar signals with units, registered at load and bound to slots.
// Writers and readers resolve a name to a SignalId once (at load); per step they only index.
#pragma once

#include <cstdint>
#include <optional>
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
  bool frozen_ = false;
};

}  // namespace hudsim::engine
