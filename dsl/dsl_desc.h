// Typed descriptions: what content text turns into after parsing and checking (SI units inside).
// physics/ and hud/ read these plain structs and never parse text. Each domain owns its header.
#pragma once

#include "dsl/desc_bucket.h"
#include "dsl/desc_contact.h"
#include "dsl/desc_controls.h"
#include "dsl/desc_hud.h"
#include "dsl/desc_hydraulics.h"
#include "dsl/desc_input_map.h"
#include "dsl/desc_mechanism.h"
#include "dsl/desc_scenario.h"
#include "dsl/desc_sensors.h"
#include "dsl/desc_vehicle.h"
#include "dsl/desc_world.h"
#include "dsl/desc_batch.h"

namespace hudsim::dsl {

// A machine file (`hudsim 1 machine`): a mechanism plus the machine's force systems and sensors.
struct MachineDesc {
  std::string name;
  std::string source_file;
  MechanismDesc mechanism;
  HydraulicsDesc hydraulics;
  VehicleDesc vehicle;
  ContactDesc contact;
  ControlsDesc controls;   // joint servos and the control map (schema_controls.cpp)
  SensorCatalogue sensors;  // the signals the machine publishes (schema_sensors.cpp)
  BucketDesc bucket;        // the tool that digs the world's sand (schema_bucket.cpp)
};

}  // namespace hudsim::dsl
