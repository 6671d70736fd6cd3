// Triangle meshes read through assimp (OBJ, glTF/GLB, STL, PLY, OFF, FBX, DAE, 3DS and whatever
// else the installed assimp reads), for body visuals and for fitting collision boxes.
// All meshes of a file are merged, node transforms baked in, faces triangulated; then the file's
// scale is applied per file axis and the file's up axis is turned to the world's Z.
#pragma once

#include "dsl/desc_contact.h"

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace hudsim::physics::contact {

struct Mesh {
  std::string source;                       // file it came from
  std::vector<Eigen::Vector3d> vertices;    // m, world/body axes (Z up)
  std::vector<std::array<int, 3>> triangles;
};

// Error of a mesh file: what() is "<file>: <reason>".
class MeshError : public std::runtime_error {
 public:
  MeshError(std::string file, std::string reason);
  const std::string& file() const { return file_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_, reason_;
};

struct MeshImport {
  std::array<double, 3> scale{1.0, 1.0, 1.0};
  dsl::MeshUpAxis up_axis = dsl::MeshUpAxis::kZ;
};

// Loads a mesh; throws MeshError naming the file and the reason (missing, unreadable, unknown
// format, corrupt, no triangles, non-finite vertex, bad scale).
Mesh load_mesh(const std::filesystem::path& file, const MeshImport& import = {});

// The rotation that turns a file's up axis to +Z (a proper rotation, det = +1).
Eigen::Matrix3d up_axis_to_z(dsl::MeshUpAxis up);

// File extensions (lower case, with the dot) the installed assimp reads.
std::vector<std::string> supported_mesh_extensions();

}  // namespace hudsim::physics::contact
