// Typed description of bodies, joints (incl. cut joints), springs, torques, gravity, integrator, loop closure, step.
// Plain data in SI units, filled by the mechanism schema loader in dsl/ (or by C++ code directly) and
// compiled into a physics::Model by physics::build_model().
//
// Frames: every body has a body frame B (its own origin and axes; the centre of mass is given in it).
// A joint connects a frame F fixed on the parent body to a frame M fixed on the child body; the joint
// coordinates describe the pose of M relative to F (see physics/NOTATION.md for each joint type's axes).
#pragma once

#include <array>
#include <string>
#include <vector>

namespace hudsim::dsl {

using Vec3d = std::array<double, 3>;
using Mat3d = std::array<double, 9>;  // row-major 3x3
using Quatd = std::array<double, 4>;  // Euler parameters (e0, e1, e2, e3), e0 = scalar part

inline constexpr Mat3d kIdentity3{1, 0, 0, 0, 1, 0, 0, 0, 1};
inline constexpr Quatd kIdentityQuat{1, 0, 0, 0};

// Source location of an entry (for messages that point at the text; 0 = unknown).
struct SourceRef {
  std::string file;
  int line = 0;
  int column = 0;
};

struct BodyDesc {
  std::string name;
  double mass = 0.0;                 // kg
  Vec3d com{0, 0, 0};                // centre of mass in the body frame, m
  Mat3d inertia{0, 0, 0, 0, 0, 0, 0, 0, 0};  // about the centre of mass, body axes, kg m^2
  SourceRef where;
};

enum class JointType { kRevolute, kPrismatic, kCylindrical, kUniversal, kSpherical, kPlanar, kFixed, kFloating };

// A frame fixed on a body: origin and orientation in the body frame.
struct FrameDesc {
  Vec3d position{0, 0, 0};
  Quatd orientation = kIdentityQuat;
};

struct JointDesc {
  std::string name;
  JointType type = JointType::kRevolute;
  std::string parent;  // body name, "ground" (or empty) for the ground
  std::string child;   // body name
  FrameDesc frame_on_parent;  // F
  FrameDesc frame_on_child;   // M
  // Initial position coordinates and velocities, in the joint's own coordinates (empty = zero / identity).
  //   revolute: angle about F's z;  prismatic: displacement along F's z;  cylindrical: (d, angle);
  //   universal: (angle about F's x, angle about the intermediate y);  spherical: Euler parameters
  //   (4) with angular velocity in F (3);  planar: (x, y, angle about z);  floating: position (3) +
  //   Euler parameters (4) with velocity (3, in F) + angular velocity (3, in F);  fixed: none.
  std::vector<double> initial_position;
  std::vector<double> initial_velocity;
  // Cut joints contribute loop-closure equations instead of tree coordinates.
  bool cut = false;
  // Kept at its initial value by the initial assembly (position solve) of closed loops.
  bool locked_for_assembly = false;
  SourceRef where;
};

struct SpringDesc {
  std::string name;
  std::string body_a, body_b;   // "ground" allowed
  Vec3d point_a{0, 0, 0};       // in body a's frame
  Vec3d point_b{0, 0, 0};       // in body b's frame
  double stiffness = 0.0;       // N/m
  double damping = 0.0;         // N s/m
  double rest_length = 0.0;     // m
  SourceRef where;
};

// A constant generalized force on one coordinate of a tree joint (a motor torque on a revolute, a force on a prismatic).
struct JointForceDesc {
  std::string name;
  std::string joint;
  int coordinate = 0;
  double value = 0.0;  // N m or N
  SourceRef where;
};

// A constant force (world axes) at a body point, or a constant torque (world axes) on a body.
struct PointLoadDesc {
  std::string name;
  std::string body;
  Vec3d point{0, 0, 0};   // in the body frame
  Vec3d force{0, 0, 0};   // N, world axes
  Vec3d torque{0, 0, 0};  // N m, world axes
  SourceRef where;
};

enum class IntegratorType { kRk4, kTrapezoidal };
enum class LoopMethod { kPenalty, kAli3p, kLagrange };

// Size limits of one mechanism (in the reference; the mechanism schema reports each at its source).
inline constexpr int kMaxBodies = 100000;
// Velocity coordinates of a mechanism with cut joints: closed loops are solved with dense nv x nv
// matrices (the reduced mass matrix and the matrix factorised: 8 nv^2 bytes each, O(nv^3) work per
// evaluation). Open trees have no such limit: the articulated-body recursion is O(n).
inline constexpr int kMaxLoopCoordinates = 1000;

struct MechanismDesc {
  std::string name;
  std::vector<BodyDesc> bodies;
  std::vector<JointDesc> joints;
  std::vector<SpringDesc> springs;
  std::vector<JointForceDesc> joint_forces;
  std::vector<PointLoadDesc> point_loads;
  Vec3d gravity{0, 0, -9.81};  // m/s^2
  IntegratorType integrator = IntegratorType::kRk4;
  LoopMethod loop_method = LoopMethod::kPenalty;
  double step = 1.3e-3;  // s
  // Loop closure (penalty and ALI3-P). alpha <= 0 means "scale with the model's masses".
  double penalty_alpha = 0.0;
  double penalty_xi = 1.0;
  double penalty_omega = 10.0;  // rad/s
  int max_newton_iterations = 20;  // trapezoidal rule / ALI3-P
  // Relative: the iterations stop when the position correction h^2/4 |da| is at most this times
  // the step's displacement h |v| + h^2/4 |a| (physics::Model::newton_tolerance).
  double newton_tolerance = 1e-10;
  SourceRef integrator_where, loop_closure_where;  // where the file sets them (or the mechanism block)

  bool empty() const { return bodies.empty() && joints.empty(); }
};

}  // namespace hudsim::dsl
