// The preview's sliders (hudsnap --preview): one per signal a layout reads, over the sensor's declared
// range (or the range of the first gauge showing it), starting at the sensor's nominal value (mid-range
// when the input names no machine), labelled with the value in the sensor's display unit.
#pragma once

#include <string>
#include <vector>

#include "dsl/desc_hud.h"
#include "dsl/desc_sensors.h"
#include "hud/hud_primitives.h"

namespace hudsim::hud {

struct Slider {
  std::string signal;
  double lo = 0.0, hi = 1.0;  // SI
  double nominal = 0.5;       // SI, where the slider starts
  dsl::DisplayUnit unit;      // the label's unit: display = value * scale + offset
  bool discrete = false;      // whole values only (gear): one position per value
  int steps = 1000;           // positions 0..steps

  double value(int position) const;     // SI value at a position (clamped to 0..steps)
  int position(double value) const;     // nearest position of an SI value
  std::string label(double value) const;  // "cabin.roll 2.3 deg", "gear 2", "fuel.level 62 %"
};

// One slider per HudModel signal, in slot order. `sensors` may be null (a layout without a machine).
std::vector<Slider> preview_sliders(const HudModel& model, const dsl::SensorCatalogue* sensors);

}  // namespace hudsim::hud
