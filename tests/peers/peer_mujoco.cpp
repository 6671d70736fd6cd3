// MuJoCo column: the two models as MJCF (generated from peers.h), reduced (joint) coordinates; the
// four-bar loop is closed by an equality constraint `connect` between the coupler tip and the rocker tip.
#include "peers.h"

#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace hudsim::peers {
namespace {

std::string& last_warning() {
  static std::string text;
  return text;
}

enum class Integrator { euler, rk4, implicit };

struct MujocoSettings {
  Integrator integrator;
  bool stiff_equality;  // solref = (2h, 1), solimp = (0.99, 0.999, 0.001); else MuJoCo's defaults
};

std::string num(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}
std::string vec3(const Eigen::Vector3d& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }

std::string rod_body_xml(const std::string& name, double length, const Eigen::Vector3d& p_PJ) {
  return "<body name=\"" + name + "\" pos=\"" + vec3(p_PJ) + "\">" + "<joint name=\"" + name +
         "\" type=\"hinge\" axis=\"0 0 1\"/>" + "<inertial pos=\"" + num(0.5 * length) + " 0 0\" mass=\"" +
         num(kRodMass) + "\" diaginertia=\"" + vec3(rod_inertia(length, kAxialInertiaFloor)) + "\"/>";
}

std::string model_xml(ModelKind kind, double h, const MujocoSettings& settings) {
  static const char* integrator_names[] = {"Euler", "RK4", "implicit"};
  std::string xml = "<mujoco model=\"" + std::string(model_name(kind)) + "\">";
  xml += "<option timestep=\"" + num(h) + "\" gravity=\"0 " + num(-kGravity) + " 0\" integrator=\"" +
         integrator_names[static_cast<int>(settings.integrator)] + "\" solver=\"Newton\"/>";
  xml += "<worldbody>";
  if (kind == ModelKind::four_bar) {
    xml += rod_body_xml("crank", kCrank, Eigen::Vector3d::Zero());
    xml += rod_body_xml("coupler", kCoupler, Eigen::Vector3d(kCrank, 0, 0)) + "</body></body>";
    xml += rod_body_xml("rocker", kRocker, Eigen::Vector3d(kGround, 0, 0)) + "</body>";
  } else {
    xml += "<body name=\"base\" pos=\"0 0 0\"><freejoint/><inertial pos=\"0 0 0\" mass=\"" + num(kBaseMass) +
           "\" diaginertia=\"" + vec3(base_inertia()) + "\"/>";
    for (int k = 0; k < kChainRods; ++k) {
      xml += rod_body_xml("rod" + std::to_string(k + 1), kChainRod,
                          Eigen::Vector3d(k == 0 ? kChainJoint1 : kChainRod, 0, 0));
    }
    for (int k = 0; k <= kChainRods; ++k) xml += "</body>";
  }
  xml += "</worldbody>";
  if (kind == ModelKind::four_bar) {
    xml += "<equality><connect body1=\"coupler\" body2=\"rocker\" anchor=\"" + num(kCoupler) + " 0 0\"";
    if (settings.stiff_equality) xml += " solref=\"" + num(2.0 * h) + " 1\" solimp=\"0.99 0.999 0.001\"";
    xml += "/></equality>";
  }
  xml += "</mujoco>";
  return xml;
}

struct MujocoRun {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  ModelKind kind{};
  ~MujocoRun() { release(); }
  void release() {
    if (d) mj_deleteData(d);
    if (m) mj_deleteModel(m);
    d = nullptr;
    m = nullptr;
  }

  void build(ModelKind model_kind, double h, const MujocoSettings& settings) {
    release();
    kind = model_kind;
    const std::string xml = model_xml(kind, h, settings);
    mjVFS vfs;
    mj_defaultVFS(&vfs);
    const char* file = "peer_model.xml";
    if (mj_makeEmptyFileVFS(&vfs, file, static_cast<int>(xml.size())) != 0) {
      throw std::runtime_error("mujoco: cannot create the in-memory model file");
    }
    const int index = mj_findFileVFS(&vfs, file);
    std::copy(xml.begin(), xml.end(), static_cast<char*>(vfs.filedata[index]));
    char error[1000] = "";
    m = mj_loadXML(file, &vfs, error, sizeof error);
    mj_deleteVFS(&vfs);
    if (!m) throw std::runtime_error(std::string("mujoco: model does not compile: ") + error);
    d = mj_makeData(m);
    mj_resetData(m, d);
    if (kind == ModelKind::four_bar) {
      const FourBarPose pose = four_bar_initial_pose();
      d->qpos[0] = pose.crank;
      d->qpos[1] = pose.coupler - pose.crank;
      d->qpos[2] = pose.rocker;
      // The anchor on each body, in that body's frame: the coupler tip and the rocker tip.
      double* anchors = m->eq_data;
      anchors[0] = kCoupler, anchors[1] = 0, anchors[2] = 0;
      anchors[3] = kRocker, anchors[4] = 0, anchors[5] = 0;
    } else {
      for (int k = 0; k < kChainRods; ++k) {
        d->qpos[7 + k] = kChainQ0;
        d->qvel[6 + k] = kChainQd0;
      }
    }
    observe_kinematics();
  }

