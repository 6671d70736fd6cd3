#include "engine/engine_registry.h"

#include <fmt/format.h>

namespace hudsim::engine {

Entity Registry::create() {
  std::uint32_t index;
  if (!free_.empty()) {
    index = free_.back();
    free_.pop_back();
  } else {
    index = static_cast<std::uint32_t>(slots_.size());
    slots_.push_back(Slot{});
  }
  slots_[index].alive = true;
  ++alive_;
  return Entity{index, slots_[index].generation};
}

bool Registry::destroy(Entity e) {
  if (!valid(e)) return false;
  for (auto& s : storages_)
    if (s) s->remove(e.index);
  Slot& slot = slots_[e.index];
  slot.alive = false;
  if (++slot.generation == 0) slot.generation = 1;  // 0 is reserved for the null id
  free_.push_back(e.index);
  --alive_;
  return true;
}

std::string Registry::describe(Entity e) {
  return fmt::format("entity (index {}, generation {})", e.index, e.generation);
}

void Registry::check(Entity e, const char* what) const {
  if (valid(e)) return;
  if (e.is_null()) throw StaleEntityError(fmt::format("{}: null entity id", what));
  if (e.index >= slots_.size())
    throw StaleEntityError(fmt::format("{}: {} was never created", what, describe(e)));
  throw StaleEntityError(fmt::format("{}: stale {} (that slot is now at generation {}{})", what, describe(e),
                                     slots_[e.index].generation, slots_[e.index].alive ? "" : ", free"));
}

}  // namespace hudsim::engine
