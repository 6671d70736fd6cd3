// The machine's contact geometry (paper Sect. II-C): meshes, collision boxes per body (authored or
// fitted to a mesh), static world boxes (body = ground), force points, visuals, materials with
// penalty parameters per material pair, and body-pair filter rules. Lowered into
// dsl::ContactDesc (dsl/desc_contact.h), SI units.
//
//   contact {
//     default_pair { stiffness = 1e6 N/m  damping = 1000 N s/m  friction = 0.5 }
//     material steel
//     pair steel default { stiffness = 2e6 N/m  friction = 0.4 }
//     mesh hull { file = "hull.obj"  scale = (1, 1, 1) mm  up_axis = y }
//     box hull { body = chassis  mesh = hull  fit = pca  margin = 5 mm  material = steel }
//     box floor { body = ground  at = (0, 0, -0.5) m  half_extents = (10, 10, 0.5) m }
//     point tooth { body = bucket  at = (0.9, 0, -0.3) m  material = steel }
//     visual hull { body = chassis  mesh = hull }
//     rule chassis boom { collide = on }
//   }
// Body names are checked against the bodies of the same machine's mechanism section (when it has
// one); "ground" and "world" name the static world, "all" in a rule every body. Mesh files are
// checked to exist and be readable (not parsed: dsl does not depend on assimp/physics); MeshDesc::file
// is stored resolved against this file's folder, so compile_contact needs no base_dir.
#include <Eigen/Geometry>
#include <cmath>
#include <set>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "dsl/dsl.h"

