#include "physics/sand/sand_element.h"

#include <fmt/format.h>

#include <cstring>

namespace hudsim::physics::sand {

SandElement::SandElement(SandModel model, FieldState field, std::string name)
    : name_(std::move(name)), model_(std::move(model)), field_(std::move(field)) {
  particles_ = make_particle_state(model_);
  ws_ = make_particle_workspace(model_);
  initial_ = field_.total;
  totals_ = count_totals(model_, field_, particles_, dig_, initial_);
  failure_.reserve(256);
}

void SandElement::fail(const char* what, double t) {
  failure_ = fmt::format("sand: {} at t = {:.4f} s", what, t);
}

void SandElement::begin_step(const ElementContext& ctx, double h, std::span<double>) {
  failure_.clear();
  if (!step_particles(model_, field_, tool(ctx), h, particles_, ws_, load_)) fail("a particle's state is not finite", ctx.t);
}

void SandElement::evaluate(const ElementContext& ctx, std::span<const double>, std::span<double>, Loads& loads) {
  const BodyKinematics* k = tool(ctx);
  if (!k) return;
  if (particles_.size()) {
    loads.add_force_at(model_.tool.body, load_.f_W, Vec3::Zero());
    loads.add_torque(model_.tool.body, load_.n_O_W);
  }
  dig_forces(model_, field_, *k, loads);
}

void SandElement::end_step(const ElementContext& ctx, double, std::span<double>) {
  const BodyKinematics* k = tool(ctx);
  if (k) cut_field(model_, field_, *k, particles_, ws_, dig_);
  settle_particles(model_, field_, k, particles_);
  relax_field(model_, field_);
  totals_ = count_totals(model_, field_, particles_, dig_, initial_);
  if (!totals_.balanced()) fail("the sand mass balance does not close", ctx.t);
#ifndef NDEBUG
  const SandTotals full = recount();
  if (!full.balanced() || full.initial != initial_) fail("the sand recount differs from the running sums", ctx.t);
#endif
}

void SandElement::describe_signals(std::vector<ElementSignal>& out) const {
  const std::string b = name_ + ".";
  out.push_back({b + "initial", "kg", "sand in the world at the start (exact, sand_sensing.h)"});
  out.push_back({b + "in_field", "kg", "the piles' own sand still in the field"});
  out.push_back({b + "in_bucket", "kg", "sand in the bucket: particles in its inner volume and its cut reservoir"});
  out.push_back({b + "in_particles", "kg", "sand in particles outside the bucket (in flight, sliding)"});
  out.push_back({b + "moved", "kg", "sand come to rest in the delivery zone"});
  out.push_back({b + "spilled", "kg", "sand come to rest outside the delivery zone"});
  out.push_back({b + "particles", "1", "particles alive"});
  out.push_back({b + "capped", "1", "particle spawns refused at the particle cap (the sand stayed in the field)"});
  out.push_back({b + "bucket_mass", "kg", "the bucket's true payload (the mass sensor)"});
  out.push_back({b + "bucket_mass_estimate", "kg",
                 "the loader scale's latest weighing: lifted through the window, less the empty calibration lift (sand_scale.h)"});
  out.push_back({b + "bucket_scale_status", "1",
                 "the loader scale: 0 awaiting the empty calibration lift, 1 calibrated (no weighing yet), 2 fresh weighing, "
                 "3 weighing held from an earlier lift"});
}

void SandElement::write_signals(const ElementContext&, std::span<const double>, std::span<double> out) const {
  const SandTotals& t = totals_;
  out[0] = t.kg(t.initial);
  out[1] = t.kg(t.in_field);
  out[2] = t.kg(t.in_bucket);
  out[3] = t.kg(t.in_particles);
  out[4] = t.kg(t.moved);
  out[5] = t.kg(t.spilled);
  out[6] = static_cast<double>(t.particles);
  out[7] = static_cast<double>(t.capped);
  out[8] = t.kg(t.in_bucket);
  out[9] = scale_.estimate;
  out[10] = static_cast<double>(scale_.status());
}

void SandElement::update_scale(const ElementContext& ctx, std::span<const double> signals, std::span<double> out) {
  if (!scale_model_.present) return;
  sand::update_scale(scale_model_, ctx.bodies, ctx.z, ctx.zdot, signals, scale_);
  out[0] = scale_.estimate;
  out[1] = static_cast<double>(scale_.status());
}

std::uint64_t SandElement::state_hash() const {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](const void* p, std::size_t n) {
    const unsigned char* c = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ c[i]) * 1099511628211ull;
  };
  mix(field_.q.data(), field_.q.size() * sizeof(std::int32_t));
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    mix(particles_.p[i].data(), 3 * sizeof(double));
    mix(particles_.v[i].data(), 3 * sizeof(double));
    mix(&particles_.q[i], sizeof(std::int32_t));
  }
  mix(&dig_.reservoir, sizeof(dig_.reservoir));
  return h;
}

std::unique_ptr<SandElement> make_free_field(const dsl::WorldDesc& w, double h, const std::string& source) {
  std::shared_ptr<const vehicle::Terrain> terrain(vehicle::make_terrain(w.terrain));
  SandModel m = make_sand_model(w.sand, w, nullptr, BodyIndex{}, Vec3::Zero(), h, std::move(terrain));
  FieldState f = make_field_state(m, w.sand, source);
  return std::make_unique<SandElement>(std::move(m), std::move(f));
}

void step_free_field(SandElement& e, double t, double h) {
  ElementContext ctx;
  ctx.t = t;
  e.begin_step(ctx, h, {});
  e.end_step(ctx, h, {});
}

}  // namespace hudsim::physics::sand
