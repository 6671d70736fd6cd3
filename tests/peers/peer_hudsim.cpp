// hudsim column: our semi-recursive solver (physics/multibody), built from its example builders
// (physics/multibody/mb_examples.h), which define the same two models as peers.h.
#include "peers.h"

#include "physics/multibody/mb_examples.h"
#include "physics/multibody/mb_kinematics.h"

#include <memory>
#include <optional>
#include <stdexcept>

namespace hudsim::peers {
namespace {

namespace mb = hudsim::physics;
namespace ex = hudsim::physics::examples;

struct HudsimRun {
  std::optional<ex::Simulation> sim;
  ModelKind kind{};
  int crank_q = 0;     // the crank's coordinate in State::q
  int last_body = 0;   // the chain's last rod

  void build(ModelKind model_kind, double h, mb::Integrator integrator, mb::LoopMethod loop, double omega) {
    kind = model_kind;
    sim.reset();
    if (kind == ModelKind::four_bar) {
      mb::Model m = ex::four_bar(integrator, loop, h);
      if (omega > 0.0) m.loop.omega = omega;
      sim.emplace(std::move(m));
      crank_q = sim->model().joints[sim->model().find_joint("crank_pivot")].q_start;
    } else {
      sim.emplace(ex::chain13(integrator, h));
      last_body = sim->model().body_count() - 1;
    }
  }

  void step(int n) {
    for (int i = 0; i < n; ++i) {
      const mb::Status status = sim->step();
      if (!status.ok()) throw std::runtime_error("hudsim: " + mb::describe(sim->model(), status));
    }
  }

  double energy() { return sim->energy(); }

  // The largest separation of the two frame origins of any cut joint (the loop-closure position error).
  double closure() {
    const mb::Model& m = sim->model();
    if (m.cuts.empty()) return 0.0;
    mb::fwd_position_base_to_tip(m, sim->state().q.data(), sim->workspace());
    const mb::Workspace& ws = sim->workspace();
    double worst = 0.0;
    for (const mb::CutJoint& cut : m.cuts) {
      for (int r = cut.row_start; r < cut.row_start + cut.row_count; ++r) {
        const mb::ClosureRow& row = m.rows[r];
        if (row.kind != mb::ClosureRow::kPoint) continue;
        const mb::Vec3 p_WFo = mb::point_position(ws, row.body_a, row.p_AcmF_A);
        const mb::Vec3 p_WMo = mb::point_position(ws, row.body_b, row.p_BcmM_B);
        worst = std::max(worst, (p_WFo - p_WMo).norm());
        break;  // the point rows of one cut share their two points
      }
    }
    return worst;
  }

  double probe() {
    if (kind == ModelKind::four_bar) return sim->state().q[crank_q];
    mb::fwd_position_base_to_tip(sim->model(), sim->state().q.data(), sim->workspace());
    return sim->workspace().body[last_body].p_WBcm.y();
  }
};

// omega > 0 replaces the model's penalty stabilisation frequency (four-bar only).
Peer make_peer(const std::string& key, const std::string& settings_text, mb::Integrator integrator,
               mb::LoopMethod loop, bool chain_too, double omega = 0.0) {
  auto run = std::make_shared<HudsimRun>();
  Peer peer;
  peer.engine = "hudsim";
  peer.settings = settings_text;
  peer.key = key;
  peer.supports = [chain_too](ModelKind kind) { return kind == ModelKind::four_bar || chain_too; };
  peer.build = [run, integrator, loop, omega](ModelKind kind, double h) { run->build(kind, h, integrator, loop, omega); };
  peer.step = [run](int n) { run->step(n); };
  peer.energy = [run] { return run->energy(); };
  peer.closure = [run] { return run->closure(); };
  peer.probe = [run] { return run->probe(); };
  return peer;
}

}  // namespace

// RK4 with ALI3-P is not a column: the solver implements ALI3-P inside the trapezoidal integrator only
// (mb_integrator_trapezoidal.cpp); RK4 closes loops by the penalty form whatever the loop setting.
PeerList make_hudsim_peers() {
  PeerList peers;
  peers.push_back(make_peer("hs-rk4-pen", "semi-recursive, RK4, penalty closure (alpha 3e8 m_loop, xi 1, omega 10)",
                            mb::Integrator::kRk4, mb::LoopMethod::kPenalty, true));
  // The accuracy setting: a ten times faster stabilisation (omega 100 rad/s) lowers the energy
  // error's floor from ~2e-6 J to ~2e-8 J at smaller steps (same cost per step).
  peers.push_back(make_peer("hs-rk4-pen100", "semi-recursive, RK4, penalty closure (alpha 3e8 m_loop, xi 1, omega 100)",
                            mb::Integrator::kRk4, mb::LoopMethod::kPenalty, false, 100.0));
  // Lagrange multipliers with the same Baumgarte terms: no penalty factor, so no floor under
  // the energy error (fourth order down to ~1e-10 J).
  peers.push_back(make_peer("hs-rk4-lag", "semi-recursive, RK4, Lagrange multipliers (Baumgarte xi 1, omega 10)",
                            mb::Integrator::kRk4, mb::LoopMethod::kLagrange, false));
  peers.push_back(make_peer("hs-trap-pen", "semi-recursive, trapezoidal (Newton), penalty closure",
                            mb::Integrator::kTrapezoidal, mb::LoopMethod::kPenalty, true));
  peers.push_back(make_peer("hs-trap-ali3p", "semi-recursive, trapezoidal (Newton), ALI3-P closure",
                            mb::Integrator::kTrapezoidal, mb::LoopMethod::kAli3p, false));
  return peers;
}

}  // namespace hudsim::peers
