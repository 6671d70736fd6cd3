#include "physics/contact/contact_broadphase.h"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <stdexcept>

#include "hud/image/lazy_module.h"

namespace hudsim::physics::contact {
namespace {

std::mutex g_ode_mutex;
std::weak_ptr<OdeLibrary> g_ode;
std::atomic<int> g_ode_generation{0};  // incremented at every dInitODE2

const image::LazyModule& ode_module() {
  static const image::LazyModule module(HUDSIM_ODE_MODULE_NAME, HUDSIM_ODE_MODULE);
  return module;
}

}  // namespace

const OdeApi& OdeLibrary::api() {
  using ApiFn = const OdeApi* (*)();
  static const OdeApi* const table = reinterpret_cast<ApiFn>(ode_module().symbol("hudsim_ode_api"))();
  return *table;
}

OdeLibrary::OdeLibrary() {
  if (const char* why = api().init()) throw std::runtime_error(std::string("contact: ") + why);
  ++g_ode_generation;
}

OdeLibrary::~OdeLibrary() { api().close(); }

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
    api().attach_thread();
    attached_to = current;
  }
}

Broadphase::Broadphase(std::span<const bool> is_static, Kind kind) : ode_(OdeLibrary::acquire()) {
  const OdeApi& ode = OdeLibrary::api();
  space_ = ode.make_space(kind == Kind::kHash);
  geoms_.reserve(is_static.size());
  for (std::size_t i = 0; i < is_static.size(); ++i) geoms_.push_back(ode.add_box(space_, static_cast<int>(i), is_static[i]));
}

Broadphase::~Broadphase() {
  if (space_ != nullptr) OdeLibrary::api().destroy_space(space_);
}

void Broadphase::set_hash_levels(int min_level, int max_level) {
  OdeLibrary::api().set_hash_levels(space_, min_level, max_level);
}

void Broadphase::set_aabb(std::size_t i, const Eigen::Vector3d& centre, const Eigen::Vector3d& half) {
  // ODE wants positive lengths; a degenerate (flat) box keeps a tiny thickness.
  constexpr double kMin = 1e-9;
  const double c[3] = {centre.x(), centre.y(), centre.z()};
  const double lengths[3] = {std::max(2.0 * half.x(), kMin), std::max(2.0 * half.y(), kMin), std::max(2.0 * half.z(), kMin)};
  OdeLibrary::api().place_box(geoms_[i], c, lengths);
}

void Broadphase::collide(std::vector<ProxyPair>& out) {
  OdeLibrary::attach_thread();
  out.clear();
  OdeLibrary::api().collide(space_, &out);
  std::sort(out.begin(), out.end());
}

}  // namespace hudsim::physics::contact
