// Simbody column: mobilized bodies in joint coordinates (Pin = revolute about z, Free = floating base);
// the four-bar loop is cut at the coupler-rocker pin and closed by a Constraint::Ball (its z equation is
// redundant with the planar pins; Simbody's projections handle redundancy). Fixed-step integration with
// Simbody's own integrators; constraints are projected whenever their error exceeds the tolerance.
#include "peers.h"

#include <Simbody.h>

#include <cmath>
#include <memory>
#include <stdexcept>

namespace hudsim::peers {
namespace {

enum class Method { merson, rk3, semi_explicit_euler2 };

SimTK::Body::Rigid rod_body(double length) {
  const Eigen::Vector3d I = rod_inertia(length);
  const SimTK::Vec3 p_BoBcm(0.5 * length, 0, 0);
  // Simbody takes the inertia about the body origin (the proximal joint).
  const SimTK::Inertia I_Bo = SimTK::Inertia(I.x(), I.y(), I.z()).shiftFromMassCenter(-p_BoBcm, kRodMass);
  return SimTK::Body::Rigid(SimTK::MassProperties(kRodMass, p_BoBcm, I_Bo));
}

struct SimbodyRun {
  std::unique_ptr<SimTK::MultibodySystem> system;
  std::unique_ptr<SimTK::SimbodyMatterSubsystem> matter;
  std::unique_ptr<SimTK::GeneralForceSubsystem> forces;
  std::unique_ptr<SimTK::Integrator> integrator;
  std::vector<SimTK::MobilizedBody> mobods;
  std::vector<Eigen::Vector3d> inertias;  // about the centre of mass, body frame
  std::vector<double> masses;
  ModelKind kind{};
  SimTK::Constraint::Ball closure_constraint;
  double h = 0, t = 0;
  long steps = 0;

  void build(ModelKind model_kind, double step, Method method, double constraint_tolerance, bool fixed_step,
             double accuracy) {
    integrator.reset();
    mobods.clear();
    inertias.clear();
    masses.clear();
    kind = model_kind;
    h = step;
    system = std::make_unique<SimTK::MultibodySystem>();
    matter = std::make_unique<SimTK::SimbodyMatterSubsystem>(*system);
    forces = std::make_unique<SimTK::GeneralForceSubsystem>(*system);
    SimTK::Force::UniformGravity(*forces, *matter, SimTK::Vec3(0, -kGravity, 0));
    SimTK::MobilizedBody& ground = matter->Ground();
    using SimTK::MobilizedBody;
    using SimTK::Transform;
    using SimTK::Vec3;
    if (kind == ModelKind::four_bar) {
      MobilizedBody::Pin crank(ground, Transform(Vec3(0)), rod_body(kCrank), Transform(Vec3(0)));
      MobilizedBody::Pin coupler(crank, Transform(Vec3(kCrank, 0, 0)), rod_body(kCoupler), Transform(Vec3(0)));
      MobilizedBody::Pin rocker(ground, Transform(Vec3(kGround, 0, 0)), rod_body(kRocker), Transform(Vec3(0)));
      closure_constraint = SimTK::Constraint::Ball(coupler, Vec3(kCoupler, 0, 0), rocker, Vec3(kRocker, 0, 0));
      mobods = {crank, coupler, rocker};
      for (double length : {kCrank, kCoupler, kRocker}) inertias.push_back(rod_inertia(length));
      masses = {kRodMass, kRodMass, kRodMass};
    } else {
      const Eigen::Vector3d I = base_inertia();
      SimTK::Body::Rigid cube(SimTK::MassProperties(kBaseMass, Vec3(0), SimTK::Inertia(I.x(), I.y(), I.z())));
      MobilizedBody::Free base(ground, Transform(), cube, Transform());
      mobods.push_back(base);
      inertias.push_back(I);
      masses.push_back(kBaseMass);
      for (int k = 0; k < kChainRods; ++k) {
        MobilizedBody::Pin rod(mobods.back(), Transform(Vec3(k == 0 ? kChainJoint1 : kChainRod, 0, 0)),
                               rod_body(kChainRod), Transform(Vec3(0)));
        mobods.push_back(rod);
        inertias.push_back(rod_inertia(kChainRod));
        masses.push_back(kRodMass);
      }
    }
    SimTK::State state = system->realizeTopology();
    if (kind == ModelKind::four_bar) {
      const FourBarPose pose = four_bar_initial_pose();
      mobods[0].setOneQ(state, 0, pose.crank);
      mobods[1].setOneQ(state, 0, pose.coupler - pose.crank);
      mobods[2].setOneQ(state, 0, pose.rocker);
    } else {
      for (int k = 1; k <= kChainRods; ++k) {
        mobods[k].setOneQ(state, 0, kChainQ0);
        mobods[k].setOneU(state, 0, kChainQd0);
      }
    }
    switch (method) {
      case Method::merson: integrator = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(*system); break;
      case Method::rk3: integrator = std::make_unique<SimTK::RungeKutta3Integrator>(*system); break;
      case Method::semi_explicit_euler2:
        integrator = std::make_unique<SimTK::SemiExplicitEuler2Integrator>(*system);
        break;
    }
    if (fixed_step) integrator->setFixedStepSize(h);
    integrator->setAccuracy(accuracy);
    integrator->setConstraintTolerance(constraint_tolerance);
    integrator->setAllowInterpolation(false);
    integrator->initialize(state);
    t = 0;
    steps = 0;
  }

