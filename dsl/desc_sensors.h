// Typed description of a machine's sensor catalogue: the signals it publishes, each with its unit,
// declared range and a one-line doc. The HUD and the scenario bind to these names; hudlint checks
// gauges and conditions against them. Plain data in SI units, filled by dsl/schema_sensors.cpp.
#pragma once

#include <string>
#include <vector>

#include "dsl/dsl_units.h"

namespace hudsim::dsl {

struct SensorDesc {
  std::string name;          // "engine.speed"
  std::string unit;          // display unit as written ("rpm", "km/h", "%"); empty: dimensionless
  double unit_factor = 1.0;  // SI value = factor * display value
  Dim dim;                   // dimension of the SI value
  double lo = 0.0, hi = 0.0; // declared range, SI
  std::string doc;
  bool discrete = false;     // takes whole values only (gear)
  // Source position for diagnostics (filled by the loader).
  std::string file;
  int line = 0, column = 0;
};

struct SensorCatalogue {
  std::vector<SensorDesc> sensors;
  const SensorDesc* find(const std::string& name) const {
    for (const auto& s : sensors)
      if (s.name == name) return &s;
    return nullptr;
  }
};

}  // namespace hudsim::dsl
