// The compiled (immutable) contact model: collision boxes per body and static world boxes, force
// points, materials with penalty parameters per material pair, and the body-pair filter table.
// Built once from the typed description dsl::ContactDesc plus the bodies and joints of the
// mechanism (names and joined pairs).
#pragma once

#include "dsl/desc_contact.h"
#include "physics/contact/contact_mesh.h"
#include "physics/contact/contact_obb.h"
#include "physics/physics_element.h"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace hudsim::physics::contact {

using dsl::ContactPairParams;

class ContactModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct BoxShape {
  std::string name;
  BodyIndex body = kGround;  // kGround: static world box, box_B is in the world frame
  Obb box_B;                 // box in the centre-of-mass frame Bcm of the body (axes = body axes)
  int material = 0;
  bool terrain = true;       // corners tested against the height field (ignored for static boxes)
};

struct ForcePoint {
  std::string name;
  BodyIndex body = kGround;
  Vec3 p_BcmP_B = Vec3::Zero();  // from the centre of mass, body axes
  int material = 0;
};

// A mesh drawn with a body: vertices in the author's body frame are R_BV v + p_BV.
struct VisualShape {
  BodyIndex body = kGround;
  std::shared_ptr<const Mesh> mesh;
  Vec3 p_BV = Vec3::Zero();
  Mat3 R_BV = Mat3::Identity();
};

// Bodies as the mechanism numbers them (0 = ground), where their centres of mass sit in the
// author's body frames, and the pairs joined by a joint (a floating joint joins nothing).
struct ContactBodies {
  std::vector<std::string> names;                     // names[0] is the ground
  std::vector<Vec3> p_BoBcm_B;                        // (nbody) or empty (= all zero)
  std::vector<std::pair<BodyIndex, BodyIndex>> joined;
};

struct ContactModel {
  std::vector<std::string> body_names;                // (nbody)
  std::vector<BoxShape> boxes;                        // (nbox)
  std::vector<ForcePoint> points;                     // (npoint)
  std::vector<VisualShape> visuals;                   // (nvisual)
  std::vector<std::string> materials;                 // (nmat), materials[0] = "default"
  std::vector<ContactPairParams> pair_params;         // (nmat x nmat), symmetric
  std::vector<std::uint8_t> collide;                  // (nbody x nbody), symmetric, 1 = contact on
  int terrain_material = 0;

  std::size_t body_count() const { return body_names.size(); }
  const ContactPairParams& params(int ma, int mb) const {
    return pair_params[static_cast<std::size_t>(ma) * materials.size() + static_cast<std::size_t>(mb)];
  }
  bool collides(BodyIndex a, BodyIndex b) const {
    return collide[static_cast<std::size_t>(a.value) * body_names.size() + static_cast<std::size_t>(b.value)] != 0;
  }
  void set_collide(BodyIndex a, BodyIndex b, bool on) {
    const std::size_t n = body_names.size();
    collide[static_cast<std::size_t>(a.value) * n + static_cast<std::size_t>(b.value)] = on;
    collide[static_cast<std::size_t>(b.value) * n + static_cast<std::size_t>(a.value)] = on;
  }
};

// Builds the model: resolves body and material names, loads and fits meshes (paths relative to
// base_dir), builds the filter table (off inside a body and between static geometry, off or on
// between joined bodies per desc.collide_joined_bodies, then desc.pair_rules in order; a rule's
// body "*" means every body). Throws ContactModelError (or MeshError) naming the offending item.
ContactModel compile_contact(const dsl::ContactDesc& desc, const ContactBodies& bodies,
                             const std::filesystem::path& base_dir = {});

// Validates parameters of a material pair; returns an empty string or the problem.
std::string check_params(const ContactPairParams& p);

}  // namespace hudsim::physics::contact
