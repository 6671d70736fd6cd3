#include "physics/contact/contact_model.h"

#include <Eigen/Geometry>
#include <cmath>
#include <map>

namespace hudsim::physics::contact {
namespace {

bool is_ground_name(const std::string& s, const ContactBodies& bodies) {
  return s.empty() || s == "ground" || s == "world" || (!bodies.names.empty() && s == bodies.names[0]);
}

BodyIndex find_body(const std::string& name, const ContactBodies& bodies, const std::string& what) {
  if (is_ground_name(name, bodies)) return kGround;
  for (std::size_t i = 0; i < bodies.names.size(); ++i)
    if (bodies.names[i] == name) return BodyIndex{static_cast<std::int32_t>(i)};
  std::string known;
  for (std::size_t i = 1; i < bodies.names.size(); ++i) known += (i > 1 ? ", " : "") + bodies.names[i];
  throw ContactModelError(what + ": unknown body '" + name + "' (bodies: " + known + ")");
}

int find_material(const std::string& name, const std::vector<std::string>& materials, const std::string& what) {
  for (std::size_t i = 0; i < materials.size(); ++i)
    if (materials[i] == name) return static_cast<int>(i);
  throw ContactModelError(what + ": unknown material '" + name + "'");
}

Vec3 to_vec(const std::array<double, 3>& a) { return Vec3(a[0], a[1], a[2]); }

Vec3 body_com(BodyIndex b, const ContactBodies& bodies) {
  const auto i = static_cast<std::size_t>(b.value);
  return i < bodies.p_BoBcm_B.size() ? bodies.p_BoBcm_B[i] : Vec3::Zero();
}

}  // namespace

std::string check_params(const ContactPairParams& p) {
  if (!(std::isfinite(p.stiffness) && p.stiffness > 0.0)) return "stiffness must be finite and > 0";
  if (!(std::isfinite(p.damping) && p.damping >= 0.0)) return "damping must be finite and >= 0";
  if (!(std::isfinite(p.friction) && p.friction >= 0.0)) return "friction must be finite and >= 0";
  if (!(std::isfinite(p.slip_velocity) && p.slip_velocity > 0.0)) return "slip_velocity must be finite and > 0";
  return {};
}

ContactModel compile_contact(const dsl::ContactDesc& desc, const ContactBodies& bodies, const std::filesystem::path& base_dir) {
  ContactModel m;
  m.body_names = bodies.names.empty() ? std::vector<std::string>{"ground"} : bodies.names;
  const std::size_t nb = m.body_names.size();
  if (!bodies.p_BoBcm_B.empty() && bodies.p_BoBcm_B.size() != nb)
    throw ContactModelError("contact bodies: " + std::to_string(bodies.p_BoBcm_B.size()) + " centres of mass for " +
                            std::to_string(nb) + " bodies");

  // Materials and pair parameters.
  m.materials.push_back("default");
  for (const std::string& s : desc.materials)
    if (s != "default") {
      for (const std::string& t : m.materials)
        if (t == s) throw ContactModelError("material '" + s + "' is declared twice");
      m.materials.push_back(s);
    }
  if (std::string e = check_params(desc.default_pair); !e.empty()) throw ContactModelError("default material pair: " + e);
  const std::size_t nm = m.materials.size();
  m.pair_params.assign(nm * nm, desc.default_pair);
  for (const auto& mp : desc.material_pairs) {
    const std::string what = "material pair (" + mp.a + ", " + mp.b + ")";
    const int a = find_material(mp.a, m.materials, what), b = find_material(mp.b, m.materials, what);
    if (std::string e = check_params(mp.params); !e.empty()) throw ContactModelError(what + ": " + e);
    m.pair_params[static_cast<std::size_t>(a) * nm + b] = mp.params;
    m.pair_params[static_cast<std::size_t>(b) * nm + a] = mp.params;
  }
  m.terrain_material = find_material(desc.terrain_material, m.materials, "terrain");

  // Meshes used by fitted boxes, loaded once each.
  std::map<std::string, std::shared_ptr<const Mesh>> meshes;
  auto mesh_named = [&](const std::string& name, const std::string& what) -> std::shared_ptr<const Mesh> {
    if (auto it = meshes.find(name); it != meshes.end()) return it->second;
    for (const dsl::MeshDesc& md : desc.meshes)
      if (md.name == name) {
        std::filesystem::path p = md.file;
        if (p.is_relative() && !base_dir.empty()) p = base_dir / p;
        auto mesh = std::make_shared<const Mesh>(load_mesh(p, MeshImport{md.scale, md.up_axis}));
        return meshes.emplace(name, std::move(mesh)).first->second;
      }
    throw ContactModelError(what + ": unknown mesh '" + name + "'");
  };

  // Boxes.
  for (std::size_t k = 0; k < desc.boxes.size(); ++k) {
    const dsl::ContactBoxDesc& bd = desc.boxes[k];
    BoxShape s;
    s.name = bd.name.empty() ? "box #" + std::to_string(k + 1) : bd.name;
    const std::string what = "collision box '" + s.name + "'";
    s.body = find_body(bd.body, bodies, what);
    s.material = find_material(bd.material, m.materials, what);
    s.terrain = bd.terrain_contact;
    if (!(std::isfinite(bd.margin) && bd.margin >= 0.0)) throw ContactModelError(what + ": margin must be finite and >= 0");
    const Vec3 com = body_com(s.body, bodies);
    if (!bd.mesh.empty()) {
      const Mesh& mesh = *mesh_named(bd.mesh, what);
      s.box_B = fit_obb(mesh.vertices, mesh.triangles, bd.fit == dsl::ObbFitMethod::kPca ? ObbFit::kPca : ObbFit::kMinVolume);
      s.box_B.h.array() += bd.margin;
    } else {
      const Eigen::Quaterniond q(bd.q_BC[0], bd.q_BC[1], bd.q_BC[2], bd.q_BC[3]);
      if (!(std::abs(q.norm() - 1.0) < 1e-6)) throw ContactModelError(what + ": orientation quaternion is not of unit length");
      s.box_B.p = to_vec(bd.p_BC);
      s.box_B.R = q.normalized().toRotationMatrix();
      s.box_B.h = to_vec(bd.half_extents).array() + bd.margin;
    }
    if (s.body != kGround) s.box_B.p -= com;  // body frame -> centre-of-mass frame
    if (!s.box_B.p.allFinite() || !s.box_B.h.allFinite() || !(s.box_B.h.minCoeff() > 0.0))
      throw ContactModelError(what + ": half extents must be finite and > 0, centre finite");
    m.boxes.push_back(std::move(s));
  }

  // Force points.
  for (std::size_t k = 0; k < desc.force_points.size(); ++k) {
    const dsl::ForcePointDesc& fd = desc.force_points[k];
    ForcePoint f;
    f.name = fd.name.empty() ? "force point #" + std::to_string(k + 1) : fd.name;
    const std::string what = "force point '" + f.name + "'";
    f.body = find_body(fd.body, bodies, what);
    if (f.body == kGround) throw ContactModelError(what + ": must belong to a moving body");
    f.material = find_material(fd.material, m.materials, what);
    f.p_BcmP_B = to_vec(fd.p_BP) - body_com(f.body, bodies);
    if (!f.p_BcmP_B.allFinite()) throw ContactModelError(what + ": position is not finite");
    m.points.push_back(std::move(f));
  }

  // Visuals.
  for (std::size_t k = 0; k < desc.visuals.size(); ++k) {
    const dsl::VisualDesc& vd = desc.visuals[k];
    const std::string what = "visual #" + std::to_string(k + 1) + " (mesh '" + vd.mesh + "')";
    VisualShape v;
    v.body = find_body(vd.body, bodies, what);
    v.mesh = mesh_named(vd.mesh, what);
    const Eigen::Quaterniond q(vd.q_BV[0], vd.q_BV[1], vd.q_BV[2], vd.q_BV[3]);
    if (!(std::abs(q.norm() - 1.0) < 1e-6)) throw ContactModelError(what + ": orientation quaternion is not of unit length");
    v.p_BV = to_vec(vd.p_BV);  // the drawing keeps the author's body frame
    v.R_BV = q.normalized().toRotationMatrix();
    m.visuals.push_back(std::move(v));
  }

  // Filter table.
  m.collide.assign(nb * nb, 1);
  for (std::size_t i = 0; i < nb; ++i) m.collide[i * nb + i] = 0;  // inside one body; ground-ground
  for (const auto& [a, b] : bodies.joined) {
    if (!a.valid() || !b.valid() || static_cast<std::size_t>(a.value) >= nb || static_cast<std::size_t>(b.value) >= nb)
      throw ContactModelError("joined body pair has an index out of range");
    m.set_collide(a, b, desc.collide_joined_bodies);
  }
  for (const dsl::PairRuleDesc& r : desc.pair_rules) {
    const std::string what = "pair rule (" + r.body_a + ", " + r.body_b + ")";
    const bool all_a = r.body_a == "*", all_b = r.body_b == "*";
    const BodyIndex a = all_a ? kGround : find_body(r.body_a, bodies, what);
    const BodyIndex b = all_b ? kGround : find_body(r.body_b, bodies, what);
    for (std::size_t i = 0; i < nb; ++i)
      for (std::size_t j = 0; j < nb; ++j) {
        if (i == j) continue;  // a body never collides with itself
        const bool match = ((all_a || static_cast<std::int32_t>(i) == a.value) && (all_b || static_cast<std::int32_t>(j) == b.value));
        if (match) m.set_collide(BodyIndex{static_cast<std::int32_t>(i)}, BodyIndex{static_cast<std::int32_t>(j)}, r.collide);
      }
  }
  return m;
}

}  // namespace hudsim::physics::contact
