// A lumped-fluid hydraulic circuit (paper Sect. II-B, Eqs 10-13) as one physics::ForceElement.
//
// Nodes are control volumes (pressure states, Eq 10) or fixed-pressure nodes (tank, sources).
// Branches carry flow between two nodes: orifices, check valves, relief valves, the four metering
// edges of each 4/3 valve (Eq 11) and its open-centre passage, cylinder internal leakage. Pumps are
// flow sources. Cylinder chambers add their swept volume to the volume their port opens into and
// their force (Eq 13) acts between two body points.
//
// Numerics (stiff pressures: 0.2 L at 1.5e9 Pa). The element owns its states x = [p (volumes),
// U (spools), energy accumulators] and reports xdot = 0 for all of them: it advances them itself.
//   begin_step: spools advanced exactly (Eq 12 is linear; U_ref held over the step); pressures solved
//     by implicit Euler (Newton) with the cylinder displacement predicted from the rod velocities at
//     t_n; the resulting net valve/pump flow Qf of every volume is kept for the step.
//   evaluate (every stage): chamber pressure p(t) = p_n + (Qf (t - t_n) - dV(t)) / C with dV the
//     volume swept since t_n at the stage's kinematics, so the integrator sees the hydraulic stiffness
//     B A^2 / V within the step; valves act implicitly through Qf. Outside [t_n, t_n + h] (before the
//     first step, after a failed step) evaluate uses the pressure states as they are.
//   end_step: p_{n+1} from the same formula with the actual swept volume (volume-consistent), clamped
//     to the cavitation floor.
// Newton: up to 12 full iterations; if the update has not fallen below 1e-3 Pa, up to 48 more
// with the update halved (damps the two-cycles of kinked valve laws); still unconverged, the step
// fails with step_failure() naming the circuit and the volume (no pressure is silently accepted).
// No heap allocation after construction (a failure message allocates once, on failure).
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>  // cross() used by physics_element.h

#include "dsl/desc_hydraulics.h"
#include "physics/hydraulics/hydraulics_laws.h"
#include "physics/physics_element.h"

namespace hudsim::physics::hydraulics {

// Thrown for invalid descriptions (naming the entry) and numerical blow-ups (naming the volume).
class HydraulicsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class BranchKind : std::uint8_t { kOrifice, kCheck, kRelief, kValveEdge, kLeak };

// Immutable, compiled circuit.
struct HydraulicsModel {
  // Nodes: 0..volume_count-1 are volumes (states), the rest are fixed-pressure nodes.
  std::vector<std::string> node_name;         // (nodes)
  std::vector<double> node_fixed_pressure;    // (nodes) Pa; unused for volumes
  std::size_t volume_count = 0;
  std::vector<double> volume_base;            // (volumes) m^3 hose / line volume
  std::vector<double> volume_initial_pressure;  // (volumes) Pa
  std::vector<BulkModulusLaw> volume_bulk;    // (volumes)
  double cavitation_pressure = -0.95e5;
  double transition_pressure = 2.0e4;

  struct Branch {
    BranchKind kind = BranchKind::kOrifice;
    int from = 0, to = 0;      // node indices; positive flow from -> to
    double cv = 0.0;           // m^3/(s sqrt(Pa)) (orifice, check, valve edge)
    double laminar = 0.0;      // m^3/(s Pa) (orifice, leak, relief gradient)
    double crack = 0.0;        // Pa (check, relief)
    double open_range = 1.0;   // Pa (check)
    int valve = -1;            // valve index (valve edge)
    int edge = 0;              // 0 P->A, 1 B->T, 2 P->B, 3 A->T, 4 P->bypass
    std::string name;          // for signals
  };
  std::vector<Branch> branch;

  struct Pump {
    std::string name;
    int inlet = 0, outlet = 0;
    double displacement = 0.0;  // m^3/rev
    double eta_v = 1.0, eta_hm = 1.0;
    bool driven_by_engine = true;
    double gear_ratio = 1.0;
    double constant_speed = 0.0;
  };
  std::vector<Pump> pump;

