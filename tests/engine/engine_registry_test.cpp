#include "engine/engine_registry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

namespace hudsim::engine {
namespace {

struct Position {
  double x = 0, y = 0;
};
struct Velocity {
  double vx = 0, vy = 0;
};
struct Tag {
  int id = 0;
};

TEST(Registry, NullIdIsNeverValid) {
  Registry r;
  EXPECT_TRUE(kNullEntity.is_null());
  EXPECT_FALSE(r.valid(kNullEntity));
  Entity e = r.create();
  EXPECT_FALSE(e.is_null());
  EXPECT_NE(e, kNullEntity);
  EXPECT_FALSE(r.valid(kNullEntity));  // index 0 is live now, but the null id is not it
  EXPECT_THROW(r.emplace<Tag>(kNullEntity, Tag{1}), StaleEntityError);
}

TEST(Registry, StaleIdsAreRejectedByEveryAccessor) {
  Registry r;
  Entity a = r.create();
  r.emplace<Position>(a, Position{1, 2});
  ASSERT_TRUE(r.destroy(a));
  EXPECT_FALSE(r.valid(a));
  EXPECT_EQ(r.try_get<Position>(a), nullptr);
  EXPECT_FALSE(r.has<Position>(a));
  EXPECT_FALSE(r.remove<Position>(a));
  EXPECT_FALSE(r.destroy(a));
  EXPECT_THROW(r.get<Position>(a), StaleEntityError);
  EXPECT_THROW(r.emplace<Position>(a, Position{}), StaleEntityError);

  // The slot is reused with a new generation: the old id must not see the new entity's components.
  Entity b = r.create();
  EXPECT_EQ(b.index, a.index);
  EXPECT_NE(b.generation, a.generation);
  r.emplace<Position>(b, Position{5, 6});
  EXPECT_EQ(r.try_get<Position>(a), nullptr);
  EXPECT_FALSE(r.valid(a));
  EXPECT_EQ(r.get<Position>(b).x, 5);
  try {
    r.get<Position>(a);
    FAIL() << "stale id accepted";
  } catch (const StaleEntityError& e) {
    EXPECT_STREQ(e.what(), "get: stale entity (index 0, generation 1) (that slot is now at generation 2)");
  }
}

TEST(Registry, NeverCreatedIdIsRejected) {
  Registry r;
  Entity forged{7, 1};
  EXPECT_FALSE(r.valid(forged));
  try {
    r.emplace<Tag>(forged, Tag{});
    FAIL();
  } catch (const StaleEntityError& e) {
    EXPECT_STREQ(e.what(), "emplace: entity (index 7, generation 1) was never created");
  }
}

TEST(Registry, DestroyRemovesAllComponents) {
  Registry r;
  Entity a = r.create(), b = r.create();
  r.emplace<Position>(a, Position{1, 0});
  r.emplace<Velocity>(a, Velocity{2, 0});
  r.emplace<Position>(b, Position{3, 0});
  r.destroy(a);
  EXPECT_EQ(r.storage<Position>().size(), 1u);
  EXPECT_EQ(r.storage<Velocity>().size(), 0u);
  EXPECT_EQ(r.get<Position>(b).x, 3);
  EXPECT_EQ(r.alive_count(), 1u);
}

TEST(Registry, ComponentsAddReplaceRemove) {
  Registry r;
  Entity e = r.create();
  EXPECT_FALSE(r.has<Tag>(e));
  r.emplace<Tag>(e, Tag{1});
  r.emplace<Tag>(e, Tag{2});  // replaces
  EXPECT_EQ(r.get<Tag>(e).id, 2);
  EXPECT_EQ(r.storage<Tag>().size(), 1u);
  EXPECT_TRUE(r.remove<Tag>(e));
  EXPECT_FALSE(r.remove<Tag>(e));
  EXPECT_THROW(r.get<Tag>(e), std::out_of_range);
}

TEST(Registry, SwapAndPopKeepsOtherComponentsAttached) {
  Registry r;
  std::vector<Entity> es;
  for (int i = 0; i < 10; ++i) {
    es.push_back(r.create());
    r.emplace<Tag>(es.back(), Tag{i});
  }
  for (int i = 0; i < 10; i += 3) r.remove<Tag>(es[i]);
  for (int i = 0; i < 10; ++i) {
    if (i % 3 == 0) EXPECT_FALSE(r.has<Tag>(es[i]));
    else EXPECT_EQ(r.get<Tag>(es[i]).id, i);
  }
}

TEST(Registry, ViewVisitsExactlyTheEntitiesWithAllComponents) {
  Registry r;
  std::set<std::uint32_t> expected;
  for (int i = 0; i < 20; ++i) {
    Entity e = r.create();
    r.emplace<Position>(e, Position{double(i), 0});
    if (i % 2 == 0) r.emplace<Velocity>(e, Velocity{1, 0});
    if (i % 3 == 0) r.emplace<Tag>(e, Tag{i});
    if (i % 2 == 0 && i % 3 == 0) expected.insert(e.index);
  }
  std::set<std::uint32_t> seen;
  r.view<Position, Velocity, Tag>().each([&](Entity e, Position& p, Velocity& v, Tag& t) {
    EXPECT_EQ(p.x, t.id);
    EXPECT_EQ(v.vx, 1);
    seen.insert(e.index);
  });
  EXPECT_EQ(seen, expected);
  EXPECT_EQ(r.view<Position>().count(), 20u);
  EXPECT_EQ((r.view<Position, Velocity>().count()), 10u);
}

TEST(Registry, ViewWritesThrough) {
  Registry r;
  Entity e = r.create();
  r.emplace<Position>(e, Position{0, 0});
  r.emplace<Velocity>(e, Velocity{2, 3});
  r.view<Position, Velocity>().each([](Entity, Position& p, Velocity& v) {
    p.x += v.vx;
    p.y += v.vy;
  });
  EXPECT_EQ(r.get<Position>(e).x, 2);
  EXPECT_EQ(r.get<Position>(e).y, 3);
}

TEST(Registry, ManyCreateDestroyCyclesKeepIdsUnique) {
  Registry r;
  std::set<std::pair<std::uint32_t, std::uint32_t>> issued;
  std::vector<Entity> live;
  for (int round = 0; round < 100; ++round) {
    for (int i = 0; i < 5; ++i) {
      Entity e = r.create();
      EXPECT_TRUE(issued.insert({e.index, e.generation}).second) << "id issued twice";
      live.push_back(e);
    }
    for (int i = 0; i < 4; ++i) {
      r.destroy(live.back());
      live.pop_back();
    }
  }
  EXPECT_EQ(r.alive_count(), live.size());
  for (auto e : live) EXPECT_TRUE(r.valid(e));
}

}  // namespace
}  // namespace hudsim::engine
