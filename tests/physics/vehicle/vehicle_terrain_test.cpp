// Rigid terrain: analytic shapes vs their closed forms, normals vs finite differences of the
// height, PNG height maps (written here with OpenCV) and friction regions.
#include "physics/physics_build_error.h"
#include "physics/vehicle/vehicle_terrain.h"
#include "physics/vehicle/vehicle_trig.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

namespace hudsim::physics::vehicle {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The terrain's own sin and cos agree with libm's to a few ulp over the arguments ground
// coordinates give (|x| up to 2,000 rad), at quadrant boundaries, and beyond (where libm is used).
TEST(TerrainTrig, SinAndCosAgreeWithLibm) {
  double worst = 0.0;
  for (int i = -200000; i <= 200000; ++i) {
    volatile double xv = i * 0.01 + 1e-3 * std::sin(i);  // not on a regular lattice of pi; volatile: one
    const double x = xv;                                  // rounding of x for both (no contraction)
    double s, c;
    sincos_terrain(x, s, c);
    worst = std::max({worst, std::abs(s - std::sin(x)), std::abs(c - std::cos(x))});
  }
  for (int k = -1000; k <= 1000; ++k) {  // multiples of pi/4: the reduction's edges
    volatile double xv = k * kPi / 4;
    const double x = xv;
    double s, c;
    sincos_terrain(x, s, c);
    worst = std::max({worst, std::abs(s - std::sin(x)), std::abs(c - std::cos(x))});
  }
  std::printf("largest difference from libm: %.3g\n", worst);
  EXPECT_LT(worst, 1e-15);
  double s, c;
  sincos_terrain(3e7, s, c);
  EXPECT_EQ(s, std::sin(3e7));
  EXPECT_EQ(c, std::cos(3e7));
  sincos_terrain(std::nan(""), s, c);
  EXPECT_TRUE(std::isnan(s) && std::isnan(c));
}

// The normal must be the normalised (-dh/dx, -dh/dy, 1) of the height function.
void expect_normal_matches_height(const Terrain& t, double x, double y) {
  const double e = 1e-6;
  const double gx = (t.height(x + e, y) - t.height(x - e, y)) / (2 * e);
  const double gy = (t.height(x, y + e) - t.height(x, y - e)) / (2 * e);
  const Eigen::Vector3d n = t.normal(x, y);
  const Eigen::Vector3d expected = Eigen::Vector3d(-gx, -gy, 1.0).normalized();
  EXPECT_NEAR((n - expected).norm(), 0.0, 1e-6) << "at " << x << ", " << y;
  EXPECT_NEAR(n.norm(), 1.0, 1e-12);
}

TEST(Terrain, FlatAndSlope) {
  dsl::TerrainDesc d;
  d.height = 0.3;
  const auto flat = make_terrain(d);
  EXPECT_EQ(flat->height(12.0, -4.0), 0.3);
  EXPECT_EQ(flat->normal(1.0, 2.0), Eigen::Vector3d::UnitZ());
  d.kind = dsl::TerrainDesc::Kind::slope;
  d.slope_angle = 0.2;
  d.slope_heading = kPi / 2;  // ascending along +y
  const auto slope = make_terrain(d);
  EXPECT_NEAR(slope->height(5.0, 2.0), 0.3 + std::tan(0.2) * 2.0, 1e-12);
  EXPECT_NEAR(slope->normal(0, 0).y(), -std::sin(0.2), 1e-12);
  EXPECT_NEAR(slope->normal(0, 0).z(), std::cos(0.2), 1e-12);
  expect_normal_matches_height(*slope, 3.0, -1.0);
}

TEST(Terrain, BumpsAndUndulations) {
  dsl::TerrainDesc d;
  d.kind = dsl::TerrainDesc::Kind::bumps;
  d.bump_height = 0.1;
  d.bump_length = 0.5;
  d.bump_spacing = 5.0;
  d.bump_start = 2.0;
  const auto bumps = make_terrain(d);
  EXPECT_NEAR(bumps->height(2.25, 0.0), 0.1, 1e-12);  // crest of the first bump
  EXPECT_NEAR(bumps->height(7.25, 3.0), 0.1, 1e-12);  // the second, 5 m on
  EXPECT_EQ(bumps->height(1.0, 0.0), 0.0);
  EXPECT_EQ(bumps->height(4.0, 0.0), 0.0);
  expect_normal_matches_height(*bumps, 2.1, 0.0);
  expect_normal_matches_height(*bumps, 7.4, 0.0);
  d.kind = dsl::TerrainDesc::Kind::undulations;
  d.amplitude = 0.2;
  d.wavelength_x = 8.0;
  d.wavelength_y = 6.0;
  const auto wavy = make_terrain(d);
  EXPECT_NEAR(wavy->height(2.0, 1.5), 0.2, 1e-12);  // sin(pi/2) sin(pi/2)
  expect_normal_matches_height(*wavy, 1.3, 0.7);
  expect_normal_matches_height(*wavy, -3.1, 2.2);
}

TEST(Terrain, PngHeightMapIsBilinearBetweenPixels) {
  // 3 x 2 pixels, 16-bit: row 0 (the +y edge) = 0, 32768, 65535; row 1 = 65535 everywhere.
  cv::Mat img(2, 3, CV_16U);
  img.at<std::uint16_t>(0, 0) = 0;
  img.at<std::uint16_t>(0, 1) = 32768;
  img.at<std::uint16_t>(0, 2) = 65535;
  for (int i = 0; i < 3; ++i) img.at<std::uint16_t>(1, i) = 65535;
  const std::string file = std::string(HUDSIM_BUILD_DIR) + "/vehicle_terrain_test.png";
  ASSERT_TRUE(cv::imwrite(file, img));
  dsl::TerrainDesc d;
  d.kind = dsl::TerrainDesc::Kind::heightmap;
  d.heightmap_file = file;
  d.heightmap_range = 2.0;
  d.height = -1.0;
  d.size_x = 4.0;  // pixels at x = -2, 0, 2
  d.size_y = 2.0;  // rows at y = +1 (row 0) and -1 (row 1)
  const auto t = make_terrain(d);
  EXPECT_NEAR(t->height(-2.0, 1.0), -1.0, 1e-12);
  EXPECT_NEAR(t->height(2.0, 1.0), 1.0, 1e-12);
  EXPECT_NEAR(t->height(0.0, -1.0), 1.0, 1e-12);
  EXPECT_NEAR(t->height(-1.0, 1.0), -1.0 + 0.5 * 2.0 * 32768.0 / 65535.0, 1e-12);  // halfway along x
  EXPECT_NEAR(t->height(-2.0, 0.0), 0.0, 1e-12);                                     // halfway along y
  EXPECT_NEAR(t->height(-50.0, 50.0), -1.0, 1e-12);                                  // clamped outside
  expect_normal_matches_height(*t, -1.3, 0.4);
  std::filesystem::remove(file);
}

TEST(Terrain, MissingHeightMapIsAClearError) {
  dsl::TerrainDesc d;
  d.kind = dsl::TerrainDesc::Kind::heightmap;
  d.heightmap_file = "/nonexistent/yard.png";
  d.where = {"w.world", 3, 3};
  try {
    make_terrain(d);
    FAIL() << "no error";
  } catch (const BuildError& e) {
    // Located at the terrain's `heightmap` key (hudlint prints it there, E044).
    EXPECT_STREQ(e.what(), "w.world:3:3: terrain: cannot read the height map '/nonexistent/yard.png': missing, "
                           "unreadable or not an image");
    EXPECT_EQ(e.finding().key, "heightmap");
    EXPECT_EQ(e.finding().code, "E044");
  }
}

TEST(Terrain, FrictionRegionsLaterOnesWin) {
  dsl::TerrainDesc d;
  d.friction = 0.9;
  d.regions.push_back({"mud", 0, 10, 0, 10, 0.5, 3.0});
  d.regions.push_back({"ice", 5, 6, 5, 6, 0.1, 1.0});
  const auto t = make_terrain(d);
  EXPECT_EQ(t->material(-1, 0).friction, 0.9);
  EXPECT_EQ(t->material(1, 1).friction, 0.5);
  EXPECT_EQ(t->material(1, 1).rolling_resistance, 3.0);
  EXPECT_EQ(t->material(5.5, 5.5).friction, 0.1);
}

}  // namespace
}  // namespace hudsim::physics::vehicle
