// Typed description of tasks, conditions, breakdowns, goal, limits.
// Plain data in SI units, filled by the scenario schema loader in dsl/.
#pragma once

#include <string>
#include <vector>

namespace hudsim::dsl {

struct ScenarioDesc {
  bool empty() const { return true; }
};

}  // namespace hudsim::dsl
