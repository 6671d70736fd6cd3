// Where the machine starts: the world's `start` and the terrain under it.
//
// A machine file places its floating base over flat ground at z = 0 (tractor.machine: the chassis at
// 0.77 m over the rear axle's ground point, the tires just touching). On a hillside that pose would
// start the tires buried on one side and in the air on the other. So the assembly turns the base
// about the vertical through the machine's ground origin to the start heading, moves that origin to
// the start point (x, y), and tilts it onto the terrain there: onto the plane fitted to the terrain's
// heights at (x, y) and at +-1.5 m along x and +-1.0 m along y (about a tractor's half wheelbase and
// half track; least squares on the cross, so a saddle's twist averages out). The tilt is the
// smallest rotation taking z to the plane's normal, about the ground point, so the tires keep their
// authored contact with the plane. With the default start on flat ground at z = 0 nothing changes,
// bit for bit.
#pragma once

#include "dsl/desc_world.h"
#include "physics/multibody/mb_model.h"
#include "physics/multibody/mb_state.h"
#include "physics/vehicle/vehicle_terrain.h"

namespace hudsim::physics {

// Moves each floating joint on the ground to the start on the terrain; returns whether any moved.
bool place_machine(const Model& m, State& s, const dsl::StartDesc& start, const vehicle::Terrain& terrain);

}  // namespace hudsim::physics
