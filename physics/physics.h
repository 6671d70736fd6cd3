// The physics core's public header: Model, State and step of the semi-recursive multibody solver
// with its force elements. A plain library: it never includes engine/.
#pragma once

#include "physics/physics_build_error.h"
#include "physics/physics_element.h"
#include "physics/hydraulics/hydraulic_circuit.h"
#include "physics/multibody/mb_assembly.h"
#include "physics/multibody/mb_build.h"
#include "physics/multibody/mb_dynamics.h"
#include "physics/multibody/mb_examples.h"
#include "physics/multibody/mb_kinematics.h"
#include "physics/multibody/mb_loop_closure.h"
#include "physics/multibody/mb_mass_matrix.h"
#include "physics/multibody/mb_model.h"
#include "physics/multibody/mb_state.h"
#include "physics/multibody/mb_step.h"
#include "physics/contact/contact.h"
#include "physics/sensors/sensor_set.h"
#include "physics/vehicle/vehicle_element.h"
#include "physics/vehicle/vehicle_lugre.h"
#include "physics/vehicle/vehicle_terrain.h"
#include "physics/machine/machine.h"
