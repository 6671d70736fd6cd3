// Broadphase with ODE's collision spaces only (no ODE dynamics anywhere): each collision box has
// an axis-aligned proxy box geom (dCreateBox, identity rotation, sized to the box's world AABB) in
// an ODE space (dSweepAndPruneSpace by default, or dHashSpace); dSpaceCollide yields the pairs of
// proxies whose AABBs overlap. Static proxies never pair with each other (category/collide bits).
// The pairs are returned sorted, so the result does not depend on the space kind or its order.
// Why sweep-and-prune by default (tests/bench/contact_bench.cpp, 1,000 boxes, 2,842 pairs): ODE's
// SAP space took 0.37-0.40 ms and 13 heap allocations per dSpaceCollide, its hash space
// 0.87-1.05 ms and about 4,300 allocations (per-geom cell nodes) whatever the levels. The
// allocations are ODE's own; this code allocates nothing per call.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <span>
#include <utility>
#include <vector>

#include "physics/contact/contact_ode_api.h"

namespace hudsim::physics::contact {

// ODE initialised once per process while any user holds it: its module (hudsim_ode, opened on the
// first acquire), dInitODE2 on the first acquire, dCloseODE when the last holder goes away. Throws
// if the module cannot be loaded or the ODE library is not double precision.
class OdeLibrary {
 public:
  static std::shared_ptr<OdeLibrary> acquire();
  ~OdeLibrary();
  OdeLibrary(const OdeLibrary&) = delete;
  OdeLibrary& operator=(const OdeLibrary&) = delete;
  // Allocates ODE's per-thread collision data for the calling thread (once per thread).
  static void attach_thread();
  // The module's calls (valid while a holder exists).
  static const OdeApi& api();

 private:
  OdeLibrary();
};

class Broadphase {
 public:
  enum class Kind { kHash, kSweepAndPrune };
  // One proxy per entry of is_static (true = world geometry that never moves with a body).
  Broadphase(std::span<const bool> is_static, Kind kind = Kind::kSweepAndPrune);
  ~Broadphase();
  Broadphase(const Broadphase&) = delete;
  Broadphase& operator=(const Broadphase&) = delete;

  std::size_t size() const { return geoms_.size(); }
  // Hash space only: cell sizes 2^min .. 2^max m (ODE's default is -3 .. 10). No effect on
  // sweep-and-prune.
  void set_hash_levels(int min_level, int max_level);
  // Places proxy i as the AABB centre +- half.
  void set_aabb(std::size_t i, const Eigen::Vector3d& centre, const Eigen::Vector3d& half);
  // Clears out and fills it with the overlapping proxy pairs (sorted). Does not allocate while
  // out has the capacity (reserve it); grows it otherwise.
  void collide(std::vector<ProxyPair>& out);

 private:
  std::shared_ptr<OdeLibrary> ode_;
  dxSpace* space_ = nullptr;
  std::vector<dxGeom*> geoms_;
};

}  // namespace hudsim::physics::contact