namespace hudsim::dsl {
namespace {

const Section params_section{
    "pair",
    "Penalty and friction parameters of a material pair (Eqs 17-19, regularised Coulomb); keys left "
    "out take the value of default_pair.",
    {
        prop("stiffness", number(dims::stiffness).at_least(0.0), "penalty stiffness K per contact point")
            .defaults("1e6 N/m"),
        prop("damping", number(dims::damping).at_least(0.0), "penalty damping C").defaults("1000 N s/m"),
        prop("friction", number().at_least(0.0), "Coulomb friction coefficient mu").defaults("0.5"),
        prop("slip_velocity", number(dims::velocity).at_least(0.0),
             "regularisation velocity v_e of the friction law (keep >= 10 mm/s at a 1.3 ms RK4 step)")
            .defaults("10 mm/s"),
    }};

const Section mesh_section{
    "mesh",
    "A mesh file read through assimp (OBJ, glTF/GLB, STL, PLY, ...), for visuals and box fitting.",
    {
        prop("file", path(), "mesh file, relative to this file").required(),
        prop("scale", vec(3, dims::length), "length of one file unit, per axis of the file").defaults("(1, 1, 1) m"),
        prop("up_axis", one_of({"z", "y", "x"}), "axis of the file that points up (the world is z-up)")
            .defaults("z"),
    }};

const Section box_section{
    "box",
    "An oriented collision box on a body (body = ground: a static world box in world coordinates): "
    "authored by centre, orientation and half extents, or fitted to a mesh.",
    {
        prop("body", name(), "body carrying the box; ground for static world geometry").defaults("ground"),
        prop("material", name(), "contact material").defaults("default"),
        prop("at", vec(3, dims::length), "box centre in the body frame").defaults("(0, 0, 0) m"),
        prop("axis", vec(3), "rotation axis of the box frame relative to the body frame").defaults("(0, 0, 1)"),
        prop("angle", number(dims::angle), "rotation angle about axis").defaults("0 deg"),
        prop("half_extents", vec(3, dims::length), "half extents (authored box)"),
        prop("mesh", name(), "fit the box to this mesh (the authored pose is then ignored)"),
        prop("fit", one_of({"pca", "min_volume"}), "fit: principal axes, or a minimal-volume search")
            .defaults("min_volume"),
        prop("margin", number(dims::length).at_least(0.0), "grows the fitted half extents").defaults("0 m"),
        prop("terrain", boolean(), "its corners are tested against the terrain height field").defaults("on"),
    }};

const Section point_section{
    "point",
    "A force point: a body point tested against the terrain height field (e.g. a bucket tooth).",
    {
        prop("body", name(), "body carrying the point").required(),
        prop("at", vec(3, dims::length), "point in the body frame").defaults("(0, 0, 0) m"),
        prop("material", name(), "contact material").defaults("default"),
    }};

const Section visual_section{
    "visual",
    "A mesh drawn with a body (not used for contact).",
    {
        prop("body", name(), "body the mesh moves with").defaults("ground"),
        prop("mesh", name(), "mesh").required(),
        prop("at", vec(3, dims::length), "mesh origin in the body frame").defaults("(0, 0, 0) m"),
        prop("axis", vec(3), "rotation axis of the mesh frame relative to the body frame").defaults("(0, 0, 1)"),
        prop("angle", number(dims::angle), "rotation angle about axis").defaults("0 deg"),
    }};

const Section rule_section{
    "rule",
    "Enables or disables contact between two bodies (all = every body); later rules override earlier ones.",
    {prop("collide", boolean(), "contact on (on) or off (off)").required()}};

const Section contact_section{
    "contact",
    "Collision geometry, materials and pair filters of the machine.",
    {
        prop("collide_joined_bodies", boolean(), "contact between bodies joined by a joint").defaults("off"),
        prop("terrain_material", name(), "material of the terrain height field").defaults("default"),
        block("default_pair", {}, params_section, "parameters of material pairs not listed"),
        entry("material", {label("name", name(), "material name")}, "a contact material (default always exists)")
            .many(),
        block("pair", {label("a", name(), "first material"), label("b", name(), "second material")},
              params_section, "parameters of one material pair")
            .many(),
        block("mesh", {label("name", name(), "mesh name")}, mesh_section, "a mesh file").many(),
        block("box", {label("name", name(), "box name")}, box_section, "a collision box").many(),
        block("point", {label("name", name(), "point name")}, point_section, "a force point").many(),
        block("visual", {label("name", name(), "visual name")}, visual_section, "a mesh drawn with a body").many(),
        block("rule", {label("a", name(), "first body"), label("b", name(), "second body")}, rule_section,
              "a body-pair filter rule")
            .many(),
    }};

std::array<double, 3> vec3(const std::vector<double>& v) {
  return {v.size() > 0 ? v[0] : 0.0, v.size() > 1 ? v[1] : 0.0, v.size() > 2 ? v[2] : 0.0};
}

// Unit quaternion (w, x, y, z) of a rotation by `angle` about `axis`; reports a zero axis.
std::array<double, 4> rotation(const Block& b) {
  const auto a = vec3(b.vector("axis"));
  const double angle = b.number("angle");
  Eigen::Vector3d axis(a[0], a[1], a[2]);
  if (axis.norm() < 1e-12) {
    b.error(b.where("axis"), fmt::format("{} '{}': the rotation axis must not be zero", b.entry()->key, b.label_text(0)));
    return {1.0, 0.0, 0.0, 0.0};
  }
  const Eigen::Quaterniond q(Eigen::AngleAxisd(angle, axis.normalized()));
  return {q.w(), q.x(), q.y(), q.z()};
}

void lower_contact(Block& root, MachineDesc& m) {
  Block c = root.child("contact");
  if (!c.present()) return;
  ContactDesc& d = m.contact;
  d.collide_joined_bodies = c.boolean("collide_joined_bodies");

  // Bodies the schema can know: the mechanism section of this machine (lowered after this one,
  // so read from its entries).
  Block mech = root.child("mechanism");
  std::vector<std::string> bodies;
  for (Block b : mech.all("body")) bodies.push_back(b.label_text(0));
  auto body_ref = [&](const Block& b, const char* key) {
    const std::string n = b.text(key);
    if (!mech.present() || n == "ground" || n == "world") return n;
    for (const auto& x : bodies)
      if (x == n) return n;
    std::string known = "ground";
    for (const auto& x : bodies) known += ", " + x;
    b.error(b.where(key), fmt::format("{} '{}': unknown body '{}'", b.entry()->key, b.label_text(0), n), "E022")
        .help("bodies of the mechanism: " + known);
    return n;
  };

  // Materials.
  std::vector<std::string> materials{"default"};
  for (Block mt : c.all("material")) {
    const std::string n = mt.label_text(0);
    bool dup = false;
    for (const auto& x : materials) dup = dup || x == n;
    if (dup)
      mt.error(mt.label(0)->range, fmt::format("material '{}' is defined twice", n), "E027");
    else
      materials.push_back(n);
    if (n != "default" && !dup) d.materials.push_back(n);
  }
  auto material_ref = [&](const Block& b, SourceRange where, const std::string& n, const std::string& what) {
    for (const auto& x : materials)
      if (x == n) return n;
    std::string known;
    for (const auto& x : materials) known += (known.empty() ? "" : ", ") + x;
    b.error(where, fmt::format("{}: unknown material '{}'", what, n), "E022").help("known materials: " + known);
    return n;
  };

  auto read_params = [](const Block& b, const ContactPairParams& base) {
    ContactPairParams p = base;
    const double k = b.number("stiffness"), cd = b.number("damping"), mu = b.number("friction"),
                 ve = b.number("slip_velocity");
    if (b.has("stiffness") || !b.present()) p.stiffness = k;
    if (b.has("damping") || !b.present()) p.damping = cd;
    if (b.has("friction") || !b.present()) p.friction = mu;
    if (b.has("slip_velocity") || !b.present()) p.slip_velocity = ve;
    return p;
  };
  Block dp = c.child("default_pair");
  d.default_pair = read_params(dp, ContactPairParams{});
  if (dp.present() && !(d.default_pair.slip_velocity > 0.0))
    dp.error(dp.where("slip_velocity"), "default_pair: slip_velocity must be positive", "E025");
  for (Block p : c.all("pair")) {
    MaterialPairDesc x;
    x.a = material_ref(p, p.label(0)->range, p.label_text(0), "pair");
    x.b = material_ref(p, p.label(1)->range, p.label_text(1), "pair");
    x.params = read_params(p, d.default_pair);
    if (p.has("slip_velocity") && !(x.params.slip_velocity > 0.0))
      p.error(p.where("slip_velocity"), fmt::format("pair {} {}: slip_velocity must be positive", x.a, x.b), "E025");
    d.material_pairs.push_back(x);
  }
  d.terrain_material = c.text("terrain_material");
  if (c.has("terrain_material")) material_ref(c, c.where("terrain_material"), d.terrain_material, "terrain_material");

  // Meshes.
  std::set<std::string> meshes;
  for (Block me : c.all("mesh")) {
    MeshDesc x;
    x.name = me.label_text(0);
    if (!meshes.insert(x.name).second)
      me.error(me.label(0)->range, fmt::format("mesh '{}' is defined twice", x.name), "E027");
    x.file = me.path("file");
    std::string bytes;
    if (!x.file.empty() && !me.session().read_file(x.file, bytes))
      me.error(me.where("file"), fmt::format("mesh '{}': file '{}' cannot be read", x.name, x.file), "E036");
    x.scale = vec3(me.vector("scale"));
    for (int k = 0; k < 3; ++k)
      if (!(x.scale[k] > 0.0)) {
        me.error(me.where("scale"), fmt::format("mesh '{}': scale must be positive on every axis", x.name), "E025");
        break;
      }
    const std::string up = me.text("up_axis");
    x.up_axis = up == "y" ? MeshUpAxis::kY : up == "x" ? MeshUpAxis::kX : MeshUpAxis::kZ;
    d.meshes.push_back(x);
  }
  auto mesh_ref = [&](const Block& b) {
    const std::string n = b.text("mesh");
    if (!meshes.count(n))
      b.error(b.where("mesh"), fmt::format("{} '{}': unknown mesh '{}'", b.entry()->key, b.label_text(0), n), "E022")
          .help(meshes.empty() ? std::string("declare it with `mesh NAME { file = \"...\" }`")
                               : "known meshes: " + fmt::format("{}", fmt::join(meshes, ", ")));
    return n;
  };

  // Boxes.
  std::set<std::string> box_names;
  for (Block b : c.all("box")) {
    ContactBoxDesc x;
    x.name = b.label_text(0);
    const std::string what = "box '" + x.name + "'";
    if (!box_names.insert(x.name).second)
      b.error(b.label(0)->range, fmt::format("box '{}' is defined twice", x.name), "E027");
    x.body = body_ref(b, "body");
    x.material = material_ref(b, b.where("material"), b.text("material"), what);
    x.p_BC = vec3(b.vector("at"));
    x.q_BC = rotation(b);
    x.fit = b.text("fit") == "pca" ? ObbFitMethod::kPca : ObbFitMethod::kMinVolume;
    x.margin = b.number("margin");
    x.terrain_contact = b.boolean("terrain");
    const bool authored = b.has("half_extents"), fitted = b.has("mesh");
    x.half_extents = vec3(b.vector("half_extents"));
    if (authored && fitted) {
      b.error(b.where("mesh"), fmt::format("{}: give half_extents or mesh, not both", what));
    } else if (!authored && !fitted) {
      b.error(b.range(), fmt::format("{}: give half_extents (an authored box) or mesh (a fitted box)", what), "E013");
    } else if (authored) {
      for (int k = 0; k < 3; ++k)
        if (!(x.half_extents[k] > 0.0)) {
          b.error(b.where("half_extents"),
                  fmt::format("{}: half extents must be positive, got ({}, {}, {}) m", what, x.half_extents[0],
                              x.half_extents[1], x.half_extents[2]),
                  "E025");
          break;
        }
    } else {
      x.mesh = mesh_ref(b);
    }
    if (b.has("fit") && !fitted) b.error(b.where("fit"), fmt::format("{}: fit needs a mesh", what));
    if (b.has("margin") && !fitted) b.error(b.where("margin"), fmt::format("{}: margin needs a mesh", what));
    d.boxes.push_back(x);
  }

  for (Block p : c.all("point")) {
    ForcePointDesc x;
    x.name = p.label_text(0);
    x.body = body_ref(p, "body");
    x.material = material_ref(p, p.where("material"), p.text("material"), "point '" + x.name + "'");
    x.p_BP = vec3(p.vector("at"));
    d.force_points.push_back(x);
  }

  for (Block v : c.all("visual")) {
    VisualDesc x;
    x.body = body_ref(v, "body");
    x.mesh = mesh_ref(v);
    x.p_BV = vec3(v.vector("at"));
    x.q_BV = rotation(v);
    d.visuals.push_back(x);
  }

  for (Block r : c.all("rule")) {
    PairRuleDesc x;
    x.collide = r.boolean("collide");
    for (int i = 0; i < 2; ++i) {
      const std::string n = r.label_text(i);
      (i == 0 ? x.body_a : x.body_b) = n == "all" ? "*" : n;
      if (!mech.present() || n == "ground" || n == "world" || n == "all") continue;
      bool found = false;
      for (const auto& bn : bodies) found = found || bn == n;
      if (!found) {
        std::string known = "ground";
        for (const auto& bn : bodies) known += ", " + bn;
        r.error(r.label(i)->range, fmt::format("rule {} {}: unknown body '{}'", r.label_text(0), r.label_text(1), n),
                "E022")
            .help("bodies of the mechanism: " + known + " (or all for every body)");
      }
    }
    d.pair_rules.push_back(x);
  }
}

const bool registered = register_schema<MachineDesc>(
    "contact", "Collision boxes, meshes, force points, materials and pair filters.",
    {block("contact", {}, contact_section, "the machine's contact geometry and materials")}, &lower_contact);

}  // namespace
}  // namespace hudsim::dsl
