// One headless GL context for every scene test of the program (made on first use). Tests fail, not
// skip, when none can be made: CI has Mesa (tools/setup.sh installs it).
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "hud/scene/scene.h"

namespace hudsim::scene::testing {

inline GlContext* test_context() {
  static std::string why;
  static std::unique_ptr<GlContext> context = GlContext::create_headless(why);
  if (!context) ADD_FAILURE() << "no headless GL context: " << why;
  return context.get();
}

// A small yard: flat ground, a sand field with a cone pile, a dump zone, a two-box "machine".
inline SceneDesc small_yard() {
  SceneDesc d;
  d.ground.nx = d.ground.ny = 41;
  d.ground.x0 = d.ground.y0 = -20.0;
  d.ground.dx = 1.0;
  d.ground.height.assign(41 * 41, 0.0f);
  d.sand_base.nx = 160, d.sand_base.ny = 120;
  d.sand_base.x0 = 2.0, d.sand_base.y0 = -3.0, d.sand_base.dx = 0.05;
  d.sand_base.height.assign(160 * 120, 0.0f);
  d.marks.push_back({GroundMark::Kind::kZone, 3.0, 1.0, 5.0, 2.5});
  d.marks.push_back({GroundMark::Kind::kPile, 6.0, -2.5, 9.0, 0.5});
  auto box = [](SceneMesh& m, float x0, float y0, float z0, float x1, float y1, float z1, float r, float g, float b) {
    const float p[8][3] = {{x0, y0, z0}, {x1, y0, z0}, {x1, y1, z0}, {x0, y1, z0},
                           {x0, y0, z1}, {x1, y0, z1}, {x1, y1, z1}, {x0, y1, z1}};
    const int f[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {3, 0, 4, 7}};
    const float n[6][3] = {{0, 0, -1}, {0, 0, 1}, {0, -1, 0}, {0, 1, 0}, {1, 0, 0}, {-1, 0, 0}};
    for (int k = 0; k < 6; ++k)
      for (int i : {0, 1, 2, 0, 2, 3}) {
        const float* v = p[f[k][i]];
        m.vertices.insert(m.vertices.end(), {v[0], v[1], v[2], n[k][0], n[k][1], n[k][2], r, g, b});
      }
  };
  SceneMesh body;
  body.name = "body";
  body.body = 0;
  box(body, -1.0f, -0.8f, 0.2f, 1.5f, 0.8f, 1.2f, 0.18f, 0.49f, 0.20f);
  SceneMesh bucket;
  bucket.name = "bucket";
  bucket.body = 1;
  box(bucket, 0.0f, -0.9f, 0.0f, 0.8f, 0.9f, 0.5f, 0.85f, 0.33f, 0.10f);
  d.meshes = {body, bucket};
  d.chassis_body = 0;
  d.cabin_body = 0;
  d.eye_in_cabin = {1.2, 0.0, 1.9};  // over the front of the body box, looking at the bucket and the pile
  d.map_area = {-3.0, -4.0, 10.0, 4.0};
  return d;
}

// The cone pile of small_yard() as surface heights (the base is 0).
inline std::vector<float> cone_surface(const SceneDesc& d, double cx, double cy, double r, double h) {
  std::vector<float> s(d.sand_base.height.size());
  for (int j = 0; j < d.sand_base.ny; ++j)
    for (int i = 0; i < d.sand_base.nx; ++i) {
      const double x = d.sand_base.x0 + i * d.sand_base.dx, y = d.sand_base.y0 + j * d.sand_base.dx;
      const double rho = std::hypot(x - cx, y - cy) / r;
      s[static_cast<std::size_t>(j) * d.sand_base.nx + i] = static_cast<float>(h * std::max(0.0, 1.0 - rho));
    }
  return s;
}

}  // namespace hudsim::scene::testing
