// The height field alone (physics/sand/sand_field.h): piles from content, exact quanta, the
// relaxation to the angle of repose.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "physics/sand/sand.h"

namespace hudsim::test {
namespace {

using namespace physics::sand;
using physics::Vec3;
constexpr double kDeg = std::numbers::pi / 180.0;

dsl::WorldDesc world_with(dsl::SandPileDesc pile, double repose = 34 * kDeg) {
  dsl::WorldDesc w;
  w.sand.present = true;
  w.sand.x_min = -4, w.sand.x_max = 4, w.sand.y_min = -4, w.sand.y_max = 4;
  w.sand.repose = repose;
  pile.name = "p";
  w.sand.piles.push_back(pile);
  return w;
}

struct Field {
  SandModel m;
  FieldState f;
};
Field make(const dsl::WorldDesc& w) {
  std::shared_ptr<const physics::vehicle::Terrain> flat(physics::vehicle::make_terrain(w.terrain));
  Field r{make_sand_model(w.sand, w, nullptr, physics::BodyIndex{}, physics::Vec3::Zero(), 1.3e-3, flat), {}};
  r.f = make_field_state(r.m, w.sand, "test.world");
  return r;
}

// The steepest slope between 4-neighbours, deg.
double steepest(const Field& x) {
  double s = 0.0;
  for (int j = 0; j + 1 < x.m.ny; ++j)
    for (int i = 0; i + 1 < x.m.nx; ++i) {
      const double h = cell_height(x.m, x.f, x.m.cell_index(i, j));
      s = std::max({s, std::abs(h - cell_height(x.m, x.f, x.m.cell_index(i + 1, j))),
                    std::abs(h - cell_height(x.m, x.f, x.m.cell_index(i, j + 1)))});
    }
  return std::atan(s / x.m.cell) / kDeg;
}

TEST(SandField, AConeHasTheVolumeOfItsShapeInWholeQuanta) {
  dsl::SandPileDesc p;
  p.size_x = 6, p.size_y = 5, p.height = 1.2;
  Field x = make(world_with(p));
  const double volume = std::numbers::pi / 3 * 3.0 * 2.5 * 1.2;  // elliptic cone
  const double mass = x.f.total * x.m.quantum;
  std::printf("cone 6 x 5 x 1.2 m: %.1f kg (shape %.1f kg), %d x %d cells\n", mass, volume * 1600, x.m.nx, x.m.ny);
  EXPECT_NEAR(mass, volume * 1600, 0.01 * volume * 1600);
}

TEST(SandField, AStaticPileBelowReposeKeepsItsShapeAndMass) {
  dsl::SandPileDesc p;
  p.size_x = 6, p.size_y = 5, p.height = 1.2;  // flanks at 22-26 deg < 34 deg
  Field x = make(world_with(p));
  const auto q0 = x.f.q;
  const Quanta total = x.f.total;
  for (int k = 0; k < 2000; ++k) relax_field(x.m, x.f);
  EXPECT_EQ(x.f.total, total);
  EXPECT_EQ(x.f.q, q0);           // not a quantum moved
  EXPECT_TRUE(x.f.active.empty());  // and nothing left to do
}

TEST(SandField, APileSteeperThanReposeSlumpsToIt) {
  dsl::SandPileDesc p;
  p.shape = dsl::SandPileDesc::Shape::ridge;
  p.size_x = 3, p.size_y = 2, p.height = 1.5;  // flanks at 56 deg
  Field x = make(world_with(p, 34 * kDeg));
  const Quanta total = x.f.total;
  const double before = steepest(x);
  int passes = 0;
  while (!x.f.active.empty() && passes < 100000) relax_field(x.m, x.f), ++passes;
  const double after = steepest(x);
  Quanta sum = 0;
  for (const auto q : x.f.q) sum += q;
  std::printf("ridge: steepest slope %.1f deg -> %.2f deg after %d passes (repose 34 deg)\n", before, after, passes);
  EXPECT_GT(before, 50.0);
  EXPECT_LE(after, 34.0 + 1.0);  // relaxation stops below 4 quanta of excess: 1 mm per 5 cm cell, ~1 deg
  EXPECT_GE(after, 34.0 - 2.0);
  EXPECT_EQ(sum, total);
  EXPECT_EQ(x.f.total, total);
}

TEST(SandField, DepositsAreTaggedByTheDeliveryZoneAndTakenFirst) {
  dsl::SandPileDesc p;
  p.size_x = 2, p.size_y = 2, p.height = 0.5;
  dsl::WorldDesc w = world_with(p);
  w.zones.push_back({"dump", 2.5, 2.5, 2, 2});
  w.sand.delivery = "dump";
  Field x = make(w);
  const int in = cell_at(x.m, 2.5, 2.5), out = cell_at(x.m, 0.0, 0.0);
  deposit_in_cell(x.m, x.f, in, 5000);
  deposit_in_cell(x.m, x.f, out, 3000);
  EXPECT_EQ(x.f.total_moved, 5000);
  EXPECT_EQ(x.f.total_spilled, 3000);
  EXPECT_EQ(take_from_cell(x.m, x.f, out, 1000), 1000);  // the spill on top goes first
  EXPECT_EQ(x.f.total_spilled, 2000);
}

// The digging resistance against its closed forms (sand_digging.h): an edge point d below the
// surface just ahead of it, moving into the pile faster than the regularization speed, meets
// N_gamma rho g d^2 w against its velocity (the fundamental earthmoving equation's gravity term);
// a support point d below the surface at rest carries bearing_stiffness A d. Both scale with the
// world's `cutting_factor` and `bearing_stiffness`.
TEST(SandDigging, ResistanceFollowsTheEarthmovingEquationAndTheBearingPenalty) {
  dsl::SandPileDesc p;
  p.size_x = 6, p.size_y = 6, p.height = 1.0;
  for (const double factor : {1.5, 3.0}) {
    dsl::WorldDesc w = world_with(p);
    w.sand.cutting_factor = factor;
    w.sand.bearing_stiffness = 4.0e6;
    Field x = make(w);
    ToolModel& t = x.m.tool;
    t.present = true;
    t.body = physics::BodyIndex{1};
    t.inner_min_B = Vec3::Constant(-0.3), t.inner_max_B = Vec3::Constant(0.3);
    t.edge_points_B = {Vec3(0.3, 0.0, -0.3)};
    t.edge_width = 0.1;
    physics::BodyKinematics k;
    k.p_WBcm = Vec3(-0.6, 0.2, 0.55);
    const Vec3 edge = k.point_position(t.edge_points_B[0]);
    const double H = surface_height(x.m, x.f, edge.x() + 2.0 * x.m.cell, edge.y());
    const double d = H - edge.z();
    ASSERT_GT(d, 0.1);
    k.v_WO = Vec3(0.5, 0.0, 0.0);  // translating along +x at 0.5 m/s (into the pile)
    physics::Loads loads;
    loads.resize(2, 0);
    dig_forces(x.m, x.f, k, loads);
    const double expected = factor * 1600.0 * 9.81 * d * d * 0.1;
    const Vec3 f = loads.wrenches()[1].head<3>();
    std::printf("cutting: N_gamma %.1f, depth %.3f m: %.1f N, closed form %.1f N\n", factor, d, -f.x(), expected);
    EXPECT_NEAR(-f.x(), expected, 1e-9 * expected);
    EXPECT_NEAR(f.y(), 0.0, 1e-9);
    EXPECT_NEAR(f.z(), 0.0, 1e-9);
    // bearing: a support point at the same depth, the tool at rest
    t.edge_points_B.clear();
    t.support_points_B = {Vec3(0.0, 0.0, -0.3)};
    t.support_area = 0.02;
    k.v_WO = Vec3::Zero();
    const Vec3 s = k.point_position(t.support_points_B[0]);
    const double ds = surface_height(x.m, x.f, s.x(), s.y()) - s.z();
    ASSERT_GT(ds, 0.0);
    loads.clear();
    dig_forces(x.m, x.f, k, loads);
    EXPECT_NEAR(loads.wrenches()[1](2), 4.0e6 * 0.02 * ds, 1e-9 * 4.0e6 * 0.02 * ds);
  }
}

// The field lies on the rigid terrain, not on z = 0: a cell's base is the terrain height at its
// centre and its quanta are the sand above that, so a pile is the same sand on any ground, a bare
// cell is the ground itself (the bucket digs only sand, the tires and the sand meet), and a pile on
// ground gentler than the angle of repose stays put.
TEST(SandField, TheFieldMeasuresSandAboveTheTerrainAtEachCell) {
  dsl::SandPileDesc p;
  p.size_x = 6, p.size_y = 5, p.height = 1.2;  // flanks at 22-26 deg
  dsl::WorldDesc flat_world = world_with(p);
  dsl::WorldDesc wavy_world = flat_world;
  wavy_world.terrain.kind = dsl::TerrainDesc::Kind::undulations;
  wavy_world.terrain.amplitude = 0.05;  // 5 cm over a 4 m wavelength: at most 4.5 deg, 31 deg with the flanks
  wavy_world.terrain.wavelength_x = 4.0, wavy_world.terrain.wavelength_y = 3.0;
  Field flat = make(flat_world), wavy = make(wavy_world);
  const auto ground = physics::vehicle::make_terrain(wavy_world.terrain);
  EXPECT_EQ(wavy.f.q, flat.f.q);  // the same sand, quantum for quantum
  EXPECT_EQ(wavy.f.total, flat.f.total);
  double base_off = 0.0, depth_off = 0.0, lowest = 0.0;
  for (int j = 0; j < wavy.m.ny; ++j)
    for (int i = 0; i < wavy.m.nx; ++i) {
      const int c = wavy.m.cell_index(i, j);
      const double x = wavy.m.x0 + (i + 0.5) * wavy.m.cell, y = wavy.m.y0 + (j + 0.5) * wavy.m.cell;
      const double g = ground->height(x, y);
      lowest = std::min(lowest, g);
      base_off = std::max(base_off, std::abs(wavy.m.base[static_cast<std::size_t>(c)] - g));
      // the sand's depth over the ground is the flat pile's height over z = 0
      depth_off = std::max(depth_off, std::abs((cell_height(wavy.m, wavy.f, c) - g) - cell_height(flat.m, flat.f, c)));
    }
  EXPECT_LT(lowest, -0.04);  // the ground does undulate under the field
  EXPECT_LT(base_off, 1e-12);
  EXPECT_LT(depth_off, 1e-9);
  // Bare ground (between cell centres too: bilinear, within 0.1 mm) and outside the grid: the terrain.
  for (const auto& [x, y] : {std::pair{-3.9, -3.9}, {-3.33, 3.71}, {3.8, -3.52}, {7.0, 1.0}})
    EXPECT_NEAR(surface_height(wavy.m, wavy.f, x, y), ground->height(x, y), 1e-4) << x << ", " << y;
  // A bare cell has no sand to give, however low its ground.
  EXPECT_EQ(take_from_cell(wavy.m, wavy.f, cell_at(wavy.m, -3.9, -3.9), 100), 0);
  // Below repose on the gentle ground: not a quantum moves, bare cells included.
  const auto q0 = wavy.f.q;
  for (int k = 0; k < 2000; ++k) relax_field(wavy.m, wavy.f);
  EXPECT_EQ(wavy.f.q, q0);
}

}  // namespace
}  // namespace hudsim::test
