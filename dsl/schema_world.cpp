// The world kind: gravity, the ground, the sand field with its piles, and marked zones.
//   sand {
//     cell = 0.05 m  density = 1600 kg/m^3  repose = 34 deg  particle_radius = 0.06 m  delivery = dump
//     pile pile { shape = cone  at = (12, 0) m  size = (6, 5) m  height = 1.2 m }
//   }
#include <fmt/format.h>

#include <unordered_set>

#include <algorithm>
#include <cmath>

#include "dsl/dsl.h"

namespace hudsim::dsl {
namespace {

const Section ground_section{
    "ground",
    "The flat ground plane z = 0.",
    {
        prop("size", vec(2, dims::length), "extent along x and y").defaults("(40, 40) m"),
        prop("friction", number().between(0.0, 3.0), "tire-ground friction coefficient").defaults("0.8"),
    }};

const Section pile_section{
    "pile",
    "An initial heap of sand on the field; overlapping piles add up.",
    {
        prop("shape", one_of({"cone", "ridge", "heightmap"}), "cone (elliptic), ridge (along x) or a PNG height map")
            .defaults("cone"),
        prop("at", vec(2, dims::length), "centre (x, y)").required(),
        prop("size", vec(2, dims::length), "extent along x and y").required(),
        prop("height", number(dims::length).at_least(0.0), "crest height above the ground").required(),
        prop("heightmap", path(), "grey PNG (shape = heightmap): white = the crest height, image row 0 at +y"),
    }};

const Section sand_section{
    "sand",
    "The deformable sand field: a height-field grid with its piles; digging turns it into particles.",
    {
        prop("from", vec(2, dims::length), "grid corner with the smaller x and y (default: the piles and the "
             "delivery zone with a 2 m margin)"),
        prop("to", vec(2, dims::length), "grid corner with the larger x and y"),
        prop("cell", number(dims::length).between(0.005, 1.0), "height-field cell size").defaults("0.05 m"),
        prop("density", number(dims::density).between(100.0, 5000.0), "bulk density").defaults("1600 kg/m^3"),
        prop("repose", number(dims::angle).between(0.1, 1.2), "angle of repose").defaults("34 deg"),
        prop("internal_friction", number().between(0.0, 2.0), "particle-particle and particle-field friction")
            .defaults("0.7"),
        prop("wall_friction", number().between(0.0, 2.0), "particle-bucket friction").defaults("0.5"),
        prop("particle_radius", number(dims::length).between(0.005, 0.5), "radius of a sand particle")
            .defaults("0.06 m"),
        prop("particle_mass", number(dims::mass).at_least(0.0),
             "mass of a particle (0: density x (2 radius)^3, a cube of bulk sand)").defaults("0 kg"),
        prop("particle_cap", integer().between(1, 100000), "most particles at once; at the cap digging stops")
            .defaults("4000"),
        prop("cutting_factor", number().between(0.0, 50.0),
             "N_gamma of the fundamental earthmoving equation: cutting resistance N_gamma rho g d^2 per metre of "
             "edge at depth d (1.5: a loose, cohesionless heap; higher for packed or wet sand)")
            .defaults("1.5"),
        prop("bearing_stiffness", number(dims::stiffness_per_area).between(0.0, 1e9),
             "bearing penalty under the bucket's floor and sides, per m^2 of support area (N/m^3)")
            .defaults("5e6 N/m^3"),
        prop("bearing_damping", number(dims::damping_per_area).between(0.0, 1e8),
             "damping of the bearing penalty, per m^2 of support area (N s/m^3)")
            .defaults("2e4 N s/m^3"),
        prop("delivery", name(), "the zone where sand.moved counts delivered sand (default: the first zone)"),
        block("pile", {label("name", name(), "name of the pile")}, pile_section, "an initial heap").many(),
    }};

const Section zone_section{
    "zone",
    "A marked rectangle on the ground (e.g. the dump site).",
    {
        prop("at", vec(2, dims::length), "centre (x, y)").required(),
        prop("size", vec(2, dims::length), "extent along x and y").required(),
    }};

const Section start_section{
    "start",
    "Where the machine starts: its floating base (authored over flat ground at z = 0) is turned to the "
    "heading, moved over (x, y) and set on the terrain there, on the plane fitted to the ground around it.",
    {
        prop("at", vec(2, dims::length), "ground point under the machine's origin (x, y)").defaults("(0, 0) m"),
        prop("heading", number(dims::angle), "direction the machine faces, from +x towards +y").defaults("0 deg"),
    }};


SandPileDesc::Shape pile_shape(const std::string& s) {
  return s == "ridge" ? SandPileDesc::Shape::ridge
         : s == "heightmap" ? SandPileDesc::Shape::heightmap
                            : SandPileDesc::Shape::cone;
}

void lower_sand(Block s, WorldDesc& w) {
  if (!s.present()) return;
  SandFieldDesc& f = w.sand;
  f.present = true;
  f.where = source_ref(s);
  f.cell = s.number("cell");
  f.density = s.number("density");
  f.repose = s.number("repose");
  f.internal_friction = s.number("internal_friction");
  f.wall_friction = s.number("wall_friction");
  f.particle_radius = s.number("particle_radius");
  f.particle_mass = s.number("particle_mass");
  f.particle_cap = s.integer("particle_cap");
  f.cutting_factor = s.number("cutting_factor");
  f.bearing_stiffness = s.number("bearing_stiffness");
  f.bearing_damping = s.number("bearing_damping");
  if (f.particle_radius < f.cell)
    s.error(s.where("particle_radius"), fmt::format("sand: the particle radius ({} m) must be at least the cell "
                                                   "size ({} m): a particle merges into one cell", f.particle_radius, f.cell))
        .help("use a larger `particle_radius` or a finer `cell`");
  std::unordered_set<std::string> pile_names;
  for (Block p : s.all("pile")) {
    SandPileDesc d;
    d.name = p.label_text(0);
    d.where = source_ref(p);
    d.shape = pile_shape(p.text("shape"));
    auto at = p.vector("at");
    auto sz = p.vector("size");
    if (at.size() == 2) d.x = at[0], d.y = at[1];
    if (sz.size() == 2) d.size_x = sz[0], d.size_y = sz[1];
    if (!(d.size_x > 0 && d.size_y > 0)) p.error(p.where("size"), fmt::format("pile '{}': the size must be positive", d.name));
    d.height = p.number("height");
    if (p.has("heightmap")) d.heightmap_file = p.path("heightmap");
    if (d.shape == SandPileDesc::Shape::heightmap && d.heightmap_file.empty())
      p.error(p.where("shape"), fmt::format("pile '{}': shape = heightmap needs `heightmap = \"file.png\"`", d.name));
    if (!pile_names.insert(d.name).second)
      p.error(p.key_range(), fmt::format("pile '{}' is declared twice", d.name), "E014");
    f.piles.push_back(d);
  }
  // The delivery zone: named, or the first zone.
  if (s.has("delivery")) {
    f.delivery = s.text("delivery");
    bool found = false;
    for (const auto& z : w.zones) found = found || z.name == f.delivery;
    if (!found) s.error(s.where("delivery"), fmt::format("sand: unknown delivery zone '{}'", f.delivery), "E020")
                    .help("declare it as `zone " + f.delivery + " { at = ...  size = ... }`");
  } else if (!w.zones.empty()) {
    f.delivery = w.zones.front().name;
  }
  // The grid: authored, or the piles and the delivery zone with a margin.
  if (s.has("from") != s.has("to"))
    s.error(s.where(s.has("from") ? "from" : "to"), "sand: give both `from` and `to`, or neither");
  if (s.has("from") && s.has("to")) {
    auto a = s.vector("from"), b = s.vector("to");
    if (a.size() == 2 && b.size() == 2) f.x_min = a[0], f.y_min = a[1], f.x_max = b[0], f.y_max = b[1];
    if (!(f.x_max > f.x_min && f.y_max > f.y_min)) s.error(s.where("to"), "sand: `to` must exceed `from` in x and y");
  } else {
    bool any = false;
    auto grow = [&](double x0, double x1, double y0, double y1) {
      if (!any) f.x_min = x0, f.x_max = x1, f.y_min = y0, f.y_max = y1;
      f.x_min = std::min(f.x_min, x0), f.x_max = std::max(f.x_max, x1);
      f.y_min = std::min(f.y_min, y0), f.y_max = std::max(f.y_max, y1);
      any = true;
    };
    for (const auto& p : f.piles) grow(p.x - p.size_x / 2, p.x + p.size_x / 2, p.y - p.size_y / 2, p.y + p.size_y / 2);
    for (const auto& z : w.zones)
      if (z.name == f.delivery) grow(z.x - z.size_x / 2, z.x + z.size_x / 2, z.y - z.size_y / 2, z.y + z.size_y / 2);
    if (!any) s.error(s.range(), "sand: the field needs `from` and `to`, or a pile or a delivery zone to cover");
    const double margin = 2.0;
    f.x_min -= margin, f.y_min -= margin, f.x_max += margin, f.y_max += margin;
  }
  if (f.cell > 0 && f.x_max > f.x_min && f.y_max > f.y_min) {
    const double cells = std::ceil((f.x_max - f.x_min) / f.cell) * std::ceil((f.y_max - f.y_min) / f.cell);
    if (cells > kMaxSandCells)
      s.error(s.where("cell"), fmt::format("sand: {:.0f} x {:.0f} m at a {} m cell is {:.3g} million cells; at most {:.0f} "
                                           "million are allowed", f.x_max - f.x_min, f.y_max - f.y_min, f.cell, cells / 1e6,
                                           kMaxSandCells / 1e6))
          .help(fmt::format("use `cell = {:.3g} m` or a smaller field (`from`, `to`)",
                            std::ceil(std::sqrt((f.x_max - f.x_min) * (f.y_max - f.y_min) / kMaxSandCells) * 1000) / 1000));
  }
}

void lower_world(Block& root, WorldDesc& w) {
  w.name = root.label_text(0);
  w.source_file = root.session().sources.file(root.file()).path;
  w.gravity = root.number("gravity");
  Block ground = root.child("ground");
  auto size = ground.vector("size");
  w.ground.size_x = size.size() == 2 ? size[0] : 0.0;
  w.ground.size_y = size.size() == 2 ? size[1] : 0.0;
  w.ground.friction = ground.number("friction");
  if (ground.present() && !(w.ground.size_x > 0 && w.ground.size_y > 0))
    ground.error(ground.where("size"),
                 fmt::format("the ground is {} m x {} m: its extent must be positive along x and y", w.ground.size_x,
                             w.ground.size_y),
                 "E045");
  for (Block z : root.all("zone")) {
    ZoneDesc d;
    d.name = z.label_text(0);
    auto at = z.vector("at");
    auto sz = z.vector("size");
    if (at.size() == 2) d.x = at[0], d.y = at[1];
    if (sz.size() == 2) d.size_x = sz[0], d.size_y = sz[1];
    // A zone of no area can never be entered (`in zone`, sand delivery): an error, not a silent never.
    if (!(d.size_x > 0 && d.size_y > 0))
      z.error(z.where("size"),
              fmt::format("zone '{}' is {} m x {} m: its size must be positive along x and y", d.name, d.size_x,
                          d.size_y),
              "E045")
          .help("give the zone's extent, e.g. `size = (4, 3) m`");
    // Scenarios and the sand's delivery name zones: two of one name would be ambiguous.
    for (const auto& other : w.zones)
      if (other.name == d.name) {
        z.error(z.label(0)->range, fmt::format("zone '{}' is declared twice", d.name), "E027");
        break;
      }
    w.zones.push_back(d);
  }
  lower_sand(root.child("sand"), w);
  Block start = root.child("start");
  if (start.present()) {
    auto at = start.vector("at");
    if (at.size() == 2) w.start.x = at[0], w.start.y = at[1];
    w.start.heading = start.number("heading");
  }
}

const bool registered = register_schema<WorldDesc>(
    "world", "The world: ground, sand and zones.",
    {
        prop("gravity", number(dims::acceleration).at_least(0.0), "gravitational acceleration along -z")
            .defaults("9.81 m/s^2"),
        block("ground", {}, ground_section, "the ground plane").optional_block(),
        block("sand", {}, sand_section, "the deformable sand field").optional_block(),
        block("zone", {label("name", name(), "name of the zone")}, zone_section, "a marked zone").many(),
        block("start", {}, start_section, "where the machine starts").optional_block(),
    },
    &lower_world);

}  // namespace
}  // namespace hudsim::dsl
