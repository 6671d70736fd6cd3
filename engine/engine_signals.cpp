#include "engine/engine_signals.h"

#include <stdexcept>

namespace hudsim::engine {

SignalId SignalBus::add(SignalInfo info, double initial) {
  if (frozen_) throw std::logic_error("signal bus is frozen; cannot add '" + info.name + "'");
  if (find(info.name)) throw std::logic_error("duplicate signal '" + info.name + "'");
  infos_.push_back(std::move(info));
  values_.push_back(initial);
  return SignalId{static_cast<std::uint32_t>(values_.size() - 1)};
}

std::optional<SignalId> SignalBus::find(std::string_view name) const {
  for (std::size_t i = 0; i < infos_.size(); ++i)
    if (infos_[i].name == name) return SignalId{static_cast<std::uint32_t>(i)};
  return std::nullopt;
}

}  // namespace hudsim::engine
