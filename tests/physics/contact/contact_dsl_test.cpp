// End to end: content/mechanisms/box_on_ground.machine (a floating box plus a contact section)
// loads through the DSL, the multibody model is built from its MechanismDesc, the contact model
// is compiled from its ContactDesc and attached as a force element, and the box settles on the
// static ground slab at the static penetration m g / K (one collision point per box pair).
#include <gtest/gtest.h>

#include <cmath>

#include "dsl/dsl.h"
#include "physics/contact/contact_element.h"
#include "physics/contact/contact_mechanism.h"
#include "physics/multibody/mb_build.h"
#include "physics/multibody/mb_step.h"

namespace hudsim::physics::contact {
namespace {

TEST(ContactDsl, BoxOnGroundMachineSettlesAtStaticPenetration) {
  dsl::Session session;
  dsl::MachineDesc desc;
  const std::string path = std::string(HUDSIM_CONTENT_DIR) + "/mechanisms/box_on_ground.machine";
  ASSERT_TRUE(dsl::load_machine(session, path, desc)) << session.diags.render_text();
  ASSERT_EQ(desc.contact.boxes.size(), 2u);

  Model model = build_model(desc.mechanism);
  auto contact = std::make_shared<ContactElement>(
      compile_contact(desc.contact, contact_bodies(model)), nullptr);
  ASSERT_EQ(contact->model().boxes.size(), 2u);
  ASSERT_EQ(contact->model().materials.size(), 2u);  // default, wood
  model.elements.push_back(contact);
  model.element_state_start.push_back(model.nx);
  model.nx += static_cast<int>(contact->state_count());

  State s = make_state(model);
  Workspace ws = make_workspace(model);
  const Status st = simulate_until(model, s, ws, 1.0);
  ASSERT_TRUE(st.ok()) << describe(model, st) << " " << contact->failure();

  // The values the file declares, read back from the descs (SI).
  const double m = desc.mechanism.bodies.at(0).mass;
  const double K = desc.contact.default_pair.stiffness;
  const double g = -desc.mechanism.gravity[2];
  const double h_z = desc.contact.boxes.at(0).half_extents[2];
  EXPECT_DOUBLE_EQ(m, 10.0);
  EXPECT_DOUBLE_EQ(K, 1e5);
  // Critically damped, ten periods: at rest within 1e-9 m of m g / K = 0.981 mm.
  EXPECT_NEAR(h_z - s.q[2], m * g / K, 1e-9);
  EXPECT_NEAR(Vec3(s.v[0], s.v[1], s.v[2]).norm(), 0.0, 1e-8);
  EXPECT_EQ(contact->stats().box_contacts, 1);
}

}  // namespace
}  // namespace hudsim::physics::contact
