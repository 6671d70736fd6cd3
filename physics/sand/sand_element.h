// The sand field as one force element (physics/physics_element.h): the world's deformable sand,
// the particles digging makes, and the tool that digs them (DESIGN.md, physics "Sand").
//
// Per step, in the solver's order:
//   begin_step  the particles take the step h at the start-of-step tool pose (sand_particles.h);
//               their force on the tool over the step is kept (equal and opposite impulse)
//   evaluate    (every stage) the particles' wrench on the tool, and the field's cutting and
//               bearing resistance at the stage's tool pose (sand_digging.h)
//   end_step    the field's sand inside the tool becomes particles (cut), particles at rest sleep
//               in the tool or merge into the field, one relaxation pass to the angle of repose,
//               the mass balance (sand_sensing.h), checked every step
// Model (SandModel, immutable), state (FieldState, ParticleState, DigState, ScaleState) and the
// work arrays (ParticleWorkspace, allocated once for the particle cap) are separate members; a
// step never allocates. Nothing iterates an unordered container: same inputs, same bits.
// A world without a tool or with the tool clear of the sand costs about a microsecond a step.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "physics/sand/sand_digging.h"
#include "physics/sand/sand_field.h"
#include "physics/sand/sand_model.h"
#include "physics/sand/sand_particles.h"
#include "physics/sand/sand_sensing.h"

namespace hudsim::physics::sand {

class SandElement final : public ForceElement {
 public:
  SandElement(SandModel model, FieldState field, std::string name = "sand");

  std::string_view name() const override { return name_; }
  void begin_step(const ElementContext& ctx, double h, std::span<double> x) override;
  void evaluate(const ElementContext& ctx, std::span<const double> x, std::span<double> xdot, Loads& loads) override;
  void end_step(const ElementContext& ctx, double h, std::span<double> x) override;
  std::string_view step_failure() const override { return failure_; }
  void describe_signals(std::vector<ElementSignal>& out) const override;
  void write_signals(const ElementContext& ctx, std::span<const double> x, std::span<double> out) const override;

  // The loader scale (optional, sand_scale.h): set once at assembly; updated after every step from
  // the machine's element signals (the cylinders' pressures) and the boom's angle and rate;
  // writes the shown estimate and the status to `out` (this element's signals 9 and 10).
  void set_scale(ScaleModel scale) { scale_model_ = std::move(scale); }
  void update_scale(const ElementContext& ctx, std::span<const double> signals, std::span<double> out);
  // The operator's zero: the next lift through the weighing window is the empty calibration.
  void zero_scale() { request_zero(scale_); }
  const ScaleModel& scale_model() const { return scale_model_; }

  const SandModel& model() const { return model_; }
  const FieldState& field() const { return field_; }
  const ParticleState& particles() const { return particles_; }
  const DigState& dig() const { return dig_; }
  const ScaleState& scale() const { return scale_; }
  // The mass balance in quanta (exact; totals().balanced() always holds), and from scratch.
  SandTotals totals() const { return totals_; }
  SandTotals recount() const { return recount_totals(model_, field_, particles_, dig_, initial_); }
  // A hash of the whole sand state (cells, particles, reservoir), for determinism tests.
  std::uint64_t state_hash() const;
  static constexpr int kSignalCount = 10;  // describe_signals() publishes these many

  // Test access: adds a particle (e.g. dropping sand on the field); false at the cap.
  bool add_particle(const Vec3& p, const Vec3& v) {
    if (static_cast<int>(particles_.size()) >= model_.particle_cap) return false;
    spawn_particle(particles_, p, v, model_.particle_quanta);
    particles_.in_tool.back() = 0;
    initial_ += model_.particle_quanta;
    totals_ = count_totals(model_, field_, particles_, dig_, initial_);
    return true;
  }

 private:
  const BodyKinematics* tool(const ElementContext& ctx) const {
    return model_.tool.present ? &ctx.bodies[static_cast<std::size_t>(model_.tool.body.value)] : nullptr;
  }
  void fail(const char* what, double t);

  std::string name_;
  SandModel model_;
  FieldState field_;
  ParticleState particles_;
  ParticleWorkspace ws_;
  DigState dig_;
  ToolLoad load_;
  ScaleModel scale_model_;
  ScaleState scale_;
  Quanta initial_ = 0;
  SandTotals totals_;
  std::string failure_;
};

// A field with no tool, on the world's own terrain (benchmarks, tests of the field and the
// particles); `source` names the world in messages.
std::unique_ptr<SandElement> make_free_field(const dsl::WorldDesc& w, double h, const std::string& source);
// One step h of a free field ending at time t: begin_step (the particles) and end_step (settling,
// relaxation, the balance), with no multibody around it.
void step_free_field(SandElement& e, double t, double h);

}  // namespace hudsim::physics::sand
