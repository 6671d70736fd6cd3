// The engine's PhysicsPlugin over the semi-recursive solver (the one adapter between engine/ and
// physics/). Today it assembles the mechanism part of a machine; the hydraulic, vehicle and contact
// elements join it with the tractor, and until then a machine that declares them is refused with a
// clear message rather than run without them.
#pragma once

#include <memory>
#include <vector>

#include "engine/engine_plugin.h"
#include "physics/physics.h"

namespace hudsim::physics {

class MechanismPlugin final : public engine::PhysicsPlugin {
 public:
  std::string_view name() const override { return "semi-recursive multibody"; }
  void load(const dsl::MachineDesc& machine, const dsl::WorldDesc& world) override;
  // Per one-coordinate joint: joint.<name>.position (rad or m) and .velocity; mechanism.energy (J)
  // and mechanism.closure_error (m, the norm of Phi).
  void register_signals(engine::SignalBus& bus) override;
  void apply_controls(const engine::Controls& controls) override;
  engine::StepStatus step(double h) override;
  void publish_signals(engine::SignalBus& bus) const override;
  void poses(std::vector<engine::Pose>& out) const override;
  double time() const override { return state_.t; }
  std::uint64_t state_hash() const override;

  const Model& model() const { return *model_; }
  const State& state() const { return state_; }

 private:
  struct Published {
    engine::SignalId id;
    int index = 0;       // into State::q or State::v
    bool velocity = false;
  };
  std::unique_ptr<Model> model_;
  State state_;
  mutable Workspace ws_;  // scratch: kinematics for poses and energy are recomputed on demand
  std::vector<Published> published_;
  engine::SignalId energy_, closure_;
};

}  // namespace hudsim::physics
