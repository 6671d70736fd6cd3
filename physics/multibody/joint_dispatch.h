// Calls the joint type's implementation (joint_<type>.h) for a runtime joint type.
#pragma once

#include "physics/multibody/joint_cylindrical.h"
#include "physics/multibody/joint_fixed.h"
#include "physics/multibody/joint_floating.h"
#include "physics/multibody/joint_planar.h"
#include "physics/multibody/joint_prismatic.h"
#include "physics/multibody/joint_revolute.h"
#include "physics/multibody/joint_spherical.h"
#include "physics/multibody/joint_universal.h"
#include "physics/multibody/mb_model.h"

namespace hudsim::physics::joint {

template <class Fn>
inline decltype(auto) dispatch(JointType t, Fn&& fn) {
  switch (t) {
    case JointType::kRevolute: return fn(Revolute{});
    case JointType::kPrismatic: return fn(Prismatic{});
    case JointType::kCylindrical: return fn(Cylindrical{});
    case JointType::kUniversal: return fn(Universal{});
    case JointType::kSpherical: return fn(Spherical{});
    case JointType::kPlanar: return fn(Planar{});
    case JointType::kFixed: return fn(Fixed{});
    case JointType::kFloating: return fn(Floating{});
  }
  return fn(Fixed{});
}

}  // namespace hudsim::physics::joint
