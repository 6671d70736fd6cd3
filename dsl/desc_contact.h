// Typed description of collision boxes per body, meshes, materials, pair filters.
// Plain data in SI units, filled by the contact schema loader in dsl/.
//
// What the contact model of the paper's Sect. II-C needs from content:
//  - meshes (visual and/or collision fitting), read through assimp, with scale and up-axis;
//  - oriented boxes per body, authored (centre, orientation, half extents) or fitted to a mesh;
//  - static world boxes and the terrain's contact material;
//  - force points (body points tested against the terrain height field, e.g. bucket teeth);
//  - materials and per material pair the penalty parameters K, C (Eqs 17-19) and friction;
//  - pair rules that enable or disable contact between two bodies (by default contact is off
//    inside one body and between bodies joined by a joint).
#pragma once

#include <array>
#include <string>
#include <vector>

namespace hudsim::dsl {

// Which axis of the mesh file points up; the world is Z-up (glTF files are Y-up by convention).
enum class MeshUpAxis { kZ, kY, kX };

struct MeshDesc {
  std::string name{};                           // referenced by boxes and visuals
  std::string file{};                           // path as written in content (relative to base_dir)
  std::array<double, 3> scale{1.0, 1.0, 1.0}; // file units -> m, per axis of the file
  MeshUpAxis up_axis = MeshUpAxis::kZ;
};

// How a box is fitted to a mesh (see physics/contact/contact_obb.h).
enum class ObbFitMethod {
  kPca,           // principal axes of the area-weighted surface covariance
  kMinVolume,     // best of PCA and face-flush candidates (rotating calipers), then a local
                  // minimal-volume search over rotations
};

struct ContactBoxDesc {
  std::string body{};                              // body name ("ground" / empty = static world)
  std::string name{};                              // for messages
  std::string material = "default";
  // Authored: the box frame C in the body frame B (the author's body frame, as in the mechanism;
  // the centre of mass need not be its origin).
  std::array<double, 3> p_BC{0.0, 0.0, 0.0};     // centre, m
  std::array<double, 4> q_BC{1.0, 0.0, 0.0, 0.0}; // orientation, unit quaternion (w, x, y, z)
  std::array<double, 3> half_extents{0.5, 0.5, 0.5};  // m
  // Fitted: if mesh is not empty, the box is fitted to the mesh (expressed in the body frame,
  // the mesh's vertices after scale/up-axis are body-frame points) and the authored pose is
  // ignored; half_extents are grown by margin.
  std::string mesh{};
  ObbFitMethod fit = ObbFitMethod::kMinVolume;
  double margin = 0.0;                           // m
  bool terrain_contact = true;                   // its corners are tested against the height field
};

struct ForcePointDesc {
  std::string body{};
  std::string name{};
  std::string material = "default";
  std::array<double, 3> p_BP{0.0, 0.0, 0.0};     // m, in the body frame
};

// A mesh drawn with a body (not used for contact).
struct VisualDesc {
  std::string body{};
  std::string mesh{};
  std::array<double, 3> p_BV{0.0, 0.0, 0.0};      // mesh frame origin in the body frame, m
  std::array<double, 4> q_BV{1.0, 0.0, 0.0, 0.0}; // mesh frame orientation (w, x, y, z)
};

// Penalty and friction parameters of a material pair (Eqs 17-19 + regularised Coulomb).
struct ContactPairParams {
  double stiffness = 1.0e6;   // K, N/m (box-box: per contact; height field: per contact point)
  double damping = 1.0e3;     // C, N s/m
  double friction = 0.5;      // Coulomb coefficient mu
  // Regularisation velocity v_e, m/s: F_t = -mu F_n v_t / sqrt(|v_t|^2 + v_e^2). Below v_e friction
  // is a viscous damper mu F_n / v_e: an explicit integrator needs h mu g / v_e well below its
  // stability limit (RK4: 2.8), so at h = 1.3 ms keep v_e >= 0.01 m/s.
  double slip_velocity = 1.0e-2;
};

struct MaterialPairDesc {
  std::string a{};
  std::string b{};
  ContactPairParams params;
};

// Enables (collide = true) or disables contact between two bodies; later rules override
// earlier ones and the defaults.
struct PairRuleDesc {
  std::string body_a{};
  std::string body_b{};
  bool collide = false;
};

struct ContactDesc {
  std::vector<MeshDesc> meshes;
  std::vector<ContactBoxDesc> boxes;        // body boxes and static world boxes
  std::vector<ForcePointDesc> force_points;
  std::vector<VisualDesc> visuals;
  std::vector<std::string> materials;       // "default" is always defined
  ContactPairParams default_pair;           // for material pairs not listed
  std::vector<MaterialPairDesc> material_pairs;
  std::vector<PairRuleDesc> pair_rules;
  bool collide_joined_bodies = false;       // default for bodies joined by a joint
  std::string terrain_material = "default";

  bool empty() const { return boxes.empty() && force_points.empty(); }
};

}  // namespace hudsim::dsl
