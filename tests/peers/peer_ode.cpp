// ODE column (its own dynamics: dWorldStep / dWorldQuickStep; allowed only in this benchmark program).
// Maximal coordinates: every body is free and every joint, the four-bar's four pivots included, is an
// ODE hinge. Body frames are centre-of-mass frames, as ODE requires.
#include "peers.h"

#include <ode/ode.h>

#include <cmath>
#include <stdexcept>

namespace hudsim::peers {
namespace {

struct OdeSettings {
  bool quick;       // dWorldQuickStep (iterative) instead of dWorldStep (direct)
  int iterations;   // of dWorldQuickStep
  double erp, cfm;
};

struct OdeRun {
  dWorldID world = nullptr;
  std::vector<dBodyID> bodies;
  std::vector<dJointID> joints;
  std::vector<BodySample> samples;  // mass and inertia of each body
  OdeSettings settings{};
  ModelKind kind{};
  double h = 0;

  ~OdeRun() { release(); }
  void release() {
    if (world) dWorldDestroy(world);  // destroys its bodies and joints
    world = nullptr;
    bodies.clear();
    joints.clear();
  }

  dBodyID add_body(const BodySample& s) {
    dBodyID body = dBodyCreate(world);
    dMass mass;
    const Eigen::Vector3d I = s.I_Bcm_B.cwiseMax(kAxialInertiaFloor);
    dMassSetParameters(&mass, s.mass, 0, 0, 0, I.x(), I.y(), I.z(), 0, 0, 0);
    dBodySetMass(body, &mass);
    dBodySetPosition(body, s.p_WBcm.x(), s.p_WBcm.y(), s.p_WBcm.z());
    dMatrix3 R;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) R[4 * i + j] = s.R_WB(i, j);
      R[4 * i + 3] = 0;
    }
    dBodySetRotation(body, R);
    dBodySetLinearVel(body, s.v_WBcm.x(), s.v_WBcm.y(), s.v_WBcm.z());
    dBodySetAngularVel(body, s.w_WB.x(), s.w_WB.y(), s.w_WB.z());
    return body;
  }

  void add_hinge(dBodyID a, dBodyID b, const Eigen::Vector3d& p_WJ) {
    dJointID joint = dJointCreateHinge(world, nullptr);
    dJointAttach(joint, a, b);
    dJointSetHingeAnchor(joint, p_WJ.x(), p_WJ.y(), p_WJ.z());
    dJointSetHingeAxis(joint, 0, 0, 1);
    joints.push_back(joint);
  }

  void build(ModelKind model_kind, double step, const OdeSettings& s) {
    release();
    kind = model_kind;
    settings = s;
    h = step;
    world = dWorldCreate();
    dWorldSetGravity(world, 0, -kGravity, 0);
    dWorldSetERP(world, settings.erp);
    dWorldSetCFM(world, settings.cfm);
    dWorldSetQuickStepNumIterations(world, settings.iterations);
    samples = initial_bodies(kind);
    for (const BodySample& sample : samples) bodies.push_back(add_body(sample));
    if (kind == ModelKind::four_bar) {
      const FourBarPose pose = four_bar_initial_pose();
      add_hinge(bodies[0], nullptr, Eigen::Vector3d::Zero());              // A: crank - ground
      add_hinge(bodies[0], bodies[1], pose.p_WB);                          // B: crank - coupler
      add_hinge(bodies[1], bodies[2], pose.p_WC);                          // C: coupler - rocker
      add_hinge(bodies[2], nullptr, Eigen::Vector3d(kGround, 0.0, 0.0));  // D: rocker - ground
    } else {
      Eigen::Vector3d p_WJ(kChainJoint1, 0.0, 0.0);
      for (int k = 1; k <= kChainRods; ++k) {
        add_hinge(bodies[k - 1], bodies[k], p_WJ);
        const Eigen::Vector3d p_WBcm = samples[k].p_WBcm;
        p_WJ = p_WJ + 2.0 * (p_WBcm - p_WJ);  // the rod's tip: its centre of mass is mid-rod
      }
    }
  }

  void step(int n) {
    for (int i = 0; i < n; ++i) {
      if (settings.quick) {
        dWorldQuickStep(world, h);
      } else {
        dWorldStep(world, h);
      }
    }
    const dReal* v = dBodyGetLinearVel(bodies.back());
    if (!std::isfinite(v[0] + v[1] + v[2])) throw std::runtime_error("ode: velocity is not finite");
  }

  BodySample sample(size_t i) const {
    BodySample s = samples[i];
    const dReal* p = dBodyGetPosition(bodies[i]);
    const dReal* R = dBodyGetRotation(bodies[i]);
    const dReal* v = dBodyGetLinearVel(bodies[i]);
    const dReal* w = dBodyGetAngularVel(bodies[i]);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) s.R_WB(r, c) = R[4 * r + c];
    }
    s.I_Bcm_B = s.I_Bcm_B.cwiseMax(kAxialInertiaFloor);
    s.p_WBcm = {p[0], p[1], p[2]};
    s.v_WBcm = {v[0], v[1], v[2]};
    s.w_WB = {w[0], w[1], w[2]};
    return s;
  }

  double energy() const {
    std::vector<BodySample> now;
    for (size_t i = 0; i < bodies.size(); ++i) now.push_back(sample(i));
    return energy_of(now);
  }

  // The largest separation of the two anchor points of any hinge (each anchor moves with its body).
  double closure() const {
    double worst = 0.0;
    for (dJointID joint : joints) {
      dVector3 a, b;
      dJointGetHingeAnchor(joint, a);
      dJointGetHingeAnchor2(joint, b);
      worst = std::max(worst, std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                                        (a[2] - b[2]) * (a[2] - b[2])));
    }
    return worst;
  }

  double probe() const {
    if (kind == ModelKind::chain13) return dBodyGetPosition(bodies.back())[1];
    const dReal* R = dBodyGetRotation(bodies[0]);
    return std::atan2(R[4], R[0]);  // the crank's x axis (first column) in the world xy plane
  }
};

Peer make_peer(const std::string& key, const std::string& settings_text, OdeSettings settings) {
  auto run = std::make_shared<OdeRun>();
  Peer peer;
  peer.engine = "ODE 0.16";
  peer.settings = settings_text;
  peer.key = key;
  peer.supports = [](ModelKind) { return true; };
  peer.build = [run, settings](ModelKind kind, double h) { run->build(kind, h, settings); };
  peer.step = [run](int n) { run->step(n); };
  peer.energy = [run] { return run->energy(); };
  peer.closure = [run] { return run->closure(); };
  peer.probe = [run] { return run->probe(); };
  return peer;
}

struct OdeLibrary {
  OdeLibrary() { dInitODE2(0); }
  ~OdeLibrary() { dCloseODE(); }
};

}  // namespace

PeerList make_ode_peers() {
  static OdeLibrary library;
  PeerList peers;
  peers.push_back(make_peer("ode-step", "dWorldStep, ERP 0.2, CFM 1e-10", {false, 0, 0.2, 1e-10}));
  peers.push_back(make_peer("ode-step-erp.8", "dWorldStep, ERP 0.8, CFM 1e-10", {false, 0, 0.8, 1e-10}));
  peers.push_back(make_peer("ode-quick", "dWorldQuickStep 20 it, ERP 0.2, CFM 1e-10", {true, 20, 0.2, 1e-10}));
  return peers;
}

}  // namespace hudsim::peers
