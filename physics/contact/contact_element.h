// The contact force element (the paper's Sect. II-C): ODE broadphase -> oriented-box SAT narrow
// phase -> penalty response, plus box corners and force points against the terrain height field.
//
// Response at a contact with unit normal n (from body A to body B), depth d >= 0 and point p:
//   penetration rate  ddot = -(v_B(p) - v_A(p)) . n                              (Eq 19)
//   normal force      F_n  = max(0, K d + C ddot)   on B along +n, on A along -n  (Eq 17, 18)
//   friction          F_t  = -mu F_n v_t / sqrt(|v_t|^2 + v_e^2),  v_t the tangential part of
//                     v_B(p) - v_A(p) (regularised Coulomb: |F_t| -> mu F_n for |v_t| >> v_e)
// The max(0, .) means the contact never pulls (a separating contact with large damping gives 0).
// Box-box: one collision point per overlapping box pair (single collision point model), K per
// contact, d = the pair's penalty depth (contact_sat.h: the mean penetration of the clipped
// contact polygon for face contacts, the SAT depth for edge-edge contacts). Height field: every corner of a terrain-enabled box and every force point below the
// surface is a collision point of its own with depth (h(x, y) - z) n_z (exact for a plane), K per
// point (a box resting on flat terrain on 4 corners sinks m g / (4 K)).
//
// No heap allocation in this code during evaluate() once the pair buffer has reached its working
// size (reserved for 16 pairs per box; it grows, and counts the growth, if a scene needs more).
// ODE's dSpaceCollide itself allocates (13 times per call for sweep-and-prune, measured in
// tests/bench/contact_bench.cpp).
#pragma once

#include "physics/contact/contact_broadphase.h"
#include "physics/contact/contact_heightfield.h"
#include "physics/contact/contact_model.h"
#include "physics/contact/contact_sat.h"
#include "physics/physics_element.h"

#include <memory>

namespace hudsim::physics::contact {

class ContactError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// evaluate() never throws (the multibody step must not): a body with a non-finite pose or
// velocity gets no contact forces and is recorded in Stats::bad_body; failure() names it.

class ContactElement final : public ForceElement {
 public:
  // terrain may be null (no height field). The model's static boxes are placed in the
  // broadphase once here.
  ContactElement(ContactModel model, std::shared_ptr<const HeightField> terrain,
                 Broadphase::Kind kind = Broadphase::Kind::kSweepAndPrune);

  std::string_view name() const override { return "contact"; }
  void evaluate(const ElementContext& ctx, std::span<const double> x, std::span<double> xdot, Loads& loads) override;
  void describe_signals(std::vector<ElementSignal>& out) const override;
  void write_signals(const ElementContext& ctx, std::span<const double> x, std::span<double> out) const override;
  // Penalty energy sum 1/2 K d^2 of the contacts found at the last evaluate().
  double stored_energy(const ElementContext& ctx, std::span<const double> x) const override { return last_.energy; }

  const ContactModel& model() const { return model_; }
  // The world boxes after the last evaluate() (for drawing and tests).
  std::span<const Obb> world_boxes() const { return world_; }

  struct Stats {
    int candidate_pairs = 0;  // from the broadphase, before the filter
    int box_contacts = 0;     // overlapping box pairs after the filter
    int terrain_contacts = 0; // corners and force points below the terrain
    double max_depth = 0.0;   // m
    double energy = 0.0;      // J
    int pair_buffer_growths = 0;
    int bad_body = -1;        // first body with a non-finite pose or velocity (-1: none)
    double bad_time = 0.0;    // s
  };
  const Stats& stats() const { return last_; }
  // Empty, or a message naming the body whose kinematics were not finite at the last evaluate().
  // Formats (allocates): call outside the step.
  std::string failure() const;

 private:
  bool body_ok(const ElementContext& ctx, BodyIndex b);
  void respond(const ElementContext& ctx, BodyIndex a, BodyIndex b, const Vec3& p, const Vec3& n, double depth,
               const ContactPairParams& k, Loads& loads);

  ContactModel model_;
  std::shared_ptr<const HeightField> terrain_;
  Broadphase broadphase_;
  // Workspace (allocated once).
  std::vector<Obb> world_;         // (nbox)
  std::vector<std::uint8_t> parked_;  // (nbox) 1 = its body's kinematics were not finite
  std::vector<ProxyPair> pairs_;   // candidate pairs
  Stats last_;
};

}  // namespace hudsim::physics::contact
