// Box fits: PCA of the area-weighted surface covariance and the minimal-volume search.
#include "physics/contact/contact_obb.h"

#include "physics/contact/contact_test_util.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace hudsim::physics::contact {
namespace {

using testing::box_mesh;
using testing::random_rotation;
using testing::same_axes;

TEST(ContactObb, PcaRecoversARotatedBoxWhateverItsTessellation) {
  std::mt19937_64 rng(5);
  int vertex_pca_off = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const Obb truth{Vec3(0.3, -1.2, 2.0), random_rotation(rng), Vec3(1.0, 0.6, 0.3)};
    // Uneven 7 x 7 grids per face: the vertex covariance is biased, the surface covariance is not.
    const auto mesh = box_mesh(truth, 7, 100 + trial);
    const Obb fit = fit_obb(mesh.v, mesh.t, ObbFit::kPca);
    EXPECT_TRUE(same_axes(fit.R, truth.R, 1e-9)) << "trial " << trial;
    EXPECT_NEAR(fit.volume(), truth.volume(), 1e-9 * truth.volume());
    EXPECT_NEAR((fit.p - truth.p).norm(), 0.0, 1e-12);
    EXPECT_GT(fit.R.determinant(), 0.0);
    // The same vertices without triangles (vertex covariance) miss the axes: the test has teeth.
    vertex_pca_off += !same_axes(fit_obb(mesh.v, {}, ObbFit::kPca).R, truth.R, 1e-4);
  }
  EXPECT_GE(vertex_pca_off, 15);
}

TEST(ContactObb, MinVolumeRecoversACubeWherePcaIsUndetermined) {
  std::mt19937_64 rng(9);
  for (int trial = 0; trial < 10; ++trial) {
    const Obb truth{Vec3(1, 2, 3), random_rotation(rng), Vec3::Constant(0.4)};
    const auto mesh = box_mesh(truth, 3, trial);
    const Obb fit = fit_obb(mesh.v, mesh.t, ObbFit::kMinVolume);
    EXPECT_NEAR(fit.volume(), truth.volume(), 1e-9 * truth.volume()) << "trial " << trial;
    EXPECT_TRUE(same_axes(fit.R, truth.R, 1e-9));
  }
}

// A right triangle with legs 2 and 1 extruded by 0.5: the minimal box is 2 x 1 x 0.5 (volume 1,
// legs flush); the principal axes of the triangle are along no edge, so PCA's box is larger.
TEST(ContactObb, MinVolumeBeatsPcaOnATriangularPrism) {
  std::mt19937_64 rng(3);
  const Mat3 R = random_rotation(rng);
  const Vec3 p(0.5, -0.5, 1.0);
  std::vector<Vec3> v;
  for (double z : {0.0, 0.5})
    for (const Vec3& q : {Vec3(0, 0, z), Vec3(2, 0, z), Vec3(0, 1, z)}) v.push_back(p + R * q);
  const std::vector<std::array<int, 3>> t{{0, 2, 1}, {3, 4, 5}, {0, 1, 4}, {0, 4, 3}, {1, 2, 5}, {1, 5, 4}, {2, 0, 3}, {2, 3, 5}};
  const Obb pca = fit_obb(v, t, ObbFit::kPca);
  const Obb best = fit_obb(v, t, ObbFit::kMinVolume);
  EXPECT_NEAR(best.volume(), 1.0, 1e-9);
  EXPECT_GT(pca.volume(), 1.05);  // PCA is measurably worse here
  for (const Vec3& q : v) {       // both bound every vertex
    EXPECT_TRUE(best.contains(q, 1e-12));
    EXPECT_TRUE(pca.contains(q, 1e-12));
  }
}

TEST(ContactObb, PointCloudWithoutTrianglesUsesVertexCovariance) {
  std::mt19937_64 rng(4);
  const Obb truth{Vec3(0, 0, 0), random_rotation(rng), Vec3(0.9, 0.5, 0.2)};
  std::vector<Vec3> v;
  for (int k = 0; k < 8; ++k) v.push_back(truth.corner(k));  // symmetric: covariance is diagonal in the box axes
  const Obb fit = fit_obb(v, {}, ObbFit::kPca);
  EXPECT_TRUE(same_axes(fit.R, truth.R, 1e-9));
  EXPECT_NEAR(fit.volume(), truth.volume(), 1e-9);
}

TEST(ContactObb, BadInputIsRejected) {
  EXPECT_THROW(fit_obb({}, {}, ObbFit::kPca), std::invalid_argument);
  const std::vector<Vec3> nan{Vec3(0, 0, std::nan(""))};
  EXPECT_THROW(fit_obb(nan, {}, ObbFit::kPca), std::invalid_argument);
  const std::vector<Vec3> one{Vec3::Zero()};
  const std::vector<std::array<int, 3>> bad{{0, 1, 2}};
  EXPECT_THROW(fit_obb(one, bad, ObbFit::kMinVolume), std::invalid_argument);
}

}  // namespace
}  // namespace hudsim::physics::contact
