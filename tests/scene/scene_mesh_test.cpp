#include "hud/scene/scene_mesh.h"

#include <gtest/gtest.h>

namespace hudsim::scene {
namespace {

// The shipped tractor's bucket: its material's orange from materials.mtl, flat normals of unit length.
TEST(SceneMesh, ReadsTheMaterialsColours) {
  const SceneMesh m = load_scene_mesh(HUDSIM_CONTENT_DIR "/meshes/tractor/bucket.obj", 7, {});
  EXPECT_EQ(m.body, 7);
  ASSERT_EQ(m.vertex_count(), 48u * 3u);
  EXPECT_NEAR(m.vertices[6], 0.85f, 1e-3f);
  EXPECT_NEAR(m.vertices[7], 0.33f, 1e-3f);
  EXPECT_NEAR(m.vertices[8], 0.10f, 1e-3f);
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    const float* n = &m.vertices[9 * v + 3];
    EXPECT_NEAR(n[0] * n[0] + n[1] * n[1] + n[2] * n[2], 1.0f, 1e-5f);
  }
}

// Two materials in one file: the frame's bonnet and its tyres.
TEST(SceneMesh, KeepsEachFacesMaterial) {
  const SceneMesh m = load_scene_mesh(HUDSIM_CONTENT_DIR "/meshes/tractor/frame.obj", 0, {});
  int green = 0, black = 0;
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    const float g = m.vertices[9 * v + 7];
    green += g > 0.4f;
    black += g < 0.1f;
  }
  EXPECT_GT(green, 0);
  EXPECT_GT(black, 0);
}

TEST(SceneMesh, PlacesTheMeshInTheBody) {
  MeshPlacement pl;
  pl.p_BV = {1.0, 2.0, 3.0};
  pl.scale = {2.0, 2.0, 2.0};
  const SceneMesh a = load_scene_mesh(HUDSIM_CONTENT_DIR "/meshes/tractor/bucket.obj", 0, {});
  const SceneMesh b = load_scene_mesh(HUDSIM_CONTENT_DIR "/meshes/tractor/bucket.obj", 0, pl);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(b.vertices[k], 2.0f * a.vertices[k] + float(k + 1), 1e-5f);
}

TEST(SceneMesh, MissingFileIsAClearError) {
  try {
    load_scene_mesh("/no/such/mesh.obj", 0, {});
    FAIL() << "no error";
  } catch (const SceneMeshError& e) {
    EXPECT_STREQ(e.what(), "/no/such/mesh.obj: no such file");
  }
}

}  // namespace
}  // namespace hudsim::scene
