// Typed description of a world file (`hudsim 1 world`): terrain, static geometry, sand field.
// Plain data in SI units, filled by the world schema loader in dsl/ (schema_world.cpp).
#pragma once

#include <string>
#include <vector>

namespace hudsim::dsl {

// A flat ground plane (z = 0), centred on the origin.
struct GroundDesc {
  double size_x = 40.0, size_y = 40.0;  // m
  double friction = 0.8;                // tire-ground friction coefficient
};

// A pile of sand: a deformable height field over a rectangle.
struct SandPileDesc {
  std::string name;
  double x = 0.0, y = 0.0;              // m, centre
  double size_x = 4.0, size_y = 4.0;    // m
  double height = 0.8;                  // m, initial height of the pile's crest
  double density = 1600.0;              // kg/m^3, bulk density
  double cell = 0.05;                   // m, height-field cell size
};

// A marked area on the ground (the dump site).
struct ZoneDesc {
  std::string name;
  double x = 0.0, y = 0.0;
  double size_x = 2.0, size_y = 2.0;
};

struct WorldDesc {
  std::string name;
  std::string source_file;
  double gravity = 9.81;  // m/s^2, along -z
  GroundDesc ground;
  std::vector<SandPileDesc> sand;
  std::vector<ZoneDesc> zones;
};

}  // namespace hudsim::dsl
