// The world's terrain section: the rigid ground the tires touch (TerrainDesc in dsl/desc_world.h).
//
//   terrain {
//     kind = slope   slope = 10 deg   heading = 0 deg
//     region ice { from = (0, -5) m  to = (10, 5) m  friction = 0.2 }
//   }
//   terrain { kind = heightmap  heightmap = "../images/yard.png"  range = 1.5 m  size = (60, 60) m }
#include <fmt/format.h>

#include "dsl/dsl.h"

namespace hudsim::dsl {
namespace {

const Section region_section{
    "region",
    "A rectangle of the ground with its own surface; later regions win.",
    {
        prop("from", vec(2, dims::length), "corner with the smaller x and y").required(),
        prop("to", vec(2, dims::length), "corner with the larger x and y").required(),
        prop("friction", number().between(0.0, 5.0), "scale on the tires' mu_s and mu_c").defaults("1"),
        prop("rolling_resistance", number().between(0.0, 20.0), "scale on the tires' rolling resistance").defaults("1"),
    }};

const Section terrain_section{
    "terrain",
    "Rigid ground z = h(x, y): flat, slope, bumps, undulations or a PNG height map.",
    {
        prop("kind", one_of({"flat", "slope", "bumps", "undulations", "heightmap"}), "shape of the ground")
            .defaults("flat"),
        prop("height", number(dims::length), "base level").defaults("0 m"),
        prop("slope", number(dims::angle).between(-1.5, 1.5), "slope angle (kind = slope)").defaults("0 deg"),
        prop("heading", number(dims::angle), "direction of steepest ascent from +x").defaults("0 deg"),
        prop("bump_height", number(dims::length), "height of each half-cosine bump").defaults("0.1 m"),
        prop("bump_length", number(dims::length).at_least(1e-3), "length of a bump along x").defaults("1 m"),
        prop("bump_spacing", number(dims::length).at_least(1e-3), "distance between bump starts").defaults("10 m"),
        prop("bump_start", number(dims::length), "x of the first bump").defaults("0 m"),
        prop("amplitude", number(dims::length), "undulation amplitude").defaults("0.1 m"),
        prop("wavelength", vec(2, dims::length), "undulation wavelengths along x and y").defaults("(10, 10) m"),
        prop("heightmap", path(), "grey PNG (8 or 16 bit): black = height, white = height + range"),
        prop("range", number(dims::length).at_least(0.0), "height of white in the height map").defaults("1 m"),
        prop("size", vec(2, dims::length), "extent of the height map along x and y").defaults("(100, 100) m"),
        prop("origin", vec(2, dims::length), "centre of the height map").defaults("(0, 0) m"),
        prop("friction", number().between(0.0, 5.0), "scale on the tires' mu_s and mu_c outside regions").defaults("1"),
        prop("rolling_resistance", number().between(0.0, 20.0), "scale on the tires' rolling resistance").defaults("1"),
        block("region", {label("name", name(), "region name")}, region_section, "a surface patch").many(),
    }};

void lower_terrain(Block& root, WorldDesc& w) {
  Block t = root.child("terrain");
  if (!t.present()) return;
  TerrainDesc& d = w.terrain;
  d = TerrainDesc{};
  d.where = source_ref(t);
  const std::string kind = t.text("kind");
  d.kind = kind == "slope" ? TerrainDesc::Kind::slope
           : kind == "bumps" ? TerrainDesc::Kind::bumps
           : kind == "undulations" ? TerrainDesc::Kind::undulations
           : kind == "heightmap" ? TerrainDesc::Kind::heightmap
                                 : TerrainDesc::Kind::flat;
  d.height = t.number("height");
  d.slope_angle = t.number("slope");
  d.slope_heading = t.number("heading");
  d.bump_height = t.number("bump_height");
  d.bump_length = t.number("bump_length");
  d.bump_spacing = t.number("bump_spacing");
  d.bump_start = t.number("bump_start");
  d.amplitude = t.number("amplitude");
  auto wl = t.vector("wavelength");
  if (wl.size() == 2) d.wavelength_x = wl[0], d.wavelength_y = wl[1];
  if (!(d.wavelength_x > 0 && d.wavelength_y > 0)) t.error(t.where("wavelength"), "terrain: wavelengths must be positive");
  if (t.has("heightmap")) d.heightmap_file = t.path("heightmap");
  if (d.kind == TerrainDesc::Kind::heightmap && d.heightmap_file.empty())
    t.error(t.where("kind"), "terrain: kind = heightmap needs `heightmap = \"file.png\"`");
  d.heightmap_range = t.number("range");
  auto size = t.vector("size");
  if (size.size() == 2) d.size_x = size[0], d.size_y = size[1];
  if (!(d.size_x > 0 && d.size_y > 0)) t.error(t.where("size"), "terrain: the height-map size must be positive");
  auto origin = t.vector("origin");
  if (origin.size() == 2) d.origin_x = origin[0], d.origin_y = origin[1];
  d.friction = t.number("friction");
  d.rolling_resistance = t.number("rolling_resistance");
  for (Block r : t.all("region")) {
    TerrainRegionDesc rd;
    rd.name = r.label_text(0);
    auto from = r.vector("from"), to = r.vector("to");
    if (from.size() == 2 && to.size() == 2) {
      rd.x_min = from[0], rd.y_min = from[1], rd.x_max = to[0], rd.y_max = to[1];
      if (!(rd.x_max > rd.x_min && rd.y_max > rd.y_min))
        r.error(r.where("to"), fmt::format("region '{}': `to` must exceed `from` in x and y", rd.name));
    }
    rd.friction = r.number("friction");
    rd.rolling_resistance = r.number("rolling_resistance");
    d.regions.push_back(rd);
  }
}

const bool registered = register_schema<WorldDesc>(
    "terrain", "Rigid ground for the tires.", {block("terrain", {}, terrain_section, "the rigid ground")}, &lower_terrain);

}  // namespace
}  // namespace hudsim::dsl
