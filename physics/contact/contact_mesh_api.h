// assimp's importers as the table the module hudsim_assimp exports (contact_mesh_module.cpp):
// assimp is loaded when the first mesh is read, not at every program's start
// (hud/image/lazy_module.h says why).
#pragma once

#include <array>
#include <string>
#include <vector>

namespace hudsim::physics::contact {

struct MeshApi {
  // Every mesh of the file merged, node transforms baked in, faces triangulated: x, y, z per vertex
  // and three vertex indices per triangle (points and lines dropped). False with `reason` set
  // when assimp cannot read it (corrupt, incomplete, no triangles).
  bool (*read)(const char* path, std::vector<double>* xyz, std::vector<std::array<int, 3>>* triangles,
               std::string* reason);
  bool (*supported)(const char* extension);  // lower case, with the dot
  void (*extensions)(std::string* list);     // "*.3ds;*.obj;..."
};

}  // namespace hudsim::physics::contact

extern "C" const hudsim::physics::contact::MeshApi* hudsim_mesh_api();
