#include "physics/contact/contact_element.h"

#include <cmath>

namespace hudsim::physics::contact {
namespace {

std::vector<bool> static_flags(const ContactModel& m) {
  std::vector<bool> s;
  for (const BoxShape& b : m.boxes) s.push_back(b.body == kGround);
  return s;
}

// std::vector<bool> has no contiguous storage; hand the broadphase a plain array.
std::unique_ptr<bool[]> to_array(const std::vector<bool>& v) {
  auto a = std::make_unique<bool[]>(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) a[i] = v[i];
  return a;
}

}  // namespace

ContactElement::ContactElement(ContactModel model, std::shared_ptr<const HeightField> terrain, Broadphase::Kind kind)
    : model_(std::move(model)),
      terrain_(std::move(terrain)),
      broadphase_(std::span<const bool>(to_array(static_flags(model_)).get(), model_.boxes.size()), kind),
      world_(model_.boxes.size()),
      parked_(model_.boxes.size(), 0) {
  pairs_.reserve(16 * model_.boxes.size() + 64);
  for (std::size_t i = 0; i < model_.boxes.size(); ++i) {
    const BoxShape& s = model_.boxes[i];
    if (s.body.value < 0 || static_cast<std::size_t>(s.body.value) >= model_.body_count())
      throw ContactError("contact: box '" + s.name + "' has a body index out of range");
    if (s.body == kGround) {
      world_[i] = s.box_B;
      broadphase_.set_aabb(i, s.box_B.p, s.box_B.aabb_half());
    }
  }
}

bool ContactElement::body_ok(const ElementContext& ctx, BodyIndex b) {
  const BodyKinematics& k = ctx.bodies[static_cast<std::size_t>(b.value)];
  if (k.p_WBcm.allFinite() && k.R_WB.allFinite() && k.v_WO.allFinite() && k.w_WB.allFinite()) return true;
  if (last_.bad_body < 0) {
    last_.bad_body = b.value;
    last_.bad_time = ctx.t;
  }
  return false;
}

std::string ContactElement::failure() const {
  if (last_.bad_body < 0) return {};
  return "contact: body '" + model_.body_names[static_cast<std::size_t>(last_.bad_body)] +
         "' has a non-finite position, rotation or velocity at t = " + std::to_string(last_.bad_time) + " s";
}

void ContactElement::respond(const ElementContext& ctx, BodyIndex a, BodyIndex b, const Vec3& p, const Vec3& n,
                             double depth, const ContactPairParams& k, Loads& loads) {
  const auto velocity = [&](BodyIndex i) -> Vec3 {
    return i == kGround ? Vec3::Zero() : ctx.bodies[static_cast<std::size_t>(i.value)].point_velocity(p);
  };
  const Vec3 v_rel = velocity(b) - velocity(a);  // of B's material point at p relative to A's
  const double vn = v_rel.dot(n);
  const double f_n = k.stiffness * depth - k.damping * vn;  // K d + C ddot, ddot = -vn
  last_.max_depth = std::max(last_.max_depth, depth);  // (box-box: the penalty depth)
  last_.energy += 0.5 * k.stiffness * depth * depth;
  if (!(f_n > 0.0)) return;  // never pulls
  const Vec3 v_t = v_rel - vn * n;
  const Vec3 f_on_b = f_n * n - (k.friction * f_n / std::sqrt(v_t.squaredNorm() + k.slip_velocity * k.slip_velocity)) * v_t;
  loads.add_force_between(b, p, a, p, f_on_b);
}

void ContactElement::evaluate(const ElementContext& ctx, std::span<const double>, std::span<double>, Loads& loads) {
  const int growths = last_.pair_buffer_growths;
  last_ = Stats{};
  last_.pair_buffer_growths = growths;
  if (ctx.bodies.size() < model_.body_count()) {  // a wiring error: report the first missing body
    last_.bad_body = static_cast<int>(ctx.bodies.size());
    last_.bad_time = ctx.t;
    return;
  }

  // 1. World boxes and their AABB proxies.
  for (std::size_t i = 0; i < model_.boxes.size(); ++i) {
    const BoxShape& s = model_.boxes[i];
    if (s.body == kGround) continue;
    parked_[i] = !body_ok(ctx, s.body);
    if (parked_[i]) {  // park the proxy far away; the pairs of a bad body are skipped below
      world_[i] = Obb{Vec3::Constant(1e30), Mat3::Identity(), s.box_B.h};
      broadphase_.set_aabb(i, world_[i].p, Vec3::Zero());
      continue;
    }
    const BodyKinematics& k = ctx.bodies[static_cast<std::size_t>(s.body.value)];
    world_[i] = transform(s.box_B, k.p_WBcm, k.R_WB);
    broadphase_.set_aabb(i, world_[i].p, world_[i].aabb_half());
  }
  // 2. Broadphase (ODE space) -> candidate pairs.
  const std::size_t capacity = pairs_.capacity();
  broadphase_.collide(pairs_);
  if (pairs_.capacity() != capacity) ++last_.pair_buffer_growths;
  last_.candidate_pairs = static_cast<int>(pairs_.size());

  // 3. Filter, narrow phase (SAT), response.
  for (const auto& [i, j] : pairs_) {
    const BoxShape& sa = model_.boxes[static_cast<std::size_t>(i)];
    const BoxShape& sb = model_.boxes[static_cast<std::size_t>(j)];
    if (!model_.collides(sa.body, sb.body)) continue;
    if (parked_[static_cast<std::size_t>(i)] || parked_[static_cast<std::size_t>(j)]) continue;
    const Obb& a = world_[static_cast<std::size_t>(i)];
    const Obb& b = world_[static_cast<std::size_t>(j)];
    if (!sat_overlap(a, b)) continue;  // cheap early-out verdict first
    const BoxContact c = sat_collide(a, b);
    if (!c.overlap || !std::isfinite(c.depth) || !c.p.allFinite()) continue;
    ++last_.box_contacts;
    respond(ctx, sa.body, sb.body, c.p, c.n, c.penalty_depth, model_.params(sa.material, sb.material), loads);
  }

  // 4. Terrain: box corners and force points against the height field.
  if (!terrain_) return;
  const double top = terrain_->max_height();  // nothing above it can touch: no height query
  const auto terrain_point = [&](BodyIndex body, const Vec3& p_WP, int material) {
    if (!(p_WP.z() < top)) return;
    const double h = terrain_->height(p_WP.x(), p_WP.y());
    if (!(p_WP.z() < h)) return;
    const Vec3 n = terrain_->normal(p_WP.x(), p_WP.y());
    ++last_.terrain_contacts;
    // The terrain is body A (ground), the point's body B; n points out of the terrain.
    respond(ctx, kGround, body, p_WP, n, (h - p_WP.z()) * n.z(), model_.params(model_.terrain_material, material), loads);
  };
  for (std::size_t i = 0; i < model_.boxes.size(); ++i) {
    const BoxShape& s = model_.boxes[i];
    if (s.body == kGround || !s.terrain || parked_[i]) continue;
    if (!(world_[i].p.z() - world_[i].aabb_half().z() < top)) continue;
    for (int k = 0; k < 8; ++k) terrain_point(s.body, world_[i].corner(k), s.material);
  }
  for (const ForcePoint& f : model_.points) {
    if (!body_ok(ctx, f.body)) continue;
    terrain_point(f.body, ctx.bodies[static_cast<std::size_t>(f.body.value)].point_position(f.p_BcmP_B), f.material);
  }
}

void ContactElement::describe_signals(std::vector<ElementSignal>& out) const {
  out.push_back({"contact.pairs", "1", "candidate box pairs from the ODE broadphase"});
  out.push_back({"contact.active", "1", "box-box and terrain contact points with penetration"});
  out.push_back({"contact.max_depth", "m", "largest penetration depth"});
}

void ContactElement::write_signals(const ElementContext&, std::span<const double>, std::span<double> out) const {
  out[0] = last_.candidate_pairs;
  out[1] = last_.box_contacts + last_.terrain_contacts;
  out[2] = last_.max_depth;
}

}  // namespace hudsim::physics::contact
