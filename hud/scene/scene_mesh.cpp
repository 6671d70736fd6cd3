#include "hud/scene/scene_mesh.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>

namespace hudsim::scene {

namespace {

Eigen::Matrix3d up_to_z(dsl::MeshUpAxis up) {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  if (up == dsl::MeshUpAxis::kY) R << 1, 0, 0, 0, 0, -1, 0, 1, 0;  // file y -> world z, file z -> world -y
  if (up == dsl::MeshUpAxis::kX) R << 0, 0, -1, 0, 1, 0, 1, 0, 0;  // file x -> world z
  return R;
}

// The material's diffuse colour, or nullopt when it has none (assimp's default material is grey 0.6).
bool diffuse_of(const aiMaterial* m, std::array<float, 3>& rgb) {
  if (!m) return false;
  aiString name;
  if (m->Get(AI_MATKEY_NAME, name) == AI_SUCCESS && std::string(name.C_Str()) == AI_DEFAULT_MATERIAL_NAME) return false;
  aiColor3D c;
  if (m->Get(AI_MATKEY_COLOR_DIFFUSE, c) != AI_SUCCESS) return false;
  rgb = {c.r, c.g, c.b};
  return true;
}

void append_node(const aiScene* s, const aiNode* node, const aiMatrix4x4& parent, const Eigen::Matrix3d& R,
                 const Eigen::Vector3d& scale, const Eigen::Vector3d& p, const std::array<float, 3>& fallback,
                 std::vector<float>& out) {
  const aiMatrix4x4 T = parent * node->mTransformation;
  for (unsigned k = 0; k < node->mNumMeshes; ++k) {
    const aiMesh* mesh = s->mMeshes[node->mMeshes[k]];
    std::array<float, 3> rgb = fallback;
    if (mesh->mMaterialIndex < s->mNumMaterials) diffuse_of(s->mMaterials[mesh->mMaterialIndex], rgb);
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;
      Eigen::Vector3d v[3];
      for (int i = 0; i < 3; ++i) {
        const aiVector3D a = T * mesh->mVertices[face.mIndices[i]];
        v[i] = R * Eigen::Vector3d(a.x * scale.x(), a.y * scale.y(), a.z * scale.z()) + p;
      }
      Eigen::Vector3d n = (v[1] - v[0]).cross(v[2] - v[0]);
      if (!(n.norm() > 1e-12)) continue;  // degenerate
      n.normalize();
      for (const auto& x : v) {
        out.insert(out.end(), {float(x.x()), float(x.y()), float(x.z()), float(n.x()), float(n.y()), float(n.z()),
                               rgb[0], rgb[1], rgb[2]});
      }
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) append_node(s, node->mChildren[c], T, R, scale, p, fallback, out);
}

}  // namespace

SceneMesh load_scene_mesh(const std::string& file, int body, const MeshPlacement& pl) {
  if (!std::filesystem::exists(file)) throw SceneMeshError(file + ": no such file");
  Assimp::Importer importer;
  const aiScene* s = importer.ReadFile(file, aiProcess_Triangulate | aiProcess_SortByPType);
  if (!s || !s->mRootNode) throw SceneMeshError(file + ": cannot read (" + importer.GetErrorString() + ")");
  // The file's axes are scaled, then its up axis turned to z, then the visual's pose in the body.
  const Eigen::Matrix3d R_BV =
      Eigen::Quaterniond(pl.q_BV[0], pl.q_BV[1], pl.q_BV[2], pl.q_BV[3]).normalized().toRotationMatrix();
  const Eigen::Matrix3d R = R_BV * up_to_z(pl.up_axis);
  SceneMesh m;
  m.name = file;
  m.body = body;
  append_node(s, s->mRootNode, aiMatrix4x4(), R, Eigen::Vector3d(pl.scale[0], pl.scale[1], pl.scale[2]),
              Eigen::Vector3d(pl.p_BV[0], pl.p_BV[1], pl.p_BV[2]), pl.fallback_rgb, m.vertices);
  if (m.vertices.empty()) throw SceneMeshError(file + ": no triangles");
  return m;
}

}  // namespace hudsim::scene
