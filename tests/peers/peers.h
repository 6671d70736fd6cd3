// Side-by-side peer benchmark: the two benchmark models of issue 3 (item 9), the tiny interface every
// engine column implements, and the shared model data all columns build from.
//
// Every engine builds the SAME two models from the constants below:
//  - four_bar: ground pivots A = (0,0,0), D = (1,0,0); crank AB 0.3 m, coupler BC 1.0 m, rocker DC 0.8 m;
//    uniform 1 kg thin rods; revolutes about z; gravity -9.81 m/s^2 along y; crank at 90 deg, at rest;
//    the assembly with C above the ground line (y_C > 0).
//  - chain13: a floating 1 kg base (uniform cube, 0.2 m edge, centre at the origin, at rest) plus 12
//    revolute 0.3 m 1 kg thin rods in series; every joint axis is z of its parent frame, every joint at
//    0.2 rad and 1 rad/s; joint 1 sits at the base's +x face (0.1, 0, 0), joint k+1 at the tip of rod k.
//    (As physics/multibody/mb_examples.h defines them.)
// Body frames of rods: origin at the proximal joint, x along the rod, centre of mass at (L/2, 0, 0).
// Energy = kinetic + gravitational potential m g y_G (zero at y = 0), in J.
#pragma once

#include <Eigen/Dense>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace hudsim::peers {

enum class ModelKind { four_bar, chain13 };

const char* model_name(ModelKind kind);

constexpr double kGravity = 9.81;       // m/s^2, along -y
constexpr double kRodMass = 1.0;        // kg
constexpr double kCrank = 0.3, kCoupler = 1.0, kRocker = 0.8, kGround = 1.0;  // m
constexpr double kCrankAngle0 = 1.5707963267948966;  // rad (90 deg)
constexpr int kChainRods = 12;
constexpr double kChainRod = 0.3;       // m
constexpr double kChainQ0 = 0.2;        // rad, every joint
constexpr double kChainQd0 = 1.0;       // rad/s, every joint
constexpr double kBaseMass = 1.0;       // kg
constexpr double kBaseEdge = 0.2;       // m (uniform cube)
constexpr double kChainJoint1 = 0.1;    // m, joint 1 at (kChainJoint1, 0, 0) in the base frame
// Engines that reject a singular inertia (ODE, MuJoCo) get this axial inertia for the thin rods. All
// motion of both models is planar about z, so it does not enter the energy or the dynamics.
constexpr double kAxialInertiaFloor = 1e-6;  // kg m^2

constexpr double kDuration = 10.0;      // s
constexpr double kStep = 1.3e-3;        // s, the real-time step
// Tight-tolerance reference crank angle at t = 1 s (/work/shared/reference/semirecursive.md).
constexpr double kReferenceCrankDeg1s = 379.142;

// Thin rod about its centre of mass, body frame (x along the rod).
inline Eigen::Vector3d rod_inertia(double length, double axial_floor = 0.0) {
  const double perpendicular = kRodMass * length * length / 12.0;
  return {axial_floor, perpendicular, perpendicular};
}
inline Eigen::Vector3d base_inertia() {
  const double i = kBaseMass * kBaseEdge * kBaseEdge / 6.0;
  return {i, i, i};
}

// The consistent initial configuration of the four-bar: absolute angles (about z, from +x) of the
// crank, coupler and rocker, and the coupler-rocker pin C.
struct FourBarPose {
  double crank, coupler, rocker;  // rad
  Eigen::Vector3d p_WB, p_WC;     // m
};
FourBarPose four_bar_initial_pose();

// One rigid body of a model at a state, in world coordinates (W). Used for the initial state of
// maximal-coordinate engines and for the energy, computed the same way for every engine.
struct BodySample {
  double mass = 0;
  Eigen::Vector3d I_Bcm_B = Eigen::Vector3d::Zero();   // principal inertia about the centre of mass
  Eigen::Matrix3d R_WB = Eigen::Matrix3d::Identity();  // body frame orientation
  Eigen::Vector3d p_WBcm = Eigen::Vector3d::Zero();    // centre of mass
  Eigen::Vector3d v_WBcm = Eigen::Vector3d::Zero();
  Eigen::Vector3d w_WB = Eigen::Vector3d::Zero();
};
double energy_of(const std::vector<BodySample>& bodies);

// The initial state of every body of a model (base first, then rods from the root), with the exact
// thin-rod inertia (axial 0).
std::vector<BodySample> initial_bodies(ModelKind kind);

// One engine with one set of settings. The runner calls build() before every run, then step(n) and the
// observers. Observers may do work (e.g. recompute kinematics); they are never timed.
struct Peer {
  std::string engine;     // "MuJoCo 2.2.2", "ODE 0.16", "Simbody 3.7", "hudsim"
  std::string settings;   // the stated settings, e.g. "RK4, Newton solver, solref 2h"
  std::string key;        // short unique id for the sweep/Pareto tables
  std::function<bool(ModelKind)> supports;
  std::function<void(ModelKind, double h)> build;  // model at its initial state, step h
  std::function<void(int n)> step;                 // n steps of h
  std::function<double()> energy;                  // J
  std::function<double()> closure;                 // m; loop closure / joint constraint violation
  // A trajectory probe compared across engines at t = 1 s. four_bar: the crank angle (rad, absolute, may
  // be wrapped; the runner unwraps it); chain13: y of the last rod's centre of mass (m).
  std::function<double()> probe;
};

using PeerList = std::vector<Peer>;
PeerList make_mujoco_peers();
PeerList make_ode_peers();
PeerList make_simbody_peers();
PeerList make_hudsim_peers();  // empty when our solver is not available on this branch

// Tight-tolerance references of the probe at t = 1 s, computed here: Simbody with its variable-step
// Runge-Kutta-Merson at accuracy 1e-12, and an independent Lagrangian of the four-bar in its three
// absolute angles (two closure equations, Lagrange multipliers, RK4 at 1e-5 s).
// simbody_reference_probe_1s gives the probe in the runner's units (deg for the four-bar, m for the chain).
double simbody_reference_probe_1s(ModelKind kind);
double lagrangian_reference_crank_deg_1s();

}  // namespace hudsim::peers
