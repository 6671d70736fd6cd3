// Typed description of volumes, pumps, valves, cylinders and their ports.
// Plain data in SI units, filled by the hydraulics schema loader in dsl/.
#pragma once

#include <string>
#include <vector>

namespace hudsim::dsl {

struct HydraulicsDesc {
  bool empty() const { return true; }
};

}  // namespace hudsim::dsl
