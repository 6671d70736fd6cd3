#include "physics/contact/contact_broadphase.h"

#include <ode/ode.h>

#include <algorithm>
#include <atomic>
#include <mutex>
#include <stdexcept>

namespace hudsim::physics::contact {
namespace {

std::mutex g_ode_mutex;
std::weak_ptr<OdeLibrary> g_ode;
std::atomic<int> g_ode_generation{0};  // incremented at every dInitODE2

constexpr unsigned long kDynamicBit = 1ul;
constexpr unsigned long kStaticBit = 2ul;

}  // namespace

OdeLibrary::OdeLibrary() {
  if (dInitODE2(0) == 0) throw std::runtime_error("contact: dInitODE2 failed");
  ++g_ode_generation;
  if (dCheckConfiguration("ODE_double_precision") != 1) {
    dCloseODE();
    throw std::runtime_error("contact: the ODE library is not built in double precision");
  }
}

OdeLibrary::~OdeLibrary() { dCloseODE(); }

std::shared_ptr<OdeLibrary> OdeLibrary::acquire() {
  std::lock_guard<std::mutex> lock(g_ode_mutex);
  std::shared_ptr<OdeLibrary> lib = g_ode.lock();
  if (!lib) {
    lib = std::shared_ptr<OdeLibrary>(new OdeLibrary());
    g_ode = lib;
  }
  attach_thread();
  return lib;
}

void OdeLibrary::attach_thread() {
  // The flag is per thread; re-attaching after a dCloseODE/dInitODE2 cycle is harmless.
  thread_local int attached_to = 0;
  const int current = g_ode_generation.load();
  if (attached_to != current) {
    dAllocateODEDataForThread(dAllocateMaskAll);
    attached_to = current;
  }
}

Broadphase::Broadphase(std::span<const bool> is_static, Kind kind) : ode_(OdeLibrary::acquire()) {
  space_ = kind == Kind::kHash ? dHashSpaceCreate(nullptr) : dSweepAndPruneSpaceCreate(nullptr, dSAP_AXES_XYZ);
  dSpaceSetCleanup(space_, 1);  // the space destroys its geoms
  geoms_.reserve(is_static.size());
  for (std::size_t i = 0; i < is_static.size(); ++i) {
    dGeomID g = dCreateBox(space_, 1.0, 1.0, 1.0);
    dGeomSetData(g, reinterpret_cast<void*>(static_cast<std::intptr_t>(i)));
    dGeomSetCategoryBits(g, is_static[i] ? kStaticBit : kDynamicBit);
    dGeomSetCollideBits(g, is_static[i] ? kDynamicBit : (kDynamicBit | kStaticBit));
    geoms_.push_back(g);
  }
}

Broadphase::~Broadphase() {
  if (space_ != nullptr) dSpaceDestroy(space_);
}

void Broadphase::set_hash_levels(int min_level, int max_level) {
  if (dSpaceGetClass(space_) == dHashSpaceClass) dHashSpaceSetLevels(space_, min_level, max_level);
}

void Broadphase::set_aabb(std::size_t i, const Eigen::Vector3d& centre, const Eigen::Vector3d& half) {
  dGeomID g = geoms_[i];
  // ODE wants positive lengths; a degenerate (flat) box keeps a tiny thickness.
  constexpr double kMin = 1e-9;
  dGeomBoxSetLengths(g, std::max(2.0 * half.x(), kMin), std::max(2.0 * half.y(), kMin), std::max(2.0 * half.z(), kMin));
  dGeomSetPosition(g, centre.x(), centre.y(), centre.z());
}

void Broadphase::near_callback(void* data, dxGeom* a, dxGeom* b) {
  auto* out = static_cast<std::vector<ProxyPair>*>(data);
  const int ia = static_cast<int>(reinterpret_cast<std::intptr_t>(dGeomGetData(a)));
  const int ib = static_cast<int>(reinterpret_cast<std::intptr_t>(dGeomGetData(b)));
  out->emplace_back(std::min(ia, ib), std::max(ia, ib));
}

void Broadphase::collide(std::vector<ProxyPair>& out) {
  OdeLibrary::attach_thread();
  out.clear();
  dSpaceCollide(space_, &out, &Broadphase::near_callback);
  std::sort(out.begin(), out.end());
}

}  // namespace hudsim::physics::contact
