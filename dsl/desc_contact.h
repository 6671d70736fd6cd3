// Typed description of collision boxes per body, meshes, materials, pair filters.
// Plain data in SI units, filled by the contact schema loader in dsl/.
#pragma once

#include <string>
#include <vector>

namespace hudsim::dsl {

struct ContactDesc {
  bool empty() const { return true; }
};

}  // namespace hudsim::dsl
