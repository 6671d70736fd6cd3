// Typed description of engine, fuel, clutch, gearbox, differential, brakes, tires.
// Plain data in SI units, filled by the vehicle schema loader in dsl/.
#pragma once

#include <string>
#include <vector>

namespace hudsim::dsl {

struct VehicleDesc {
  bool empty() const { return true; }
};

}  // namespace hudsim::dsl
