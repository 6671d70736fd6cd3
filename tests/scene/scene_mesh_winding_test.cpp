// Back-face culling's precondition (hud/scene/scene_mesh_winding.h): closed parts wound
// counter-clockwise from outside, inside-out parts rewound, open meshes left two-sided.
#include "hud/scene/scene_mesh_winding.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>

#include "hud/scene/scene_mesh.h"

namespace hudsim::scene {
namespace {

// A unit cube's 12 triangles, counter-clockwise from outside (or clockwise: inside_out).
SceneMesh cube(bool inside_out) {
  const float p[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const int f[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {3, 0, 4, 7}};
  SceneMesh m;
  for (const auto& q : f)
    for (int i : {0, 1, 2, 0, 2, 3}) {
      const float* v = p[q[inside_out ? (4 - i) % 4 : i]];
      m.vertices.insert(m.vertices.end(), {v[0], v[1], v[2], 0, 0, 1, 0.5f, 0.5f, 0.5f});
    }
  return m;
}

double signed_volume(const SceneMesh& m) {
  double v = 0;
  for (std::size_t t = 0; t < m.vertex_count() / 3; ++t) {
    const float* a = &m.vertices[27 * t];
    const Eigen::Vector3d p(a[0], a[1], a[2]), q(a[9], a[10], a[11]), r(a[18], a[19], a[20]);
    v += p.dot(q.cross(r)) / 6.0;
  }
  return v;
}

TEST(SceneMeshWinding, KeepsAnOutwardCubeAndRewindsAnInsideOutOne) {
  SceneMesh out = cube(false), in = cube(true);
  EXPECT_NEAR(signed_volume(in), -1.0, 1e-9);
  EXPECT_TRUE(orient_closed_parts(out));
  EXPECT_TRUE(orient_closed_parts(in));
  EXPECT_NEAR(signed_volume(out), 1.0, 1e-9);
  EXPECT_NEAR(signed_volume(in), 1.0, 1e-9);
  EXPECT_EQ(out.vertices, cube(false).vertices);
}

TEST(SceneMeshWinding, LeavesAnOpenMeshTwoSided) {
  SceneMesh m = cube(true);
  m.vertices.resize(m.vertices.size() - 2 * 27);  // one face missing
  const SceneMesh before = m;
  EXPECT_FALSE(orient_closed_parts(m));
  EXPECT_EQ(m.vertices, before.vertices);
}

// Every shipped machine mesh is closed (tools/make_machine_meshes.py builds boxes, bars and
// cylinders), so the scene culls the back faces of all of them.
TEST(SceneMeshWinding, TheShippedMeshesAreClosed) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(HUDSIM_CONTENT_DIR "/meshes/tractor")) {
    if (e.path().extension() != ".obj") continue;
    SceneMesh m = load_scene_mesh(e.path().string(), 0, {});
    EXPECT_TRUE(orient_closed_parts(m)) << e.path();
    EXPECT_GT(signed_volume(m), 0.0) << e.path();
    ++n;
  }
  EXPECT_EQ(n, 13);
}

}  // namespace
}  // namespace hudsim::scene
