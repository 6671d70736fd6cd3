// The ODE calls of the broadphase, as the table the module hudsim_ode exports
// (contact_ode_module.cpp): ODE is loaded when the first broadphase is made, not at every
// program's start (hud/image/lazy_module.h says why).
#pragma once

#include <utility>
#include <vector>

struct dxSpace;
struct dxGeom;

namespace hudsim::physics::contact {

using ProxyPair = std::pair<int, int>;  // first < second

struct OdeApi {
  const char* (*init)();   // dInitODE2 and the double-precision check: nullptr, or why not
  void (*close)();         // dCloseODE
  void (*attach_thread)(); // ODE's per-thread collision data for the calling thread
  dxSpace* (*make_space)(bool hash);  // a hash space, or sweep-and-prune on x, y and z
  void (*destroy_space)(dxSpace* space);  // and its geoms
  void (*set_hash_levels)(dxSpace* space, int min_level, int max_level);  // hash spaces only
  // A unit box geom carrying `index`; static boxes only pair with dynamic ones.
  dxGeom* (*add_box)(dxSpace* space, int index, bool is_static);
  void (*place_box)(dxGeom* box, const double centre[3], const double lengths[3]);
  // Appends the indices of the overlapping boxes (unsorted) to `out`.
  void (*collide)(dxSpace* space, std::vector<ProxyPair>* out);
};

}  // namespace hudsim::physics::contact

extern "C" const hudsim::physics::contact::OdeApi* hudsim_ode_api();