  void step(int n) {
    for (int i = 0; i < n; ++i) mj_step(m, d);
    if (d->warning[mjWARN_BADQACC].number || d->warning[mjWARN_BADQPOS].number ||
        d->warning[mjWARN_BADQVEL].number) {
      throw std::runtime_error("mujoco: " + last_warning());
    }
  }

  // After mj_step the position-derived fields belong to the previous state: recompute them.
  void observe_kinematics() {
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_comVel(m, d);
  }

  double energy() {
    observe_kinematics();
    std::vector<BodySample> bodies;
    for (int b = 1; b < m->nbody; ++b) {
      BodySample s;
      s.mass = m->body_mass[b];
      s.I_Bcm_B = Eigen::Vector3d(m->body_inertia + 3 * b);
      s.R_WB = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->ximat + 9 * b);
      s.p_WBcm = Eigen::Vector3d(d->xipos + 3 * b);
      // cvel is the spatial velocity [w; v] of the body at the centre of mass of its root subtree.
      const Eigen::Vector3d w_WB(d->cvel + 6 * b), v_WO(d->cvel + 6 * b + 3);
      const Eigen::Vector3d p_WO(d->subtree_com + 3 * m->body_rootid[b]);
      s.w_WB = w_WB;
      s.v_WBcm = v_WO + w_WB.cross(s.p_WBcm - p_WO);
      bodies.push_back(s);
    }
    return energy_of(bodies);
  }

  double closure() {
    if (kind != ModelKind::four_bar) return 0.0;  // a tree in joint coordinates: no constraint to violate
    observe_kinematics();
    const int coupler = m->eq_obj1id[0], rocker = m->eq_obj2id[0];
    auto anchor_W = [&](int body, const double* anchor_B) {
      const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_WB(d->xmat + 9 * body);
      return Eigen::Vector3d(Eigen::Vector3d(d->xpos + 3 * body) + R_WB * Eigen::Vector3d(anchor_B));
    };
    return (anchor_W(coupler, m->eq_data) - anchor_W(rocker, m->eq_data + 3)).norm();
  }

  double probe() {
    if (kind == ModelKind::four_bar) return d->qpos[0];
    observe_kinematics();
    return d->xipos[3 * (m->nbody - 1) + 1];
  }
};

Peer make_peer(const std::string& key, const std::string& settings_text, MujocoSettings settings,
               bool chain_too) {
  auto run = std::make_shared<MujocoRun>();
  Peer peer;
  peer.engine = std::string("MuJoCo ") + mj_versionString();
  peer.settings = settings_text;
  peer.key = key;
  peer.supports = [chain_too](ModelKind kind) { return kind == ModelKind::four_bar || chain_too; };
  peer.build = [run, settings](ModelKind kind, double h) { run->build(kind, h, settings); };
  peer.step = [run](int n) { run->step(n); };
  peer.energy = [run] { return run->energy(); };
  peer.closure = [run] { return run->closure(); };
  peer.probe = [run] { return run->probe(); };
  return peer;
}

}  // namespace

PeerList make_mujoco_peers() {
  mju_user_warning = [](const char* message) { last_warning() = message; };
  PeerList peers;
  const std::string stiff = ", four-bar connect solref (2h, 1) solimp (0.99, 0.999, 0.001)";
  peers.push_back(make_peer("mj-euler-dflt", "Euler, Newton solver, default connect solref (0.02, 1)",
                            {Integrator::euler, false}, false));
  peers.push_back(make_peer("mj-euler", "Euler, Newton solver" + stiff, {Integrator::euler, true}, true));
  peers.push_back(make_peer("mj-rk4", "RK4, Newton solver" + stiff, {Integrator::rk4, true}, true));
  peers.push_back(
      make_peer("mj-implicit", "implicit, Newton solver" + stiff, {Integrator::implicit, true}, true));
  return peers;
}

}  // namespace hudsim::peers
