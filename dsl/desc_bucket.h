// Typed description of a machine's sand tool (`bucket { ... }` in a machine file): the body that
// digs and holds the world's sand (physics/sand), its inner volume, its rated capacity and what
// its payload estimate reads. Plain data in SI units, filled by dsl/schema_bucket.cpp.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "dsl/desc_mechanism.h"

namespace hudsim::dsl {

struct BucketDesc {
  bool present = false;
  std::string body;                          // the bucket body
  // The inner volume, an axis-aligned box in the body frame (the author's frame, as the mechanism):
  // its -z face is the floor, its -x face the back wall, its +-y faces the side walls; it is open
  // towards +x (the mouth; the cutting edge is the floor's +x edge) and +z.
  std::array<double, 3> inner_min{0, 0, 0};  // m
  std::array<double, 3> inner_max{0, 0, 0};  // m
  double heaped_volume = 0.0;                // m^3, rated heaped capacity (SAE J742), 0 = not rated
  // The payload estimate (a loader scale): the lift cylinders' pressures, the boom's pivot joint
  // and the joint at the boom's tip that carries the tool (parallel linkage: the tool translates
  // with it when the boom turns at fixed tilt).
  std::vector<std::string> lift_cylinders;
  std::string boom_joint;
  std::string carrier_joint;
  // The scale weighs while the boom lifts through a window of boom angles at a rate in a band
  // (physics/sand/sand_scale.h); the empty calibration lift goes through the same window.
  double weigh_from = 0.0, weigh_to = 0.0;        // rad, the window's boom angles (the boom joint's coordinate)
  double weigh_rate_lo = 0.0, weigh_rate_hi = 0.0;  // rad/s, the band of a steady lift
  SourceRef where;
};

}  // namespace hudsim::dsl
