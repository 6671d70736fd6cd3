// Typed description of a world file (`hudsim 1 world`): terrain, static geometry, sand field.
// Plain data in SI units, filled by the world schema loader in dsl/ (schema_world.cpp;
// the terrain block by schema_terrain.cpp).
#pragma once

#include <string>
#include <vector>

#include "dsl/desc_mechanism.h"  // SourceRef

namespace hudsim::dsl {

// A patch of ground with its own surface (friction, rolling resistance), an axis-aligned rectangle
// in the world x-y plane; later regions override earlier ones.
struct TerrainRegionDesc {
  std::string name;
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;  // m
  double friction = 1.0;            // scale on the tire's mu_s and mu_c (road-condition factor)
  double rolling_resistance = 1.0;  // scale on the tire's rolling-resistance coefficient
};

// Rigid ground z = h(x, y) (world z up).
struct TerrainDesc {
  enum class Kind { flat, slope, bumps, undulations, heightmap } kind = Kind::flat;
  double height = 0.0;              // m, base level
  // slope: h = height + tan(slope_angle) * (cos(slope_heading) x + sin(slope_heading) y)
  double slope_angle = 0.0;         // rad
  double slope_heading = 0.0;       // rad, direction of steepest ascent in the x-y plane
  // bumps: half-cosine bumps of bump_height and bump_length (along x), every bump_spacing m in x
  // starting at bump_start, across the full width
  double bump_height = 0.0, bump_length = 1.0, bump_spacing = 10.0, bump_start = 0.0;
  // undulations: h += amplitude sin(2 pi x / wavelength_x) sin(2 pi y / wavelength_y)
  double amplitude = 0.0, wavelength_x = 10.0, wavelength_y = 10.0;
  // heightmap: a grey PNG; black = height, white = height + heightmap_range; the image covers
  // size_x x size_y metres centred on origin_x, origin_y; image row 0 is the +y edge
  std::string heightmap_file;       // resolved path
  double heightmap_range = 1.0;     // m
  double size_x = 100.0, size_y = 100.0, origin_x = 0.0, origin_y = 0.0;
  double friction = 1.0;            // default surface (outside every region)
  double rolling_resistance = 1.0;
  std::vector<TerrainRegionDesc> regions;
  SourceRef where;                  // the terrain block (builders' messages point at its keys)
};

// A flat ground plane (z = 0), centred on the origin.
struct GroundDesc {
  double size_x = 40.0, size_y = 40.0;  // m
  double friction = 0.8;                // tire-ground friction coefficient
};

// An initial heap of sand on the field (its height above the rigid ground, m):
//   cone:      height * max(0, 1 - rho), rho = sqrt((dx / hx)^2 + (dy / hy)^2)  (an elliptic cone)
//   ridge:     height * max(0, min(1 - |dy| / hy, (hx - |dx|) / hy))  (a ridge along x, ends sloped
//              like its flanks)
//   heightmap: height * grey / white of a PNG stretched over the rectangle (image row 0 at +y)
// (dx, dy) from the centre, (hx, hy) the half sizes; overlapping piles add up.
struct SandPileDesc {
  enum class Shape { cone, ridge, heightmap } shape = Shape::cone;
  std::string name;
  double x = 0.0, y = 0.0;              // m, centre
  double size_x = 4.0, size_y = 4.0;    // m
  double height = 0.8;                  // m, crest height above the rigid ground
  std::string heightmap_file;           // resolved path (shape = heightmap)
  SourceRef where;
};

// The deformable sand field (physics/sand): a height-field grid over a rectangle of the world,
// the piles on it, the bulk material and the particles digging makes.
// Cells of the sand height field (a larger grid is an error: memory and the per-step cost).
inline constexpr double kMaxSandCells = 4e6;

struct SandFieldDesc {
  bool present = false;
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;  // m, the grid's rectangle
  double cell = 0.05;                   // m, cell size
  double density = 1600.0;              // kg/m^3, bulk density
  double repose = 0.593;                // rad, angle of repose (34 deg)
  double internal_friction = 0.7;       // particle-particle and particle-field friction coefficient
  double wall_friction = 0.5;           // particle-bucket friction coefficient
  double particle_radius = 0.06;        // m
  double particle_mass = 0.0;           // kg; 0: density * (2 radius)^3 (a cube of bulk sand per sphere)
  int particle_cap = 4000;              // most particles alive at once
  // Digging resistance (sand_digging.h): the cutting edge's N_gamma of the fundamental
  // earthmoving equation, and the bearing penalty under the bucket's floor and sides per m^2
  double cutting_factor = 1.5;          // N_gamma (1): 1.5 for a loose, cohesionless heap
  double bearing_stiffness = 5.0e6;     // N/m^3 (N/m per m^2 of support area)
  double bearing_damping = 2.0e4;       // N s/m^3
  double quantum = 0.001;               // kg, the unit of the exact mass accounting (1 g)
  std::string delivery;                 // zone name where delivered sand is counted (default: the first zone)
  std::vector<SandPileDesc> piles;
  SourceRef where;
};

// A marked area on the ground (the dump site).
struct ZoneDesc {
  std::string name;
  double x = 0.0, y = 0.0;
  double size_x = 2.0, size_y = 2.0;
};

// Where the machine starts. Its floating base, authored over flat ground at z = 0, is turned about
// the vertical to `heading`, moved so the ground point under its origin is (x, y), and set on the
// terrain there (the plane fitted to the terrain around (x, y)). The default leaves it as authored.
struct StartDesc {
  double x = 0.0, y = 0.0;  // m
  double heading = 0.0;     // rad, from +x towards +y
};

struct WorldDesc {
  std::string name;
  std::string source_file;
  double gravity = 9.81;  // m/s^2, along -z
  GroundDesc ground;
  TerrainDesc terrain;    // rigid ground for the tires (vehicle helper); flat by default
  SandFieldDesc sand;     // sand.present: the world has a sand field
  std::vector<ZoneDesc> zones;
  StartDesc start;
};

}  // namespace hudsim::dsl
