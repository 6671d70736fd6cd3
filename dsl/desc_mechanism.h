// Typed description of bodies, joints (incl. cut joints), springs, torques, gravity, integrator, loop closure, step.
// Plain data in SI units, filled by the mechanism schema loader in dsl/.
#pragma once

#include <string>
#include <vector>

namespace hudsim::dsl {

struct MechanismDesc {
  bool empty() const { return true; }
};

}  // namespace hudsim::dsl
