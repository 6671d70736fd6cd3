// assimp's importers as a module opened on first use (contact_mesh_api.h): the one file of the
// physics that calls assimp. Built as hudsim_assimp.so, not into the physics library.
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "physics/contact/contact_mesh_api.h"

namespace {

void append_node(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent, std::vector<double>& xyz,
                 std::vector<std::array<int, 3>>& triangles) {
  const aiMatrix4x4 T = parent * node->mTransformation;
  for (unsigned m = 0; m < node->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[m]];
    const int base = static_cast<int>(xyz.size() / 3);
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D p = T * mesh->mVertices[v];
      xyz.insert(xyz.end(), {p.x, p.y, p.z});
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no surface
      triangles.push_back({base + static_cast<int>(face.mIndices[0]), base + static_cast<int>(face.mIndices[1]),
                           base + static_cast<int>(face.mIndices[2])});
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) append_node(scene, node->mChildren[c], T, xyz, triangles);
}

bool read(const char* path, std::vector<double>* xyz, std::vector<std::array<int, 3>>* triangles, std::string* reason) {
  Assimp::Importer importer;
  // Keep lines and points out; triangulate polygons; validate the data structure.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType | aiProcess_ValidateDataStructure);
  if (scene == nullptr) {
    std::string why = importer.GetErrorString();
    if (why.empty()) why = "assimp could not read it";
    *reason = why.find("No meshes remaining") != std::string::npos ? "contains no triangles (only points or lines)"
                                                                   : "corrupt or unreadable mesh: " + why;
    return false;
  }
  if ((scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0 || scene->mRootNode == nullptr) {
    *reason = "corrupt or incomplete mesh (assimp flagged the scene incomplete)";
    return false;
  }
  append_node(scene, scene->mRootNode, aiMatrix4x4(), *xyz, *triangles);
  return true;
}

bool supported(const char* extension) { return Assimp::Importer().IsExtensionSupported(extension); }

void extensions(std::string* list) { Assimp::Importer().GetExtensionList(*list); }

const hudsim::physics::contact::MeshApi kApi{&read, &supported, &extensions};

}  // namespace

extern "C" __attribute__((visibility("default"))) const hudsim::physics::contact::MeshApi* hudsim_mesh_api() {
  return &kApi;
}
