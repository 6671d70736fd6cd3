// The only way the engine reaches the physics: load descriptions, apply controls, step, publish
// signals, expose poses for drawing. The semi-recursive solver implements it in physics/plugin/;
// tests use a trivial plugin.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "dsl/dsl_desc.h"
#include "engine/engine_controls.h"
#include "engine/engine_signals.h"

namespace hudsim::engine {

// Pose of one drawable body: position and unit quaternion (w, x, y, z), world frame, SI.
struct Pose {
  std::uint32_t body = 0;
  double position[3] = {0, 0, 0};
  double orientation[4] = {1, 0, 0, 0};
};

struct StepStatus {
  bool ok = true;
  std::string message;  // when !ok: what diverged, naming the body / joint / element involved
};

class PhysicsPlugin {
 public:
  virtual ~PhysicsPlugin() = default;
  virtual std::string_view name() const = 0;

  // Builds the model from typed descriptions (never from text). Throws std::runtime_error
  // with a clear message when the descriptions cannot be assembled.
  virtual void load(const dsl::MachineDesc& machine, const dsl::WorldDesc& world) = 0;
  // Registers every published signal on the bus (once, after load, before the bus is frozen).
  virtual void register_signals(SignalBus& bus) = 0;

  virtual void apply_controls(const Controls& controls) = 0;
  // Advances the state by h seconds. No heap allocation.
  virtual StepStatus step(double h) = 0;
  virtual void publish_signals(SignalBus& bus) const = 0;
  // Poses of the drawable bodies (out is resized once, then reused).
  virtual void poses(std::vector<Pose>& out) const = 0;

  virtual double time() const = 0;
  // Hash of the complete mutable state (bitwise), for determinism tests and replay checks.
  virtual std::uint64_t state_hash() const = 0;
};

}  // namespace hudsim::engine
