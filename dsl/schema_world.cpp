// The world kind: gravity, the ground, sand piles and marked zones.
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

const Section sand_section{
    "sand",
    "A pile of sand: a deformable height field.",
    {
        prop("at", vec(2, dims::length), "centre (x, y)").required(),
        prop("size", vec(2, dims::length), "extent along x and y").required(),
        prop("height", number(dims::length).at_least(0.0), "initial crest height").required(),
        prop("density", number(dims::density).at_least(1.0), "bulk density").defaults("1600 kg/m^3"),
        prop("cell", number(dims::length).between(0.005, 1.0), "height-field cell size").defaults("0.05 m"),
    }};

const Section zone_section{
    "zone",
    "A marked rectangle on the ground (e.g. the dump site).",
    {
        prop("at", vec(2, dims::length), "centre (x, y)").required(),
        prop("size", vec(2, dims::length), "extent along x and y").required(),
    }};

void lower_world(Block& root, WorldDesc& w) {
  w.name = root.label_text(0);
  w.source_file = root.session().sources.file(root.file()).path;
  w.gravity = root.number("gravity");
  Block ground = root.child("ground");
  auto size = ground.vector("size");
  w.ground.size_x = size.size() == 2 ? size[0] : 0.0;
  w.ground.size_y = size.size() == 2 ? size[1] : 0.0;
  w.ground.friction = ground.number("friction");
  for (Block s : root.all("sand")) {
    SandPileDesc p;
    p.name = s.label_text(0);
    auto at = s.vector("at");
    auto sz = s.vector("size");
    if (at.size() == 2) p.x = at[0], p.y = at[1];
    if (sz.size() == 2) p.size_x = sz[0], p.size_y = sz[1];
    p.height = s.number("height");
    p.density = s.number("density");
    p.cell = s.number("cell");
    w.sand.push_back(p);
  }
  for (Block z : root.all("zone")) {
    ZoneDesc d;
    d.name = z.label_text(0);
    auto at = z.vector("at");
    auto sz = z.vector("size");
    if (at.size() == 2) d.x = at[0], d.y = at[1];
    if (sz.size() == 2) d.size_x = sz[0], d.size_y = sz[1];
    w.zones.push_back(d);
  }
}

const bool registered = register_schema<WorldDesc>(
    "world", "The world: ground, sand and zones.",
    {
        prop("gravity", number(dims::acceleration).at_least(0.0), "gravitational acceleration along -z")
            .defaults("9.81 m/s^2"),
        block("ground", {}, ground_section, "the ground plane").optional_block(),
        block("sand", {label("name", name(), "name of the pile")}, sand_section, "a sand pile").many(),
        block("zone", {label("name", name(), "name of the zone")}, zone_section, "a marked zone").many(),
    },
    &lower_world);

}  // namespace
}  // namespace hudsim::dsl
