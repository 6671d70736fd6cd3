// Typed description of gauges, images, messages, banners, viewing geometry.
// Plain data in SI units, filled by the hud schema loader in dsl/.
#pragma once

#include <string>
#include <vector>

namespace hudsim::dsl {

struct HudLayout {
  bool empty() const { return true; }
};

}  // namespace hudsim::dsl