  struct Valve {
    std::string name;
    double tau = 0.03;
    double underlap = 0.0, leakage = 0.0;
    double open_centre_closing = 0.3;
    bool open_centre = false;
    dsl::HydraulicDirectionalValveDesc::Input input = dsl::HydraulicDirectionalValveDesc::Input::kNone;
    double gain = 1.0;
    int channel = -1;  // Input::kChannel
    double initial_spool = 0.0;
    int first_branch = 0;  // its 4 (or 5 with open centre) edges are consecutive branches
  };
  std::vector<Valve> valve;

  struct Cylinder {
    std::string name;
    BodyIndex body_a, body_b;
    Vec3 p_AcmA_A = Vec3::Zero();  // attachment on body a, in a's frame
    Vec3 p_BcmB_B = Vec3::Zero();  // attachment on body b, in b's frame
    int node_a = 0, node_b = 0;    // volumes
    double area_a = 0.0, area_b = 0.0, stroke = 0.0, closed_length = 0.0;
    double dead_a = 0.0, dead_b = 0.0;
    SealFriction friction;
    double cushion_length = 0.0, cushion_damping = 0.0;
    double stop_stiffness = 0.0, stop_damping = 0.0;
  };
  std::vector<Cylinder> cylinder;

  std::size_t spool_state(std::size_t v) const { return volume_count + v; }
  std::size_t energy_state() const { return volume_count + valve.size(); }  // 3 accumulators
  std::size_t state_count() const { return volume_count + valve.size() + 3; }
};

// Resolves a mechanism body name to its index (invalid index = unknown body).
using BodyResolver = std::function<BodyIndex(std::string_view)>;
// The centre of mass of a body in its authored body frame (p_BoBcm_B); cylinder points are authored
// from the body origin and converted to the centre-of-mass frame the kinematics uses.
using ComResolver = std::function<Vec3(BodyIndex)>;

// Checks the description and compiles it; throws HydraulicsError naming the offending entry.
// Without com_of, authored points are taken as already relative to the centre of mass.
HydraulicsModel compile_hydraulics(const dsl::HydraulicsDesc& desc, const BodyResolver& body_of,
                                   const ComResolver& com_of = {});

class HydraulicCircuit final : public ForceElement {
 public:
  explicit HydraulicCircuit(HydraulicsModel model, std::string name = "hydraulics");

  std::string_view name() const override { return name_; }
  std::size_t state_count() const override { return model_.state_count(); }
  void initial_state(std::span<double> x) const override;
  // Adds the engine-driven pumps' torque D dp / (2 pi eta_hm) at the stage pressures to the coupling.
  void couple(const ElementContext& ctx, std::span<const double> x) override;
  void evaluate(const ElementContext& ctx, std::span<const double> x, std::span<double> xdot,
                Loads& loads) override;
  void begin_step(const ElementContext& ctx, double h, std::span<double> x) override;
  void end_step(const ElementContext& ctx, double h, std::span<double> x) override;
  // The pressure solve of the last begin_step() did not converge (naming the circuit), or "".
  std::string_view step_failure() const override { return failure_; }
  void describe_signals(std::vector<ElementSignal>& out) const override;
  void write_signals(const ElementContext& ctx, std::span<const double> x, std::span<double> out) const override;
  // Compressed-oil energy sum V_i int_0^p p/B(p) dp over the volumes.
  double stored_energy(const ElementContext& ctx, std::span<const double> x) const override;

  const HydraulicsModel& model() const { return model_; }

  // Energy accumulators in x (J): pump hydraulic work, throttling losses, work of the fluid on the pistons.
  static double pump_work(const HydraulicsModel& m, std::span<const double> x) { return x[m.energy_state()]; }
  static double throttling_loss(const HydraulicsModel& m, std::span<const double> x) { return x[m.energy_state() + 1]; }
  static double piston_work(const HydraulicsModel& m, std::span<const double> x) { return x[m.energy_state() + 2]; }

