// What the scene draws, as plain data: the scene library knows no physics. tools/ fills these from
// the machine, the world and the sand field (tools/scene_view.h).
//   SceneDesc   once per run: meshes per body, the rigid ground, the sand field's grid, the marks
//   SceneFrame  per frame: body poses, the sand surface, the sand particles
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace hudsim::scene {

// A mesh drawn with one body, in that body's frame: a triangle soup, 9 floats a vertex
// (position m, unit normal, linear RGB colour).
struct SceneMesh {
  std::string name;            // for messages (the mesh file)
  int body = -1;               // index into SceneFrame::poses
  std::vector<float> vertices;  // (3 ntriangle x 9)
  std::size_t vertex_count() const { return vertices.size() / 9; }
};

// Heights on a regular grid: node (i, j) at (x0 + i dx, y0 + j dx), stored row by row (j nx + i).
struct HeightGrid {
  int nx = 0, ny = 0;
  double x0 = 0.0, y0 = 0.0, dx = 1.0;
  std::vector<float> height;  // m, (nx ny)
  bool empty() const { return nx < 2 || ny < 2; }
};

// A rectangle painted on the ground (by the ground's shader, so it can never z-fight).
struct GroundMark {
  enum class Kind { kZone, kPile } kind = Kind::kZone;
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // m, world
};

struct SceneDesc {
  std::vector<SceneMesh> meshes;
  HeightGrid ground;     // the rigid terrain, coarse (drawn under the sand field)
  HeightGrid sand_base;  // the sand field's rigid ground at its cell centres (empty: no sand field)
  std::vector<GroundMark> marks;
  double particle_radius = 0.06;  // m
  int particle_cap = 4000;
  int sand_stride = 2;   // level of detail: every n-th sand cell is a vertex of the drawn surface
  int cabin_body = -1;   // the body the cabin camera rides on (index into poses)
  int chassis_body = -1; // the body the chase and top cameras follow, and the path traces
  std::array<double, 3> eye_in_cabin{-0.1, 0.0, 1.3};  // driver's eye in the cabin body's frame, m
  std::array<double, 4> map_area{-5.0, -10.0, 20.0, 15.0};  // the top camera's map: world x0, y0, x1, y1, m
};

// A body's pose: position and unit quaternion (w, x, y, z), world frame.
struct BodyPose {
  double p[3] = {0, 0, 0};
  double q[4] = {1, 0, 0, 0};
};

struct SceneFrame {
  std::span<const BodyPose> poses;      // (nbody)
  std::span<const float> sand_height;   // (nx ny of sand_base) surface heights; empty: the base
  std::span<const float> particles;     // (n x 3) centres of the sand particles, world
  double time = 0.0;                    // s
};

}  // namespace hudsim::scene
