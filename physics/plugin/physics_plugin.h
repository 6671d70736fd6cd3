// The engine's PhysicsPlugin over the physics core (the one adapter between engine/ and physics/):
// it assembles the whole machine a machine file declares (physics/machine/machine.h) against the
// world file, copies the driver's controls in, steps, and publishes the element signals, the
// machine's sensors and the mechanism's joint coordinates on the signal bus.
#pragma once

#include <memory>
#include <vector>

#include "engine/engine_plugin.h"
#include "physics/machine/machine.h"
#include "physics/physics.h"

namespace hudsim::physics {

class MachinePlugin final : public engine::PhysicsPlugin {
 public:
  std::string_view name() const override { return "semi-recursive-multibody"; }  // one word: recordings store it as a token
  void load(const dsl::MachineDesc& machine, const dsl::WorldDesc& world) override;
  // Signals: per one-coordinate joint joint.<name>.position (rad or m) and .velocity;
  // mechanism.energy (J), mechanism.closure_error (m); every element signal as <element>.<signal>;
  // every sensor of the machine's catalogue under its own name.
  void register_signals(engine::SignalBus& bus) override;
  void apply_controls(const engine::Controls& controls) override;
  engine::StepStatus step(double h) override;
  void publish_signals(engine::SignalBus& bus) const override;
  void poses(std::vector<engine::Pose>& out) const override;
  double time() const override { return machine_->state.t; }
  std::uint64_t state_hash() const override;

  const Machine& machine() const { return *machine_; }
  Machine& machine() { return *machine_; }
  const Model& model() const { return machine_->model; }
  const State& state() const { return machine_->state; }

 private:
  struct Published {
    engine::SignalId id;
    int index = 0;  // into State::q / State::v, or Machine::signal_values
    enum Kind { kPosition, kVelocity, kElement, kSensor } kind = kPosition;
  };
  std::unique_ptr<Machine> machine_;
  std::vector<Published> published_;
  engine::SignalId energy_, closure_;
  int gear_min_ = 0, gear_max_ = 0;
};

}  // namespace hudsim::physics
