#include "engine/engine_signals.h"

#include <fmt/format.h>

#include "engine/engine_text.h"

namespace hudsim::engine {

SignalId SignalBus::add(SignalInfo info, double initial) {
  if (frozen_) throw std::logic_error("signal bus is frozen; cannot add '" + info.name + "'");
  if (info.name.empty()) throw std::logic_error("signal with an empty name");
  if (find(info.name)) throw std::logic_error("duplicate signal '" + info.name + "'");
  const auto index = static_cast<std::uint32_t>(values_.size());
  index_.emplace(info.name, index);
  infos_.push_back(std::move(info));
  values_.push_back(initial);
  return SignalId{index};
}

std::optional<SignalId> SignalBus::find(std::string_view name) const {
  if (auto it = index_.find(name); it != index_.end()) return SignalId{it->second};
  return std::nullopt;
}

namespace {
std::string unknown_message(const SignalBus& bus, std::string_view name, std::string_view who) {
  std::vector<std::string_view> names;
  names.reserve(bus.size());
  for (const auto& i : bus.infos()) names.push_back(i.name);
  std::string msg = fmt::format("{}: unknown signal '{}'", who, name);
  if (auto hint = closest_match(name, names)) msg += fmt::format(" (did you mean '{}'?)", *hint);
  else if (names.empty()) msg += " (no signals are registered)";
  return msg;
}
}  // namespace

SignalBinder& SignalBinder::bind(std::string_view name, SignalId& out, std::string_view expected_unit) {
  out = SignalId{};
  auto id = bus_.find(name);
  if (!id) {
    problems_.push_back(unknown_message(bus_, name, who_));
    return *this;
  }
  const auto& unit = bus_.info(*id).unit;
  if (!expected_unit.empty() && unit != expected_unit) {
    problems_.push_back(fmt::format("{}: signal '{}' is in '{}', expected '{}'", who_, name, unit, expected_unit));
    return *this;
  }
  out = *id;
  return *this;
}

void SignalBinder::check() const {
  if (problems_.empty()) return;
  std::string all;
  for (const auto& p : problems_) {
    if (!all.empty()) all += '\n';
    all += p;
  }
  throw SignalBindError(all);
}

SignalId bind_signal(const SignalBus& bus, std::string_view name, std::string_view who, std::string_view expected_unit) {
  SignalId id;
  SignalBinder(bus, std::string(who)).bind(name, id, expected_unit).check();
  return id;
}

}  // namespace hudsim::engine
