#include "hud/scene/scene_mesh_winding.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <map>
#include <numeric>
#include <unordered_map>
#include <utility>
#include <vector>

namespace hudsim::scene {

namespace {

constexpr std::size_t kFloats = 9;  // position, normal, colour

struct Key {
  std::uint32_t x, y, z;
  bool operator==(const Key& o) const { return x == o.x && y == o.y && z == o.z; }
};
struct KeyHash {
  std::size_t operator()(const Key& k) const {
    return (std::size_t(k.x) * 73856093u) ^ (std::size_t(k.y) * 19349663u) ^ (std::size_t(k.z) * 83492791u);
  }
};

Key key_of(const float* p) {
  Key k{};
  std::memcpy(&k.x, p, 4), std::memcpy(&k.y, p + 1, 4), std::memcpy(&k.z, p + 2, 4);
  return k;
}

int find(std::vector<int>& parent, int i) {
  while (parent[static_cast<std::size_t>(i)] != i) i = parent[static_cast<std::size_t>(i)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
  return i;
}

}  // namespace

bool orient_closed_parts(SceneMesh& mesh) {
  const std::size_t nt = mesh.vertex_count() / 3;
  if (nt == 0) return false;
  std::unordered_map<Key, int, KeyHash> ids;
  std::vector<int> corner(3 * nt);
  for (std::size_t v = 0; v < 3 * nt; ++v)
    corner[v] = ids.emplace(key_of(&mesh.vertices[v * kFloats]), static_cast<int>(ids.size())).first->second;
  // Every directed edge once, its reverse once (closed, consistently wound); the triangles it joins.
  std::map<std::pair<int, int>, int> edge;
  for (std::size_t t = 0; t < nt; ++t)
    for (int e = 0; e < 3; ++e) {
      const int a = corner[3 * t + e], b = corner[3 * t + (e + 1) % 3];
      if (a == b || !edge.emplace(std::make_pair(a, b), static_cast<int>(t)).second) return false;
    }
  std::vector<int> parent(nt);
  std::iota(parent.begin(), parent.end(), 0);
  for (const auto& [ab, t] : edge) {
    const auto rev = edge.find({ab.second, ab.first});
    if (rev == edge.end()) return false;
    parent[static_cast<std::size_t>(find(parent, t))] = find(parent, rev->second);
  }
  // Signed volume per part (the divergence theorem over its faces).
  std::vector<double> volume(nt, 0.0);
  for (std::size_t t = 0; t < nt; ++t) {
    const float* p = &mesh.vertices[3 * t * kFloats];
    const Eigen::Vector3d a(p[0], p[1], p[2]), b(p[kFloats], p[kFloats + 1], p[kFloats + 2]),
        c(p[2 * kFloats], p[2 * kFloats + 1], p[2 * kFloats + 2]);
    volume[static_cast<std::size_t>(find(parent, static_cast<int>(t)))] += a.dot(b.cross(c)) / 6.0;
  }
  for (std::size_t t = 0; t < nt; ++t)
    if (volume[static_cast<std::size_t>(find(parent, static_cast<int>(t)))] < 0.0) {
      float* p = &mesh.vertices[3 * t * kFloats];
      std::swap_ranges(p + kFloats, p + 2 * kFloats, p + 2 * kFloats);  // corners 1 and 2
    }
  return true;
}

}  // namespace hudsim::scene
