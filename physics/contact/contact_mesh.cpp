#include "physics/contact/contact_mesh.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <system_error>

#include "hud/image/lazy_module.h"
#include "physics/contact/contact_mesh_api.h"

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

namespace {

const MeshApi& mesh_api() {
  static const image::LazyModule module(HUDSIM_MESH_MODULE_NAME, HUDSIM_MESH_MODULE);
  using ApiFn = const MeshApi* (*)();
  static const MeshApi* const table = reinterpret_cast<ApiFn>(module.symbol("hudsim_mesh_api"))();
  return *table;
}

}  // namespace

std::vector<std::string> supported_mesh_extensions() {
  std::string list;  // "*.3ds;*.obj;..."
  mesh_api().extensions(&list);
  std::vector<std::string> out;
  std::stringstream ss(list);
  for (std::string item; std::getline(ss, item, ';');) {
    if (item.rfind("*", 0) == 0) item.erase(0, 1);
    for (char& c : item) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

Mesh load_mesh(const std::filesystem::path& file, const MeshImport& import) {
  const std::string name = file.string();
  for (double s : import.scale)
    if (!(std::isfinite(s) && s > 0.0)) throw MeshError(name, "scale must be finite and positive");
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw MeshError(name, "no such file");
  if (std::filesystem::is_directory(file, ec)) throw MeshError(name, "is a directory, not a mesh file");
  if (!std::ifstream(file, std::ios::binary).good()) throw MeshError(name, "cannot be opened for reading");
  if (std::filesystem::file_size(file, ec) == 0) throw MeshError(name, "file is empty");

  std::string ext = file.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const MeshApi& api = mesh_api();
  if (ext.empty() || !api.supported(ext.c_str()))
    throw MeshError(name, "unknown mesh format '" + ext + "' (assimp reads: .obj .gltf .glb .stl .ply .off .fbx .dae .3ds ...)");
  std::vector<double> xyz;
  Mesh mesh;
  mesh.source = name;
  if (std::string reason; !api.read(name.c_str(), &xyz, &mesh.triangles, &reason)) throw MeshError(name, reason);
  mesh.vertices.reserve(xyz.size() / 3);
  for (std::size_t i = 0; i + 2 < xyz.size(); i += 3) mesh.vertices.emplace_back(xyz[i], xyz[i + 1], xyz[i + 2]);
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
