// Height fields: the grid is exact on planes (bilinear), its normals match, the border holds
// outside; force points and box corners on a grid terrain.
#include "physics/contact/contact_heightfield.h"

#include "physics/contact/contact_element.h"

#include <gtest/gtest.h>

#include <cmath>

namespace hudsim::physics::contact {
namespace {

GridHeightField plane_grid(double z0, double sx, double sy) {
  const int nx = 11, ny = 7;
  std::vector<double> h;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) h.push_back(z0 + sx * (-5.0 + 1.0 * i) + sy * (-3.0 + 1.0 * j));
  return GridHeightField(-5.0, -3.0, 1.0, 1.0, nx, ny, std::move(h));
}

TEST(ContactHeightField, GridReproducesAPlaneInside) {
  const GridHeightField grid = plane_grid(0.5, 0.2, -0.1);
  const PlaneHeightField plane(0.5, 0.2, -0.1);
  for (double x = -4.9; x < 5.0; x += 0.37)
    for (double y = -2.9; y < 3.0; y += 0.41) {
      EXPECT_NEAR(grid.height(x, y), plane.height(x, y), 1e-12);
      EXPECT_NEAR((grid.normal(x, y) - plane.normal(x, y)).norm(), 0.0, 1e-12);
    }
  EXPECT_NEAR(plane.normal(0, 0).norm(), 1.0, 1e-15);
}

TEST(ContactHeightField, GridHoldsTheBorderOutside) {
  const GridHeightField grid = plane_grid(0.0, 0.2, 0.0);
  EXPECT_NEAR(grid.height(-50.0, 0.0), grid.height(-5.0, 0.0), 1e-15);
  EXPECT_NEAR(grid.height(50.0, 1.0), grid.height(5.0, 1.0), 1e-15);
  EXPECT_NEAR((grid.normal(50.0, 1.0) - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-15);
}

TEST(ContactHeightField, BadGridIsRejected) {
  EXPECT_THROW(GridHeightField(0, 0, 1, 1, 1, 3, std::vector<double>(3)), std::invalid_argument);
  EXPECT_THROW(GridHeightField(0, 0, 1, 1, 2, 2, std::vector<double>(3)), std::invalid_argument);
  EXPECT_THROW(GridHeightField(0, 0, 0, 1, 2, 2, std::vector<double>(4)), std::invalid_argument);
  EXPECT_THROW(GridHeightField(0, 0, 1, 1, 2, 2, {0, 0, std::nan(""), 0}), std::invalid_argument);
}

// A force point (e.g. a bucket tooth) 2 mm below a sloped grid terrain gets K d along the normal.
TEST(ContactHeightField, ForcePointBelowGridTerrainIsPushedOutAlongTheNormal) {
  auto terrain = std::make_shared<GridHeightField>(plane_grid(0.0, 0.3, 0.0));
  ContactBodies bodies;
  bodies.names = {"ground", "bucket"};
  dsl::ContactDesc d;
  d.default_pair = {.stiffness = 2e5, .damping = 0.0, .friction = 0.0, .slip_velocity = 1e-3};
  d.force_points.push_back({.body = "bucket", .name = "tooth", .p_BP = {0.5, 0.0, 0.0}});
  ContactElement e(compile_contact(d, bodies), terrain);
  std::vector<BodyKinematics> kin(2);
  const double x = 1.5, depth_vertical = 0.002;
  kin[1].p_WBcm = Vec3(x - 0.5, 0.0, terrain->height(x, 0.0) - depth_vertical);
  ElementContext ctx;
  ctx.bodies = kin;
  Loads loads;
  loads.resize(2, 0);
  e.evaluate(ctx, {}, {}, loads);
  const Vec3 n = terrain->normal(x, 0.0);
  const Vec3 f = loads.wrenches()[1].head<3>();
  // Depth normal to the plane: vertical depth times n_z.
  EXPECT_NEAR((f - 2e5 * depth_vertical * n.z() * n).norm(), 0.0, 1e-9);
  const Vec3 p_WP(x, 0.0, terrain->height(x, 0.0) - depth_vertical);
  EXPECT_NEAR((loads.wrenches()[1].tail<3>() - p_WP.cross(f)).norm(), 0.0, 1e-9);
  EXPECT_EQ(e.stats().terrain_contacts, 1);
}

}  // namespace
}  // namespace hudsim::physics::contact
