// ODE's collision spaces as a module opened on first use (contact_ode_api.h): the one file that
// calls ODE. Built as hudsim_ode.so, not into the physics library.
#include <ode/ode.h>

#include <algorithm>
#include <cstdint>

#include "physics/contact/contact_ode_api.h"

namespace {

using hudsim::physics::contact::ProxyPair;

constexpr unsigned long kDynamicBit = 1ul;
constexpr unsigned long kStaticBit = 2ul;

const char* init() {
  if (dInitODE2(0) == 0) return "dInitODE2 failed";
  if (dCheckConfiguration("ODE_double_precision") != 1) {
    dCloseODE();
    return "the ODE library is not built in double precision";
  }
  return nullptr;
}

void close() { dCloseODE(); }

void attach_thread() { dAllocateODEDataForThread(dAllocateMaskAll); }

dxSpace* make_space(bool hash) {
  dSpaceID space = hash ? dHashSpaceCreate(nullptr) : dSweepAndPruneSpaceCreate(nullptr, dSAP_AXES_XYZ);
  dSpaceSetCleanup(space, 1);  // the space destroys its geoms
  return space;
}

void destroy_space(dxSpace* space) { dSpaceDestroy(space); }

void set_hash_levels(dxSpace* space, int min_level, int max_level) {
  if (dSpaceGetClass(space) == dHashSpaceClass) dHashSpaceSetLevels(space, min_level, max_level);
}

dxGeom* add_box(dxSpace* space, int index, bool is_static) {
  dGeomID g = dCreateBox(space, 1.0, 1.0, 1.0);
  dGeomSetData(g, reinterpret_cast<void*>(static_cast<std::intptr_t>(index)));
  dGeomSetCategoryBits(g, is_static ? kStaticBit : kDynamicBit);
  dGeomSetCollideBits(g, is_static ? kDynamicBit : (kDynamicBit | kStaticBit));
  return g;
}

void place_box(dxGeom* g, const double centre[3], const double lengths[3]) {
  dGeomBoxSetLengths(g, lengths[0], lengths[1], lengths[2]);
  dGeomSetPosition(g, centre[0], centre[1], centre[2]);
}

void near_callback(void* data, dGeomID a, dGeomID b) {
  auto* out = static_cast<std::vector<ProxyPair>*>(data);
  const int ia = static_cast<int>(reinterpret_cast<std::intptr_t>(dGeomGetData(a)));
  const int ib = static_cast<int>(reinterpret_cast<std::intptr_t>(dGeomGetData(b)));
  out->emplace_back(std::min(ia, ib), std::max(ia, ib));
}

void collide(dxSpace* space, std::vector<ProxyPair>* out) { dSpaceCollide(space, out, &near_callback); }

const hudsim::physics::contact::OdeApi kApi{&init,    &close,           &attach_thread, &make_space, &destroy_space,
                                            &set_hash_levels, &add_box, &place_box,     &collide};

}  // namespace

extern "C" __attribute__((visibility("default"))) const hudsim::physics::contact::OdeApi* hudsim_ode_api() {
  return &kApi;
}
