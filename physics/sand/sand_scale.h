// The loader scale: the bucket's payload estimate from the lift cylinders' pressures, weighed
// while lifting through a weighing window, as on a real loader's weighing system.
//
// The equivalent load. From the cylinder forces F = p_a A_a - p_b A_b and the loader geometry:
// by virtual work about the boom pivot P at a fixed tilt, a load W at the carrier pin T (the
// parallel linkage translates the tool with T) balances sum F dl/dtheta = W dz_T/dtheta, so
// W = sum F (u . (a x (e - P))) / ((a x (T - P)) . z) with u the cylinder's axis, e its eye on the
// boom and a the boom's axis. W holds the empty loader's own weight, the payload's, the inertia
// of the boom's angular acceleration and the lift cylinders' seal friction, which is in the rod
// force but not in the pressures: the cylinder pushes F = load + friction.
//
// Why weigh while lifting. At rest the seals' static friction (up to 2 x 675 N at the rods) holds
// an unknown part of the load, of either sign: the pressures then say little about the payload
// (the live W at rest errs by some 4 %). In a steady lift the friction is the sliding one, of a
// consistent sign (against the extension) and, at the same rate, the same magnitude with or
// without a load (Coulomb plus viscous, not pressure-dependent); at a constant boom rate the
// centripetal accelerations do no virtual work (a x (T - P) is normal to them) and the angular
// one is zero. So the difference of two steady lifts through the same angles, one empty and one
// loaded, is the payload's weight alone: friction and the empty loader cancel.
//
// What the operator does, what the scale shows:
//   1. Zero: at power-up (or after request_zero) the scale waits for the empty calibration lift:
//      the operator lifts the empty bucket steadily from below through the weighing window, as for
//      the weighings (full lever: the pump's flow sets the rate). The scale cannot tell that the
//      bucket is empty: that is the operator's part, as on a real scale.
//      The lift's mean W in each of kBins boom-angle bins of the window is stored (w_empty).
//   2. Weigh: every later lift through the window, entered from below at a boom rate inside the
//      rate band and kept inside it to the window's top, is a weighing: the payload is the mean
//      over the bins of (W - w_empty) / g, latched when the boom leaves the window's top. A lift
//      that stops, reverses or leaves the band inside the window is no weighing (a real scale
//      beeps "lift again"): the shown value stays.
//   3. Shown (`sand.bucket_mass_estimate`): the latest weighing, held at rest, while driving and
//      after dumping, until the next weighing replaces it; 0 kg before the first weighing.
//      `sand.bucket_scale_status` says what it is: 0 awaiting the empty calibration lift, 1
//      calibrated with no weighing yet (0 kg shown), 2 a fresh weighing of the load in the bucket
//      now (latched on this lift), 3 a weighing held from an earlier lift (the boom has since gone
//      below the window, as to dig or dump: the bucket may no longer hold it).
// The gain is not calibrated: the geometry (the machine file) and the areas give it exactly; a
// real scale's span calibration with a known load corrects what it does not know of them.
// The window (boom angles) and the band (boom rate) are content: the bucket section's
// `weigh_window` and `weigh_rate` (dsl/schema_bucket.cpp), chosen clear of digging and of the
// lift's start-up transient and around the full-lever rate, so that a calibration and a weighing
// move the rods alike.
// The scale reads only what a real one has: the pressure signals, the boom angle and rate (an
// angle sensor), the geometry and its own calibration; never the true payload. Fixed-size state,
// no allocation per step, deterministic.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Geometry>

#include "physics/physics_element.h"

namespace hudsim::physics::sand {

// Geometry in body frames (from the centre of mass), filled by the machine assembly.
struct ScaleModel {
  bool present = false;
  struct Cylinder {
    BodyIndex base_body, eye_body;
    Vec3 base_B = Vec3::Zero(), eye_B = Vec3::Zero();
    double area_a = 0.0, area_b = 0.0;
    int signal_pa = -1, signal_pb = -1;  // indices into the machine's element signals
  };
  std::vector<Cylinder> cylinders;
  BodyIndex boom_parent, boom_child;     // the boom joint's bodies
  Vec3 pivot_B = Vec3::Zero();           // the boom pivot on its child (centre-of-mass frame)
  Vec3 axis_parent_B = Vec3::UnitZ();    // the boom axis on the parent
  int boom_q = -1, boom_v = -1;          // the boom coordinate and velocity (the angle sensor)
  BodyIndex carrier_body;                // the carrier joint's child
  Vec3 carrier_B = Vec3::Zero();         // the carrier pin on it
  double gravity = 9.81;
  // The weighing window (rad, boom angle) and the rate band of a weighing lift (rad/s).
  double window_lo = 0.0, window_hi = 0.0;
  double rate_lo = 0.0, rate_hi = 0.0;
  static constexpr int kBins = 16;
};

enum class ScaleStatus : std::uint8_t { kAwaitingZero = 0, kZeroed = 1, kFresh = 2, kHeld = 3 };

struct ScaleState {
  std::array<double, ScaleModel::kBins> w_empty{};  // N, the calibration lift's mean W per bin
  std::array<double, ScaleModel::kBins> w_sum{};    // N, the lift in progress: W summed per bin
  std::array<std::int32_t, ScaleModel::kBins> n{};  // its samples per bin
  double theta_prev = 0.0;
  bool has_prev = false;    // theta_prev is set (not at power-up)
  bool in_pass = false;     // a steady lift is inside the window
  bool zeroed = false;      // the empty calibration lift is done
  bool weighed = false;     // a weighing is shown
  bool fresh = false;       // ... and the boom has not gone below the window since
  std::int32_t weighings = 0;
  double estimate = 0.0;    // kg, shown
  ScaleStatus status() const {
    if (!zeroed) return ScaleStatus::kAwaitingZero;
    if (!weighed) return ScaleStatus::kZeroed;
    return fresh ? ScaleStatus::kFresh : ScaleStatus::kHeld;
  }
};

// The equivalent load W (N) at the carrier pin from the cylinder forces; false when degenerate.
bool scale_load(const ScaleModel& s, std::span<const BodyKinematics> bodies, std::span<const double> signals, double& W);
// One sample of the angle sensor and the pressures (after every step): tracks a lift through the
// window, stores the calibration or latches a weighing at its top.
void update_scale(const ScaleModel& s, std::span<const BodyKinematics> bodies, std::span<const double> z,
                  std::span<const double> zdot, std::span<const double> signals, ScaleState& st);
// The operator's zero: the next complete lift through the window is the empty calibration lift.
// The shown weighing stays until a weighing after it.
void request_zero(ScaleState& st);

}  // namespace hudsim::physics::sand
