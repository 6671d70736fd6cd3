#include "physics/contact/contact_mesh.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <system_error>

namespace hudsim::physics::contact {

MeshError::MeshError(std::string file, std::string reason)
    : std::runtime_error(file + ": " + reason), file_(std::move(file)), reason_(std::move(reason)) {}

Eigen::Matrix3d up_axis_to_z(dsl::MeshUpAxis up) {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  switch (up) {
    case dsl::MeshUpAxis::kZ: break;
    case dsl::MeshUpAxis::kY: R << 1, 0, 0, 0, 0, -1, 0, 1, 0; break;   // +90 deg about X: y -> z
    case dsl::MeshUpAxis::kX: R << 0, 0, -1, 0, 1, 0, 1, 0, 0; break;   // -90 deg about Y: x -> z
  }
  return R;
}

std::vector<std::string> supported_mesh_extensions() {
  Assimp::Importer importer;
  std::string list;  // "*.3ds;*.obj;..."
  importer.GetExtensionList(list);
  std::vector<std::string> out;
  std::stringstream ss(list);
  for (std::string item; std::getline(ss, item, ';');) {
    if (item.rfind("*", 0) == 0) item.erase(0, 1);
    for (char& c : item) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

namespace {

void append_node(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent, Mesh& out) {
  const aiMatrix4x4 T = parent * node->mTransformation;
  for (unsigned m = 0; m < node->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[m]];
    const int base = static_cast<int>(out.vertices.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D p = T * mesh->mVertices[v];
      out.vertices.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no surface
      out.triangles.push_back({base + static_cast<int>(face.mIndices[0]), base + static_cast<int>(face.mIndices[1]),
                               base + static_cast<int>(face.mIndices[2])});
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) append_node(scene, node->mChildren[c], T, out);
}

}  // namespace

Mesh load_mesh(const std::filesystem::path& file, const MeshImport& import) {
  const std::string name = file.string();
  for (double s : import.scale)
    if (!(std::isfinite(s) && s > 0.0)) throw MeshError(name, "scale must be finite and positive");
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw MeshError(name, "no such file");
  if (std::filesystem::is_directory(file, ec)) throw MeshError(name, "is a directory, not a mesh file");
  if (!std::ifstream(file, std::ios::binary).good()) throw MeshError(name, "cannot be opened for reading");
  if (std::filesystem::file_size(file, ec) == 0) throw MeshError(name, "file is empty");

  Assimp::Importer importer;
  std::string ext = file.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext.empty() || !importer.IsExtensionSupported(ext))
    throw MeshError(name, "unknown mesh format '" + ext + "' (assimp reads: .obj .gltf .glb .stl .ply .off .fbx .dae .3ds ...)");
  // Keep lines and points out; triangulate polygons; validate the data structure.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = importer.ReadFile(
      name, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType | aiProcess_ValidateDataStructure);
  if (scene == nullptr) {
    std::string reason = importer.GetErrorString();
    if (reason.empty()) reason = "assimp could not read it";
    if (reason.find("No meshes remaining") != std::string::npos) throw MeshError(name, "contains no triangles (only points or lines)");
    throw MeshError(name, "corrupt or unreadable mesh: " + reason);
  }
  if ((scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0 || scene->mRootNode == nullptr)
    throw MeshError(name, "corrupt or incomplete mesh (assimp flagged the scene incomplete)");

  Mesh mesh;
  mesh.source = name;
  append_node(scene, scene->mRootNode, aiMatrix4x4(), mesh);
  if (mesh.triangles.empty()) throw MeshError(name, "contains no triangles");

  const Eigen::Matrix3d R = up_axis_to_z(import.up_axis);
  const Eigen::Vector3d s(import.scale[0], import.scale[1], import.scale[2]);
  for (auto& v : mesh.vertices) {
    if (!v.allFinite()) throw MeshError(name, "a vertex coordinate is not finite");
    v = R * v.cwiseProduct(s).eval();
  }
  return mesh;
}

}  // namespace hudsim::physics::contact