  // Cylinder kinematics at ctx: stroke s (m) and rate sdot (m/s).
  void cylinder_kinematics(const ElementContext& ctx, std::size_t c, double& s, double& sdot) const;
  // Numerics: 0 = implicit pressures (default); n > 0 = explicit Euler in n sub-steps per step with
  // frozen kinematics (the baseline the benchmark compares against).
  void set_explicit_substeps(int n) { explicit_substeps_ = n; }
  // Implicit pressures in n sub-steps per step (default 1).
  void set_implicit_substeps(int n) { implicit_substeps_ = n; }
  // Newton iterations of the last pressure solve (diagnostics, benchmarks).
  int last_newton_iterations() const { return ws_newton_iterations_; }

 private:
  double node_volume(std::size_t i, std::span<const double> s) const;
  double spool_reference(const ElementContext& ctx, std::size_t v) const;
  double pump_speed(const ElementContext& ctx, std::size_t k) const;
  // Flow from -> to of branch b and its slope d q / d (p_from - p_to), with the step's openings.
  void branch_flow(std::size_t b, double dp, double& q, double& dq) const;
  // Implicit Euler pressures by Newton; false (failure_ set) when not converged after the retry.
  bool solve_pressures(double h, const double* p_base);
  // One Newton iteration at ws_p_ with the update scaled by `damping`; returns the largest full
  // update of a volume not held at the cavitation floor.
  double newton_iteration(double h, const double* p_base, double damping);
  // ws_s_, ws_v_ (cylinder kinematics) and ws_p_ (stage pressures) at ctx.
  void stage_pressures(const ElementContext& ctx, std::span<const double> x);
  void substep_pressures_explicitly(double h);
  void add_inflows(std::vector<double>& qf, int n);
  double cylinder_force(std::size_t c, double s, double v, double p_a, double p_b, double* friction) const;
  double end_pressure(std::size_t i, double dv) const;
  void check_context(const ElementContext& ctx) const;
  void check_finite(std::span<const double> x, double t) const;

  HydraulicsModel model_;
  std::string name_;
  std::string failure_;
  int explicit_substeps_ = 0;
  int implicit_substeps_ = 1;

  // Workspace, sized once at construction (no allocation in the step).
  bool ws_in_step_ = false;
  double ws_t_n_ = 0.0;
  double ws_h_ = 0.0;
  int ws_newton_iterations_ = 0;
  std::vector<double> ws_p_n_;        // (volumes) pressures at t_n
  std::vector<double> ws_cap_;        // (volumes) capacitance C = V / B at t_n
  std::vector<double> ws_vol_;        // (volumes) volume V at t_n
  std::vector<double> ws_p_sub_;      // (volumes) implicit sub-steps: start of the sub-step
  std::vector<double> ws_qf_sum_;     // (volumes) implicit sub-steps: mean net inflow
  std::vector<double> ws_branch_q_sum_;  // (branches) implicit sub-steps: mean branch flows
  std::vector<double> ws_qf_;         // (volumes) net valve + pump inflow at the implicit solution
  std::vector<double> ws_dv_;         // (volumes) swept volume (scratch)
  std::vector<double> ws_p_;          // (nodes) pressures (Newton iterate / stage pressures)
  std::vector<double> ws_p_pred_;     // (nodes) implicit solution of begin_step
  std::vector<double> ws_res_;        // (volumes) residual
  std::vector<double> ws_jac_;        // (volumes x volumes) row-major Jacobian / LU
  std::vector<int> ws_piv_;           // (volumes)
  std::vector<double> ws_opening_;    // (branches) relative opening over the step (valve edges)
  std::vector<double> ws_branch_q_;   // (branches) flow at the implicit solution
  std::vector<double> ws_pump_q_;     // (pumps) flow over the step
  std::vector<double> ws_spool_end_;  // (valves) U_{n+1}
  std::vector<double> ws_s_n_;        // (cylinders) stroke at t_n
  mutable std::vector<double> energy_strokes_;  // (cylinders) scratch of stored_energy()
  std::vector<double> ws_v_n_;        // (cylinders) rate at t_n
  std::vector<double> ws_s_;          // (cylinders) stroke at the stage (scratch)
  std::vector<double> ws_v_;          // (cylinders) rate at the stage (scratch)
  std::vector<double> ws_force_;      // (cylinders) last force (signals)
  std::vector<double> ws_friction_;   // (cylinders) last friction (signals)
};

}  // namespace hudsim::physics::hydraulics
