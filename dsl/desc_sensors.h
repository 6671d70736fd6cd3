// Typed description of a machine's sensor catalogue: the signals it publishes, each with its unit,
// declared range and a one-line doc, and (optionally) what it measures and how the reading is
// processed. The HUD and the scenario bind to these names; hudlint checks gauges and conditions
// against them; physics/sensors/ turns the measurement and processing into readings. Plain data in
// SI units, filled by dsl/schema_sensors.cpp.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "dsl/dsl_units.h"

namespace hudsim::dsl {

// What a sensor measures (`measure <kind> { ... }`). kNone: the sensor is declared for the HUD and
// the scenarios but published by another system (the scenario's sand counter, the controls).
enum class MeasureKind {
  kNone,
  kSignal,         // an element signal, or the mean of products of element signals
  kInclinometer,   // roll or pitch from the specific force of an accelerometer on a body
  kAccelerometer,  // one component of the specific force f = a - g at a body point, body axes
  kDistance,       // from a point on one body to a point on another: one component or the length
  kAngle,          // encoder: a body's rotation about an axis relative to another body or the horizon
  kPosition,       // one world coordinate of a body point (GPS-like)
  kHeading,        // yaw of a body's x axis in the world's horizontal plane
  kJoint,          // a tree joint coordinate
  kConstant,       // a fixed value
  kPlaceholder,    // a fixed value standing in for a measurement that does not exist yet
};
const char* measure_kind_name(MeasureKind k);

enum class Component { kX, kY, kZ, kLength };
enum class Axes { kWorld, kBody };  // distance: components in world axes or in the first body's axes
enum class TiltAxis { kRoll, kPitch };

struct MeasureDesc {
  MeasureKind kind = MeasureKind::kNone;
  // kSignal: the value is the mean over i of sources[i] * times[i] (times empty: the mean of sources).
  std::vector<std::string> sources;
  std::vector<std::string> times;
  // Body kinds. Points are given in the author's body frame (origin as authored, not the centre of mass).
  std::string body;                          // the body carrying the sensor
  std::array<double, 3> at{0, 0, 0};         // point on `body`, m
  std::string to;                            // kDistance: the second body
  std::array<double, 3> to_at{0, 0, 0};      // kDistance: point on `to`, m
  Component component = Component::kLength;  // kDistance, kPosition, kAccelerometer
  Axes axes = Axes::kWorld;                  // kDistance
  TiltAxis tilt = TiltAxis::kRoll;           // kInclinometer
  // kAngle: rotation about `about` (body axes, unit) of the reference direction `direction`
  // (body axes, unit, perpendicular to `about`), relative to body `relative_to` ("ground" for the
  // world axes) or, when horizon is set, to the horizontal plane.
  std::array<double, 3> about{0, 1, 0};
  std::array<double, 3> direction{1, 0, 0};
  std::string relative_to;
  bool horizon = false;
  std::string joint;  // kJoint: the coordinate's name as in model-info ("lift", or "slider.1" with `coordinate = 1`)
  double value = 0.0;  // kConstant, kPlaceholder (SI)
  std::string reason;  // kPlaceholder: what the value waits for
};

// How the measured value becomes the reading, in this order: sample-and-hold at the rate -> + bias +
// Gaussian noise (per sample) -> first-order low-pass (every step) -> quantisation -> fixed delay. All SI.
struct ProcessingDesc {
  double rate = 0.0;     // Hz; 0: a new sample every step
  double noise = 0.0;    // standard deviation of the additive Gaussian noise
  double bias = 0.0;     // constant offset
  double quantum = 0.0;  // quantisation step; 0: none
  double filter = 0.0;   // low-pass time constant, s; 0: none
  double latency = 0.0;  // delay, s (rounded to whole steps at load)
  bool has_seed = false; // the sensor's own seed (otherwise the catalogue's seed and the sensor's name)
  std::uint64_t seed = 0;
};

struct SensorDesc {
  std::string name;          // "engine.speed"
  std::string unit;          // display unit as written ("rpm", "km/h", "%"); empty: dimensionless
  double unit_factor = 1.0;  // SI value = factor * display value + offset
  double unit_offset = 0.0;  // degC: 273.15
  Dim dim;                   // dimension of the SI value
  double lo = 0.0, hi = 0.0; // declared range, SI
  double nominal = 0.0;      // the value in ordinary operation, SI (default mid-range); hudsnap's preview starts there
  std::string doc;
  bool discrete = false;     // takes whole values only (gear)
  MeasureDesc measure;
  ProcessingDesc processing;
  // Source position for diagnostics (filled by the loader).
  std::string file;
  int line = 0, column = 0;
};

struct SensorCatalogue {
  std::uint64_t seed = 1;  // machine-wide seed of the sensors' noise
  std::vector<SensorDesc> sensors;
  const SensorDesc* find(const std::string& name) const {
    for (const auto& s : sensors)
      if (s.name == name) return &s;
    return nullptr;
  }
};

}  // namespace hudsim::dsl
