// Body meshes for drawing, read through assimp with their materials' diffuse colours (OBJ + MTL,
// glTF, ...); faces are flat-shaded (one normal per triangle), node transforms baked in, the file's
// scale and up axis applied as the physics applies them, then the visual's pose in the body frame.
#pragma once

#include <array>
#include <stdexcept>
#include <string>

#include "dsl/desc_contact.h"
#include "hud/scene/scene_types.h"

namespace hudsim::scene {

// A mesh that cannot be read: what() is "<file>: <reason>".
class SceneMeshError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct MeshPlacement {
  std::array<double, 3> scale{1.0, 1.0, 1.0};  // file units -> m, per file axis
  dsl::MeshUpAxis up_axis = dsl::MeshUpAxis::kZ;
  std::array<double, 3> p_BV{0.0, 0.0, 0.0};    // mesh origin in the body frame, m
  std::array<double, 4> q_BV{1.0, 0.0, 0.0, 0.0};
  std::array<float, 3> fallback_rgb{0.6f, 0.6f, 0.6f};  // for faces whose material has no colour
};

// Loads `file` for body `body`; throws SceneMeshError (missing, unreadable, no triangles).
SceneMesh load_scene_mesh(const std::string& file, int body, const MeshPlacement& placement);

}  // namespace hudsim::scene