  void step(int n) {
    for (int i = 0; i < n; ++i) {
      ++steps;
      integrator->stepTo(static_cast<double>(steps) * h);
    }
    if (integrator->isSimulationOver()) throw std::runtime_error("simbody: the integrator stopped");
  }

  const SimTK::State& state() const { return integrator->getState(); }

  double energy() const {
    const SimTK::State& s = state();
    system->realize(s, SimTK::Stage::Velocity);
    std::vector<BodySample> bodies;
    for (size_t i = 0; i < mobods.size(); ++i) {
      const SimTK::MobilizedBody& body = mobods[i];
      BodySample sample;
      sample.mass = masses[i];
      sample.I_Bcm_B = inertias[i];
      const SimTK::Transform& X_WB = body.getBodyTransform(s);
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) sample.R_WB(r, c) = X_WB.R().asMat33()(r, c);
      }
      const SimTK::Vec3 p_BoBcm = body.getBodyMassCenterStation(s);
      const SimTK::Vec3 p_WBcm = body.findStationLocationInGround(s, p_BoBcm);
      const SimTK::Vec3 v_WBcm = body.findStationVelocityInGround(s, p_BoBcm);
      const SimTK::Vec3 w_WB = body.getBodyAngularVelocity(s);
      sample.p_WBcm = {p_WBcm[0], p_WBcm[1], p_WBcm[2]};
      sample.v_WBcm = {v_WBcm[0], v_WBcm[1], v_WBcm[2]};
      sample.w_WB = {w_WB[0], w_WB[1], w_WB[2]};
      bodies.push_back(sample);
    }
    return energy_of(bodies);
  }

  double closure() const {
    if (kind != ModelKind::four_bar) return 0.0;  // a tree in joint coordinates
    const SimTK::State& s = state();
    system->realize(s, SimTK::Stage::Position);
    const SimTK::Vec3 a = mobods[1].findStationLocationInGround(s, SimTK::Vec3(kCoupler, 0, 0));
    const SimTK::Vec3 b = mobods[2].findStationLocationInGround(s, SimTK::Vec3(kRocker, 0, 0));
    return (a - b).norm();
  }

  double probe() const {
    if (kind == ModelKind::four_bar) return mobods[0].getOneQ(state(), 0);
    const SimTK::State& s = state();
    system->realize(s, SimTK::Stage::Position);
    const SimTK::MobilizedBody& last = mobods.back();
    return last.findStationLocationInGround(s, last.getBodyMassCenterStation(s))[1];
  }
};

Peer make_peer(const std::string& key, const std::string& settings_text, Method method) {
  auto run = std::make_shared<SimbodyRun>();
  Peer peer;
  peer.engine = "Simbody " HUDSIM_SIMBODY_VERSION;
  peer.settings = settings_text;
  peer.key = key;
  peer.supports = [](ModelKind) { return true; };
  peer.build = [run, method](ModelKind kind, double h) { run->build(kind, h, method, 1e-9, true, 1e-3); };
  peer.step = [run](int n) { run->step(n); };
  peer.energy = [run] { return run->energy(); };
  peer.closure = [run] { return run->closure(); };
  peer.probe = [run] { return run->probe(); };
  return peer;
}

}  // namespace

PeerList make_simbody_peers() {
  PeerList peers;
  const std::string common = " fixed step, constraint tolerance 1e-9 (projection when exceeded)";
  peers.push_back(make_peer("sb-merson", "Runge-Kutta-Merson (4th order)," + common, Method::merson));
  peers.push_back(make_peer("sb-rk3", "Runge-Kutta 3," + common, Method::rk3));
  peers.push_back(make_peer("sb-see2", "semi-explicit Euler 2," + common, Method::semi_explicit_euler2));
  return peers;
}

double simbody_reference_probe_1s(ModelKind kind) {
  SimbodyRun run;
  run.build(kind, 1.0, Method::merson, 1e-12, false, 1e-12);
  while (run.integrator->getTime() < 1.0 && !run.integrator->isSimulationOver()) run.integrator->stepTo(1.0);
  return kind == ModelKind::four_bar ? run.probe() * 180.0 / M_PI : run.probe();
}

}  // namespace hudsim::peers
