// The machine schema's `contact` section: lowering into ContactDesc (SI) and its checks, each
// asserting the full diagnostic text (file:line:col, code, message, help).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "dsl/dsl.h"

namespace hudsim::dsl {
namespace {

const char* kMachine = R"(hudsim 1 machine
machine "rig" {
  mechanism {
    body chassis { mass = 100 kg  inertia = (1, 1, 1) kg m^2 }
    body bucket { mass = 20 kg  inertia = (1, 1, 1) kg m^2 }
    joint free floating { parent = ground  child = chassis }
    joint hinge revolute { parent = chassis  child = bucket }
  }
  contact {
    collide_joined_bodies = on
    terrain_material = soil
    default_pair { stiffness = 2000 N/mm  damping = 3 kN s/m  friction = 0.6  slip_velocity = 20 mm/s }
    material steel
    material soil
    pair steel soil { stiffness = 5e6 N/m  friction = 0.4 }
    mesh hull { file = "hull.obj"  scale = (1, 1, 1) mm  up_axis = y }
    box main { body = chassis  at = (0, 0, 500) mm  axis = (0, 0, 1)  angle = 90 deg  half_extents = (1000, 500, 250) mm  material = steel }
    box fitted { body = chassis  mesh = hull  fit = pca  margin = 5 mm  terrain = off }
    box floor { body = ground  at = (0, 0, -0.5) m  half_extents = (10, 10, 0.5) m }
    point tooth { body = bucket  at = (0.9, 0, -0.3) m  material = steel }
    visual hull { body = chassis  mesh = hull  at = (0, 0, 0.1) m }
    rule chassis bucket { collide = off }
    rule all bucket { collide = on }
  }
}
)";

struct Loaded {
  bool ok = false;
  MachineDesc machine;
  std::string diagnostics;
};

Loaded load(const std::string& text, bool with_mesh = true) {
  Session session;
  session.set_filesystem(false);
  session.add_virtual_file("rig.machine", text);
  if (with_mesh) session.add_virtual_file("hull.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  Loaded out;
  out.ok = load_machine(session, "rig.machine", out.machine);
  out.diagnostics = session.diags.render_text();
  return out;
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(SchemaContact, LowersTheContactSectionInSI) {
  const Loaded l = load(kMachine);
  ASSERT_TRUE(l.ok) << l.diagnostics;
  const ContactDesc& c = l.machine.contact;
  EXPECT_TRUE(c.collide_joined_bodies);
  EXPECT_EQ(c.terrain_material, "soil");
  EXPECT_DOUBLE_EQ(c.default_pair.stiffness, 2e6);
  EXPECT_DOUBLE_EQ(c.default_pair.damping, 3000.0);
  EXPECT_DOUBLE_EQ(c.default_pair.friction, 0.6);
  EXPECT_DOUBLE_EQ(c.default_pair.slip_velocity, 0.02);
  ASSERT_EQ(c.materials, (std::vector<std::string>{"steel", "soil"}));
  ASSERT_EQ(c.material_pairs.size(), 1u);
  EXPECT_EQ(c.material_pairs[0].a, "steel");
  EXPECT_EQ(c.material_pairs[0].b, "soil");
  EXPECT_DOUBLE_EQ(c.material_pairs[0].params.stiffness, 5e6);
  EXPECT_DOUBLE_EQ(c.material_pairs[0].params.friction, 0.4);
  // Keys left out of a pair take default_pair's values.
  EXPECT_DOUBLE_EQ(c.material_pairs[0].params.damping, 3000.0);
  EXPECT_DOUBLE_EQ(c.material_pairs[0].params.slip_velocity, 0.02);

  ASSERT_EQ(c.meshes.size(), 1u);
  EXPECT_EQ(c.meshes[0].name, "hull");
  EXPECT_EQ(c.meshes[0].file, "hull.obj");
  for (double s : c.meshes[0].scale) EXPECT_DOUBLE_EQ(s, 1e-3);
  EXPECT_EQ(c.meshes[0].up_axis, MeshUpAxis::kY);

  ASSERT_EQ(c.boxes.size(), 3u);
  const ContactBoxDesc& a = c.boxes[0];
  EXPECT_EQ(a.name, "main");
  EXPECT_EQ(a.body, "chassis");
  EXPECT_EQ(a.material, "steel");
  EXPECT_DOUBLE_EQ(a.p_BC[2], 0.5);
  // 90 deg about z: q = (cos 45 deg, 0, 0, sin 45 deg).
  EXPECT_NEAR(a.q_BC[0], std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(a.q_BC[1], 0.0, 1e-15);
  EXPECT_NEAR(a.q_BC[2], 0.0, 1e-15);
  EXPECT_NEAR(a.q_BC[3], std::sqrt(0.5), 1e-15);
  EXPECT_DOUBLE_EQ(a.half_extents[0], 1.0);
  EXPECT_DOUBLE_EQ(a.half_extents[1], 0.5);
  EXPECT_DOUBLE_EQ(a.half_extents[2], 0.25);
  EXPECT_TRUE(a.mesh.empty());
  EXPECT_TRUE(a.terrain_contact);
  const ContactBoxDesc& f = c.boxes[1];
  EXPECT_EQ(f.mesh, "hull");
  EXPECT_EQ(f.fit, ObbFitMethod::kPca);
  EXPECT_DOUBLE_EQ(f.margin, 0.005);
  EXPECT_FALSE(f.terrain_contact);
  EXPECT_EQ(f.material, "default");
  const ContactBoxDesc& g = c.boxes[2];
  EXPECT_EQ(g.body, "ground");
  EXPECT_DOUBLE_EQ(g.p_BC[2], -0.5);
  EXPECT_DOUBLE_EQ(g.half_extents[0], 10.0);
  EXPECT_EQ(g.fit, ObbFitMethod::kMinVolume);

  ASSERT_EQ(c.force_points.size(), 1u);
  EXPECT_EQ(c.force_points[0].name, "tooth");
  EXPECT_EQ(c.force_points[0].body, "bucket");
  EXPECT_DOUBLE_EQ(c.force_points[0].p_BP[0], 0.9);
  EXPECT_DOUBLE_EQ(c.force_points[0].p_BP[2], -0.3);
  ASSERT_EQ(c.visuals.size(), 1u);
  EXPECT_EQ(c.visuals[0].mesh, "hull");
  EXPECT_DOUBLE_EQ(c.visuals[0].p_BV[2], 0.1);
  EXPECT_DOUBLE_EQ(c.visuals[0].q_BV[0], 1.0);

  ASSERT_EQ(c.pair_rules.size(), 2u);
  EXPECT_EQ(c.pair_rules[0].body_a, "chassis");
  EXPECT_EQ(c.pair_rules[0].body_b, "bucket");
  EXPECT_FALSE(c.pair_rules[0].collide);
  EXPECT_EQ(c.pair_rules[1].body_a, "*");  // `all` = every body
  EXPECT_TRUE(c.pair_rules[1].collide);
}

TEST(SchemaContact, DefaultsWhenOnlyBoxesAreGiven) {
  const Loaded l = load(R"(hudsim 1 machine
machine "m" {
  contact {
    box b { body = anything  half_extents = (1, 1, 1) m }
  }
}
)");
  ASSERT_TRUE(l.ok) << l.diagnostics;  // no mechanism section: body names are not checked here
  const ContactDesc& c = l.machine.contact;
  EXPECT_DOUBLE_EQ(c.default_pair.stiffness, ContactPairParams{}.stiffness);
  EXPECT_DOUBLE_EQ(c.default_pair.damping, ContactPairParams{}.damping);
  EXPECT_EQ(c.terrain_material, "default");
  EXPECT_FALSE(c.collide_joined_bodies);
  ASSERT_EQ(c.boxes.size(), 1u);
  EXPECT_EQ(c.boxes[0].body, "anything");
}

void expect_error(const std::string& from, const std::string& to, const std::string& expected, bool mesh = true) {
  const Loaded l = load(replace(kMachine, from, to), mesh);
  EXPECT_FALSE(l.ok);
  EXPECT_EQ(l.diagnostics, expected);
}

TEST(SchemaContact, NonPositiveHalfExtents) {
  expect_error("half_extents = (10, 10, 0.5) m", "half_extents = (10, 0, 0.5) m",
      "rig.machine:19:53: error[E025]: box 'floor': half extents must be positive, got (10, 0, 0.5) m\n"
      " 19 |     box floor { body = ground  at = (0, 0, -0.5) m  half_extents = (10, 0, 0.5) m }\n"
      "    |                                                     ^^^^^^^^^^^^^^^^^^^^^^^^^^^^^\n");
}

TEST(SchemaContact, MissingMeshFile) {
  const Loaded l = load(kMachine, /*with_mesh=*/false);
  EXPECT_FALSE(l.ok);
  EXPECT_EQ(l.diagnostics,
      "rig.machine:16:24: error[E036]: file 'hull.obj' not found\n"
      " 16 |     mesh hull { file = \"hull.obj\"  scale = (1, 1, 1) mm  up_axis = y }\n"
      "    |                        ^^^^^^^^^^\n"
      "note: looked for hull.obj\n");
}

TEST(SchemaContact, UnknownBody) { expect_error("point tooth { body = bucket", "point tooth { body = buket",
      "rig.machine:20:19: error[E022]: point 'tooth': unknown body 'buket'\n"
      " 20 |     point tooth { body = buket  at = (0.9, 0, -0.3) m  material = steel }\n"
      "    |                   ^^^^^^^^^^^^\n"
      "help: bodies of the mechanism: ground, chassis, bucket\n"); }

TEST(SchemaContact, UnknownBodyInRule) { expect_error("rule chassis bucket", "rule chasis bucket",
      "rig.machine:22:10: error[E022]: rule chasis bucket: unknown body 'chasis'\n"
      " 22 |     rule chasis bucket { collide = off }\n"
      "    |          ^^^^^^\n"
      "help: bodies of the mechanism: ground, chassis, bucket (or all for every body)\n"); }

TEST(SchemaContact, PairWithUnknownMaterial) { expect_error("pair steel soil", "pair steel sand",
      "rig.machine:15:16: error[E022]: pair: unknown material 'sand'\n"
      " 15 |     pair steel sand { stiffness = 5e6 N/m  friction = 0.4 }\n"
      "    |                ^^^^\n"
      "help: known materials: default, steel, soil\n"); }

TEST(SchemaContact, BoxWithUnknownMaterial) { expect_error("material = steel }", "material = iron }",
      "rig.machine:17:123: error[E022]: box 'main': unknown material 'iron'\n"
      " 17 |     box main { body = chassis  at = (0, 0, 500) mm  axis = (0, 0, 1)  angle = 90 deg  half_extents = (1000, 500, 250) mm  material = iron }\n"
      "    |                                                                                                                           ^^^^^^^^^^^^^^^\n"
      "help: known materials: default, steel, soil\n"); }

TEST(SchemaContact, NegativeStiffness) { expect_error("stiffness = 5e6 N/m", "stiffness = -5e6 N/m",
      "rig.machine:15:35: error[E025]: 'stiffness' is out of bounds: -5000000 not in 0..inf (SI)\n"
      " 15 |     pair steel soil { stiffness = -5e6 N/m  friction = 0.4 }\n"
      "    |                                   ^^^^^^^^\n"); }

TEST(SchemaContact, NegativeDamping) { expect_error("damping = 3 kN s/m", "damping = -3 kN s/m",
      "rig.machine:12:53: error[E025]: 'damping' is out of bounds: -3000 not in 0..inf (SI)\n"
      " 12 |     default_pair { stiffness = 2000 N/mm  damping = -3 kN s/m  friction = 0.6  slip_velocity = 20 mm/s }\n"
      "    |                                                     ^^^^^^^^^\n"); }

TEST(SchemaContact, NegativeFriction) { expect_error("friction = 0.4", "friction = -0.4",
      "rig.machine:15:55: error[E025]: 'friction' is out of bounds: -0.4 not in 0..inf (SI)\n"
      " 15 |     pair steel soil { stiffness = 5e6 N/m  friction = -0.4 }\n"
      "    |                                                       ^^^^\n"); }

TEST(SchemaContact, UnknownUpAxis) { expect_error("up_axis = y", "up_axis = w",
      "rig.machine:16:68: error[E016]: 'w' is not a valid value for 'up_axis'\n"
      " 16 |     mesh hull { file = \"hull.obj\"  scale = (1, 1, 1) mm  up_axis = w }\n"
      "    |                                                                    ^\n"
      "help: did you mean 'z'?\n"
      "note: expected one of: z, y, x\n"); }

TEST(SchemaContact, UnknownMesh) { expect_error("mesh = hull  fit", "mesh = hul  fit",
      "rig.machine:18:34: error[E022]: box 'fitted': unknown mesh 'hul'\n"
      " 18 |     box fitted { body = chassis  mesh = hul  fit = pca  margin = 5 mm  terrain = off }\n"
      "    |                                  ^^^^^^^^^^\n"
      "help: known meshes: hull\n"); }

TEST(SchemaContact, BoxNeedsHalfExtentsOrMesh) {
  expect_error("box floor { body = ground  at = (0, 0, -0.5) m  half_extents = (10, 10, 0.5) m }",
               "box floor { body = ground }",
      "rig.machine:19:5: error[E013]: box 'floor': give half_extents (an authored box) or mesh (a fitted box)\n"
      " 19 |     box floor { body = ground }\n"
      "    |     ^^^^^^^^^^^^^^^^^^^^^^^^^^^\n");
}

}  // namespace
}  // namespace hudsim::dsl
