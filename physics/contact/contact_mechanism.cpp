#include "physics/contact/contact_mechanism.h"

namespace hudsim::physics::contact {

ContactBodies contact_bodies(const Model& m) {
  ContactBodies b;
  for (const Body& body : m.bodies) {
    b.names.push_back(body.name);
    b.p_BoBcm_B.push_back(body.p_BoBcm_B);
  }
  for (const Joint& j : m.joints)
    if (j.type != JointType::kFloating) b.joined.emplace_back(BodyIndex{j.parent}, BodyIndex{j.child});
  for (const CutJoint& c : m.cuts)
    if (c.type != JointType::kFloating) b.joined.emplace_back(BodyIndex{c.body_a}, BodyIndex{c.body_b});
  return b;
}

}  // namespace hudsim::physics::contact
