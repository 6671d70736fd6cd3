// The deformable sand field (physics/sand): the public header. See sand_element.h for the step,
// sand_sensing.h for the exact mass balance and its signals.
#pragma once

#include "physics/sand/sand_element.h"
