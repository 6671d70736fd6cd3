// Compiles a mechanism description (dsl/desc_mechanism.h) into a Model. Throws
// std::invalid_argument with a message naming the entry (and its file:line:col when known).
#pragma once

#include "dsl/desc_mechanism.h"
#include "physics/multibody/mb_model.h"

namespace hudsim::physics {

Model build_model(const dsl::MechanismDesc& desc);

}  // namespace hudsim::physics
