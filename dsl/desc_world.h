// Typed description of a world file (`hudsim 1 world`): terrain, static geometry, sand field.
// Plain data in SI units, filled by the world schema loader in dsl/.
#pragma once

#include <string>
#include <vector>

namespace hudsim::dsl {

struct WorldDesc {
  std::string name;
  std::string source_file;
};

}  // namespace hudsim::dsl
