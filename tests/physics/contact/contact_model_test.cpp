// Compiling the contact description: names resolved, fitted boxes, the pair filter table and
// errors that name the offending item.
#include "physics/contact/contact_model.h"

#include "physics/contact/contact_mesh.h"
#include "physics/contact/contact_test_util.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace hudsim::physics::contact {
namespace {

ContactBodies three_bodies() {
  // ground - chassis - boom (joined), plus a free crate
  ContactBodies b;
  b.names = {"ground", "chassis", "boom", "crate"};
  b.joined = {{kGround, BodyIndex{1}}, {BodyIndex{1}, BodyIndex{2}}};
  return b;
}

TEST(ContactModel, FilterTableFollowsDefaultsAndRules) {
  dsl::ContactDesc d;
  d.boxes.push_back({.body = "chassis", .name = "hull"});
  ContactModel m = compile_contact(d, three_bodies());
  const BodyIndex g = kGround, c{1}, boom{2}, crate{3};
  EXPECT_FALSE(m.collides(c, c));        // inside one body
  EXPECT_FALSE(m.collides(c, boom));     // joined
  EXPECT_FALSE(m.collides(g, c));        // joined to the ground
  EXPECT_TRUE(m.collides(boom, crate));
  EXPECT_TRUE(m.collides(g, boom));
  EXPECT_FALSE(m.collides(g, g));        // static geometry never collides with itself

  d.collide_joined_bodies = true;
  d.pair_rules = {{"boom", "crate", false}, {"*", "crate", false}, {"ground", "crate", true}};
  m = compile_contact(d, three_bodies());
  EXPECT_TRUE(m.collides(c, boom));
  EXPECT_FALSE(m.collides(boom, crate));
  EXPECT_FALSE(m.collides(crate, c));
  EXPECT_TRUE(m.collides(crate, g));     // later rule wins
  EXPECT_FALSE(m.collides(crate, crate));
}

TEST(ContactModel, MaterialPairsAreSymmetricWithDefaults) {
  dsl::ContactDesc d;
  d.materials = {"steel", "soil"};
  d.default_pair.stiffness = 2e5;
  d.material_pairs.push_back({"soil", "steel", {.stiffness = 3e6, .damping = 4e3, .friction = 0.7, .slip_velocity = 1e-2}});
  d.terrain_material = "soil";
  const ContactModel m = compile_contact(d, three_bodies());
  ASSERT_EQ(m.materials.size(), 3u);
  EXPECT_EQ(m.params(1, 2).stiffness, 3e6);
  EXPECT_EQ(m.params(2, 1).friction, 0.7);
  EXPECT_EQ(m.params(1, 1).stiffness, 2e5);
  EXPECT_EQ(m.terrain_material, 2);
}

std::string error_of(const dsl::ContactDesc& d, const std::filesystem::path& base = {}) {
  try {
    compile_contact(d, three_bodies(), base);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

TEST(ContactModel, ErrorsNameTheItem) {
  dsl::ContactDesc d;
  d.boxes.push_back({.body = "chasis", .name = "hull"});
  EXPECT_EQ(error_of(d), "collision box 'hull': unknown body 'chasis' (bodies: chassis, boom, crate)");
  d.boxes[0] = {.body = "chassis", .name = "hull", .material = "rubber"};
  EXPECT_EQ(error_of(d), "collision box 'hull': unknown material 'rubber'");
  d.boxes[0] = {.body = "chassis", .name = "hull", .half_extents = {1, 0, 1}};
  EXPECT_EQ(error_of(d), "collision box 'hull': half extents must be finite and > 0, centre finite");
  d.boxes[0] = {.body = "chassis", .name = "hull", .q_BC = {1, 1, 0, 0}};
  EXPECT_EQ(error_of(d), "collision box 'hull': orientation quaternion is not of unit length");
  d.boxes[0] = {.body = "chassis", .name = "hull", .mesh = "hull_mesh"};
  EXPECT_EQ(error_of(d), "collision box 'hull': unknown mesh 'hull_mesh'");
  d.meshes.push_back({.name = "hull_mesh", .file = "no/such/hull.obj"});
  EXPECT_EQ(error_of(d, "/base"), "/base/no/such/hull.obj: no such file");
  d = {};
  d.material_pairs.push_back({"default", "default", {.stiffness = -1.0}});
  EXPECT_EQ(error_of(d), "material pair (default, default): stiffness must be finite and > 0");
  d = {};
  d.pair_rules.push_back({"boom", "wheel", true});
  EXPECT_EQ(error_of(d), "pair rule (boom, wheel): unknown body 'wheel' (bodies: chassis, boom, crate)");
  d = {};
  d.force_points.push_back({.body = "ground", .name = "tooth"});
  EXPECT_EQ(error_of(d), "force point 'tooth': must belong to a moving body");
}

TEST(ContactModel, BoxFittedToAMeshFileWithScaleAndUpAxis) {
  const auto dir = std::filesystem::temp_directory_path() / ("hudsim_contact_model_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  // A 2 x 1 x 0.5 box in a Y-up file in centimetres (file y is the height).
  const Obb file_box{Vec3(10, 25, 0), Mat3::Identity(), Vec3(100, 25, 50)};
  const auto mesh = testing::box_mesh(file_box);
  {
    std::ofstream f(dir / "crate.obj");
    for (const Vec3& v : mesh.v) f << "v " << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
    for (const auto& t : mesh.t) f << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
  }
  dsl::ContactDesc d;
  d.meshes.push_back({.name = "crate", .file = "crate.obj", .scale = {0.01, 0.01, 0.01}, .up_axis = dsl::MeshUpAxis::kY});
  d.boxes.push_back({.body = "crate", .name = "crate box", .mesh = "crate", .margin = 0.01});
  const ContactModel m = compile_contact(d, three_bodies(), dir);
  std::filesystem::remove_all(dir);
  ASSERT_EQ(m.boxes.size(), 1u);
  const Obb& b = m.boxes[0].box_B;
  EXPECT_EQ(m.boxes[0].body, BodyIndex{3});
  // Extents 1 x 0.5 x 0.25 m (half), grown by the margin; the height is world z.
  const Vec3 world_half = b.aabb_half();
  EXPECT_NEAR(world_half.x(), 1.01, 1e-6);
  EXPECT_NEAR(world_half.y(), 0.51, 1e-6);
  EXPECT_NEAR(world_half.z(), 0.26, 1e-6);
  EXPECT_NEAR((b.p - Vec3(0.1, 0.0, 0.25)).norm(), 0.0, 1e-6);
}

}  // namespace
}  // namespace hudsim::physics::contact

namespace hudsim::physics::contact {
namespace {

TEST(ContactModel, VisualsShareTheLoadedMesh) {
  const auto dir = std::filesystem::temp_directory_path() / ("hudsim_contact_visual_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto mesh = testing::box_mesh(Obb{});
  {
    std::ofstream f(dir / "cab.obj");
    for (const Vec3& v : mesh.v) f << "v " << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
    for (const auto& t : mesh.t) f << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
  }
  dsl::ContactDesc d;
  d.meshes.push_back({.name = "cab", .file = (dir / "cab.obj").string()});
  d.visuals.push_back({.body = "chassis", .mesh = "cab", .p_BV = {0, 0, 1}});
  d.boxes.push_back({.body = "chassis", .name = "cab box", .mesh = "cab"});
  const ContactModel m = compile_contact(d, three_bodies());
  ASSERT_EQ(m.visuals.size(), 1u);
  EXPECT_EQ(m.visuals[0].body, BodyIndex{1});
  EXPECT_EQ(m.visuals[0].mesh->triangles.size(), 12u);
  EXPECT_EQ(m.visuals[0].p_BV, Vec3(0, 0, 1));
  EXPECT_NEAR(m.boxes[0].box_B.volume(), 1.0, 1e-6);
  d.visuals[0].body = "cabin";
  EXPECT_EQ(error_of(d), "visual #1 (mesh 'cab'): unknown body 'cabin' (bodies: chassis, boom, crate)");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hudsim::physics::contact

namespace hudsim::physics::contact {
namespace {

TEST(ContactModel, BoxesAndForcePointsAreMovedToTheCentreOfMassFrame) {
  ContactBodies b = three_bodies();
  b.p_BoBcm_B = {Vec3::Zero(), Vec3(0.1, 0.2, 0.3), Vec3::Zero(), Vec3::Zero()};
  dsl::ContactDesc d;
  d.boxes.push_back({.body = "chassis", .name = "hull", .p_BC = {1, 0, 0}});
  d.boxes.push_back({.body = "ground", .name = "wall", .p_BC = {1, 0, 0}});
  d.force_points.push_back({.body = "chassis", .name = "tip", .p_BP = {0, 0, 1}});
  const ContactModel m = compile_contact(d, b);
  EXPECT_EQ(m.boxes[0].box_B.p, Vec3(0.9, -0.2, -0.3));
  EXPECT_EQ(m.boxes[1].box_B.p, Vec3(1, 0, 0));  // static boxes are in the world frame
  EXPECT_EQ(m.points[0].p_BcmP_B, Vec3(-0.1, -0.2, 0.7));
  b.p_BoBcm_B.pop_back();
  EXPECT_THROW(compile_contact(d, b), ContactModelError);
}

}  // namespace
}  // namespace hudsim::physics::contact
