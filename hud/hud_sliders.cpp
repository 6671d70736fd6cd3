// The preview's sliders: range, start and label of each signal a layout reads.
#include "hud/hud_sliders.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace hudsim::hud {
namespace {

// The range and display unit of the first gauge reading `slot` (its source or its `when`).
bool gauge_range(const HudModel& m, int slot, Slider& s) {
  for (std::size_t i = 0; i < m.gauge_count(); ++i) {
    const auto& g = m.layout().gauges[i];
    const auto& cs = m.condition_slots(i);
    if (m.source_slot(i) != slot && std::find(cs.begin(), cs.end(), slot) == cs.end()) continue;
    const bool source = m.source_slot(i) == slot;
    auto take = [&](double lo, double hi) {
      s.lo = lo, s.hi = hi;
      if (source) s.unit = g.unit;
      return true;
    };
    if (auto* d = std::get_if<dsl::AnalogDialDesc>(&g.body)) return take(d->range.lo, d->range.hi);
    if (auto* d = std::get_if<dsl::BarDesc>(&g.body)) return take(d->range.lo, d->range.hi);
    if (auto* d = std::get_if<dsl::ArcDesc>(&g.body)) return take(d->range.lo, d->range.hi);
    if (auto* d = std::get_if<dsl::InclinometerDesc>(&g.body)) return take(-d->range, d->range);
    if (auto* d = std::get_if<dsl::GearSignDesc>(&g.body); d && !d->gears.empty()) {
      s.discrete = true;
      return take(d->gears.front().value, d->gears.back().value);
    }
    if (auto* d = std::get_if<dsl::DigitalDesc>(&g.body))
      return d->range.hi > d->range.lo ? take(d->range.lo, d->range.hi) : take(0.0, 1000.0);
  }
  return false;
}

}  // namespace

double Slider::value(int position) const {
  const double f = steps > 0 ? std::clamp(position, 0, steps) / static_cast<double>(steps) : 0.0;
  double v = lo + (hi - lo) * f;
  return discrete ? std::round(v) : v;
}

int Slider::position(double v) const {
  if (!(hi > lo) || !std::isfinite(v)) return 0;
  return static_cast<int>(std::lround(steps * (std::clamp(v, lo, hi) - lo) / (hi - lo)));
}

std::string Slider::label(double v) const {
  const double shown = v * unit.scale + unit.offset;
  const double span = std::abs((hi - lo) * unit.scale);
  // Enough decimals to tell neighbouring positions apart, at most 2.
  const int decimals = discrete ? 0 : span >= 100 ? 0 : span >= 10 ? 1 : 2;
  std::string number = fmt::format("{:.{}f}", shown, decimals);
  if (number.find_first_of("123456789") == std::string::npos && !number.empty() && number[0] == '-')
    number.erase(0, 1);  // no "-0.0"
  return unit.name.empty() ? fmt::format("{} {}", signal, number) : fmt::format("{} {} {}", signal, number, unit.name);
}

std::vector<Slider> preview_sliders(const HudModel& model, const dsl::SensorCatalogue* sensors) {
  std::vector<Slider> out;
  for (std::size_t k = 0; k < model.signals().size(); ++k) {
    Slider s;
    s.signal = model.signals()[k];
    const dsl::SensorDesc* d = sensors ? sensors->find(s.signal) : nullptr;
    if (d && d->hi > d->lo) {
      s.lo = d->lo, s.hi = d->hi;
      s.unit = {d->unit, d->unit_factor != 0 ? 1.0 / d->unit_factor : 1.0, 0.0};
      s.discrete = d->discrete;
      s.nominal = d->nominal;
    } else {
      gauge_range(model, static_cast<int>(k), s);
      s.nominal = 0.5 * (s.lo + s.hi);
    }
    if (s.discrete) {
      s.lo = std::ceil(s.lo), s.hi = std::floor(s.hi);
      s.steps = std::max(1, static_cast<int>(s.hi - s.lo));
      s.nominal = std::round(s.nominal);
    }
    s.nominal = std::clamp(s.nominal, std::min(s.lo, s.hi), std::max(s.lo, s.hi));
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace hudsim::hud
