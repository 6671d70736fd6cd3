// Entity-component registry: entities are small value ids (index + generation), components are
// plain structs kept in one sparse set per component type, systems iterate views over component sets.
//
// Entity ids: the null id is {0, 0}; live generations start at 1. Destroying an entity bumps the
// generation of its slot, so every id handed out before is stale from then on and every accessor
// rejects it (emplace/get throw, try_get returns nullptr, has/remove/destroy return false).
#pragma once

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace hudsim::engine {

struct Entity {
  std::uint32_t index = 0;
  std::uint32_t generation = 0;  // 0 only for the null id
  constexpr bool is_null() const { return generation == 0; }
  friend constexpr bool operator==(Entity, Entity) = default;
};
inline constexpr Entity kNullEntity{};

// Thrown by accessors that cannot return "nothing" when handed a null or stale id.
class StaleEntityError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

namespace detail {
inline std::uint32_t next_component_type_id() {
  static std::uint32_t counter = 0;
  return counter++;
}
template <class T>
std::uint32_t component_type_id() {
  static const std::uint32_t id = next_component_type_id();
  return id;
}

class StorageBase {
 public:
  virtual ~StorageBase() = default;
  virtual bool remove(std::uint32_t index) = 0;
};
}  // namespace detail

// Dense storage of one component type: a sparse array from entity index to a dense slot, and the
// dense arrays of owners and values (iteration touches only the dense arrays).
template <class T>
class ComponentStorage final : public detail::StorageBase {
 public:
  static constexpr std::uint32_t kAbsent = UINT32_MAX;

  bool contains(std::uint32_t index) const { return index < sparse_.size() && sparse_[index] != kAbsent; }
  T* find(std::uint32_t index) { return contains(index) ? &values_[sparse_[index]] : nullptr; }
  const T* find(std::uint32_t index) const { return contains(index) ? &values_[sparse_[index]] : nullptr; }

  template <class... Args>
  T& emplace(Entity e, Args&&... args) {
    if (e.index >= sparse_.size()) sparse_.resize(e.index + 1, kAbsent);
    if (sparse_[e.index] != kAbsent) {
      T& slot = values_[sparse_[e.index]];
      slot = T{std::forward<Args>(args)...};
      return slot;
    }
    sparse_[e.index] = static_cast<std::uint32_t>(values_.size());
    owners_.push_back(e);
    values_.push_back(T{std::forward<Args>(args)...});
    return values_.back();
  }

  // Swap-and-pop: O(1), does not keep the order of the other components.
  bool remove(std::uint32_t index) override {
    if (!contains(index)) return false;
    std::uint32_t slot = sparse_[index];
    std::uint32_t last = static_cast<std::uint32_t>(values_.size() - 1);
    if (slot != last) {
      values_[slot] = std::move(values_[last]);
      owners_[slot] = owners_[last];
      sparse_[owners_[slot].index] = slot;
    }
    values_.pop_back();
    owners_.pop_back();
    sparse_[index] = kAbsent;
    return true;
  }

  std::size_t size() const { return values_.size(); }
  const std::vector<Entity>& owners() const { return owners_; }
  std::vector<T>& values() { return values_; }
  const std::vector<T>& values() const { return values_; }

 private:
  std::vector<std::uint32_t> sparse_;  // entity index -> dense slot, kAbsent when none
  std::vector<Entity> owners_;         // (size) entity owning each dense slot
  std::vector<T> values_;              // (size) component values
};

class Registry;

// Entities that have every component in Ts. Iterates the smallest storage and checks the others.
template <class... Ts>
class View {
 public:
  explicit View(Registry& registry);

  // f(Entity, Ts&...) for each matching entity. Do not add or remove components of Ts inside f.
  template <class F>
  void each(F&& f);
  std::size_t count();

 private:
  std::tuple<ComponentStorage<Ts>*...> storages_;
};

class Registry {
 public:
  Entity create();
  // Destroys a live entity and all its components. False for a null or stale id.
  bool destroy(Entity e);
  bool valid(Entity e) const {
    return !e.is_null() && e.index < slots_.size() && slots_[e.index].alive &&
           slots_[e.index].generation == e.generation;
  }
  std::size_t alive_count() const { return alive_; }

  template <class T, class... Args>
  T& emplace(Entity e, Args&&... args) {
    check(e, "emplace");
    return storage<T>().emplace(e, std::forward<Args>(args)...);
  }
  template <class T>
  T* try_get(Entity e) {
    if (!valid(e)) return nullptr;
    auto* s = find_storage<T>();
    return s ? s->find(e.index) : nullptr;
  }
  template <class T>
  const T* try_get(Entity e) const {
    return const_cast<Registry*>(this)->try_get<T>(e);
  }
  template <class T>
  T& get(Entity e) {
    check(e, "get");
    T* c = try_get<T>(e);
    if (!c) throw std::out_of_range(describe(e) + " has no such component");
    return *c;
  }
  template <class T>
  bool has(Entity e) const {
    return try_get<T>(e) != nullptr;
  }
  template <class T>
  bool remove(Entity e) {
    if (!valid(e)) return false;
    auto* s = find_storage<T>();
    return s && s->remove(e.index);
  }

  template <class... Ts>
  View<Ts...> view() {
    return View<Ts...>(*this);
  }

  template <class T>
  ComponentStorage<T>& storage() {
    std::uint32_t id = detail::component_type_id<T>();
    if (id >= storages_.size()) storages_.resize(id + 1);
    if (!storages_[id]) storages_[id] = std::make_unique<ComponentStorage<T>>();
    return static_cast<ComponentStorage<T>&>(*storages_[id]);
  }
  template <class T>
  ComponentStorage<T>* find_storage() {
    std::uint32_t id = detail::component_type_id<T>();
    return id < storages_.size() ? static_cast<ComponentStorage<T>*>(storages_[id].get()) : nullptr;
  }

  static std::string describe(Entity e);

 private:
  struct Slot {
    std::uint32_t generation = 1;
    bool alive = false;
  };
  void check(Entity e, const char* what) const;

  std::vector<Slot> slots_;
  std::vector<std::uint32_t> free_;  // indices of destroyed entities, reused last-in first-out
  std::vector<std::unique_ptr<detail::StorageBase>> storages_;  // by component type id
  std::size_t alive_ = 0;
};

template <class... Ts>
View<Ts...>::View(Registry& registry) : storages_(&registry.storage<Ts>()...) {}

template <class... Ts>
template <class F>
void View<Ts...>::each(F&& f) {
  // Lead with the smallest storage: the others are only probed.
  std::size_t smallest = SIZE_MAX;
  const std::vector<Entity>* lead = nullptr;
  std::apply(
      [&](auto*... s) {
        ((s->size() < smallest ? (smallest = s->size(), lead = &s->owners(), 0) : 0), ...);
      },
      storages_);
  if (!lead) return;
  // Iterate backwards so that f may destroy the current entity's other components safely.
  for (std::size_t i = lead->size(); i-- > 0;) {
    Entity e = (*lead)[i];
    bool all = std::apply([&](auto*... s) { return (s->contains(e.index) && ...); }, storages_);
    if (all) std::apply([&](auto*... s) { f(e, *s->find(e.index)...); }, storages_);
  }
}

template <class... Ts>
std::size_t View<Ts...>::count() {
  std::size_t n = 0;
  each([&n](Entity, Ts&...) { ++n; });
  return n;
}

}  // namespace hudsim::engine
