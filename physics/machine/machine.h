// One machine assembled from its description and the world it stands in (DESIGN.md section 5.1):
// the multibody model with every force element the machine file declares, the shared ground, the
// control map and the published signals. `assemble_machine` reads in the order of the machine
// file; nothing here names a machine or its parts: the tractor and any other machine differ only
// in content.
//
// Element order (the order of evaluation within every stage): vehicle (writes the engine speed to
// the coupling), sand (the world's sand field, dug by the machine's `bucket`), hydraulics (its
// pump reads the engine speed and loads the engine), servos, contact. The sand's payload estimate
// reads the cylinders' pressure signals after every step (update_signals). Signals of element E are published as "<E>.<signal>" unless they start with "<E>."
// already (vehicle.engine.speed, vehicle.speed, hydraulics.lift_a.pressure, contact.max_depth,
// servo.steer.target).
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "dsl/dsl_desc.h"
#include "physics/contact/contact_element.h"
#include "physics/hydraulics/hydraulic_circuit.h"
#include "physics/machine/control_map.h"
#include "physics/machine/joint_servo.h"
#include "physics/multibody/mb_model.h"
#include "physics/multibody/mb_state.h"
#include "physics/sand/sand.h"
#include "physics/sensors/sensor_set.h"
#include "physics/vehicle/vehicle_element.h"
#include "physics/vehicle/vehicle_terrain.h"

namespace hudsim::physics {

// A description that cannot be assembled; what() names the file (and line:col where known).
class MachineError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Machine {
  std::string name;
  std::string source_file;
  std::shared_ptr<const vehicle::Terrain> terrain;  // the world's rigid ground (tires and contact)
  Model model;                                      // mechanism + elements
  State state;
  Workspace ws;                                     // ws.inputs: what the actuators read this step
  ControlMap controls;
  ActuatorInputs driver;                            // the driver's controls (before the control map)

  std::shared_ptr<vehicle::VehicleElement> vehicle;       // null without a vehicle section
  std::shared_ptr<hydraulics::HydraulicCircuit> hydraulics;
  std::shared_ptr<contact::ContactElement> contact;
  std::vector<std::shared_ptr<JointServo>> servos;
  std::shared_ptr<sand::SandElement> sand;                // the world's sand field (null without one)
  std::size_t sand_signal_start = 0;                      // its first signal in `signals`
  std::vector<contact::VisualShape> visuals;              // meshes drawn with the bodies (assimp)

  // Element signals ("<element>.<signal>", SI), in element order; values after update_signals().
  std::vector<ElementSignal> signals;
  std::vector<double> signal_values;
  std::vector<std::size_t> signal_start;  // (nelement + 1)

  // The machine's sensors (content: `sensors { sensor ... { measure ... } }`), sampled after every
  // step from the kinematics and the element signals; values in SI, catalogue order.
  std::unique_ptr<SensorSet> sensors;
  dsl::SensorCatalogue sensors_desc;  // units and docs of the sensors

  int find_signal(std::string_view name) const;  // -1 if none
};

// Builds the machine; throws MachineError with the file, line and column of the offending entry.
// The loops are assembled (Phi = 0) before it returns; the state is at t = 0.
std::unique_ptr<Machine> assemble_machine(const dsl::MachineDesc& machine, const dsl::WorldDesc& world);

// Builds the machine as assemble_machine does, with every check of it, and drops it: the build
// check of hudlint and the programs (tools/content_check.cpp). The machine is never stepped, so an
// open tree gets only the kinematics part of the solver's workspace (make_kinematics_workspace).
void check_machine(const dsl::MachineDesc& machine, const dsl::WorldDesc& world);

// Builds what a world file alone describes (the terrain with its height map, the sand field with
// its piles) and throws as assemble_machine does: the check of a lone world file.
void check_world(const dsl::WorldDesc& world);

// Sets the driver's controls (copied; the control map applies them at the next step).
void set_driver_controls(Machine& m, const ActuatorInputs& driver);
// One step of h = model.h: control map, multibody step with all elements, then the element signals
// and the sensors' samples. Never throws or allocates.
Status step_machine(Machine& m);
// A one-line message for a failed step, naming the element, joint or body (allocates).
std::string describe_failure(const Machine& m, const Status& s);
// Recomputes the kinematics at the current state and the element signals (step_machine does it).
void update_signals(Machine& m);
// The inputs the sensors read at the current state (after update_signals).
SensorInputs sensor_inputs(const Machine& m);

}  // namespace hudsim::physics
