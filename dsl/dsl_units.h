// Units and dimensions. A dimension is an exponent vector over the base quantities
// length, mass, time, angle and temperature (angle is kept as a base so that `deg` never silently
// passes for a ratio); values are converted to SI (m, kg, s, rad, K) when they are read.
// Units are factors, with one exception: degC (also written °C) is a temperature READING,
// SI = written + 273.15 K. It stands alone (no products, quotients or powers: a rate is K/s), and
// where the language reads a difference (tick steps, deadbands) 1 degC counts as 1 K.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hudsim::dsl {

struct Dim {
  std::array<int8_t, 5> e{};  // exponents of length, mass, time, angle, temperature
  static constexpr Dim of(int length, int mass, int time, int angle, int temperature = 0) {
    Dim d;
    d.e = {static_cast<int8_t>(length), static_cast<int8_t>(mass), static_cast<int8_t>(time),
           static_cast<int8_t>(angle), static_cast<int8_t>(temperature)};
    return d;
  }
  bool operator==(const Dim&) const = default;
  Dim operator*(const Dim& o) const;
  Dim operator/(const Dim& o) const;
  Dim pow(int n) const;
  bool dimensionless() const { return e == std::array<int8_t, 5>{}; }
  // "length", "velocity", "pressure", ... or a formula "m^2 kg s^-2" for unnamed dimensions.
  std::string name() const;
  // The SI unit spelled in the language ("m/s", "rad/s", "Pa", "1").
  std::string si_unit() const;
};

namespace dims {
inline constexpr Dim none = Dim::of(0, 0, 0, 0);
inline constexpr Dim length = Dim::of(1, 0, 0, 0);
inline constexpr Dim area = Dim::of(2, 0, 0, 0);
inline constexpr Dim volume = Dim::of(3, 0, 0, 0);
inline constexpr Dim mass = Dim::of(0, 1, 0, 0);
inline constexpr Dim time = Dim::of(0, 0, 1, 0);
inline constexpr Dim frequency = Dim::of(0, 0, -1, 0);
inline constexpr Dim angle = Dim::of(0, 0, 0, 1);
inline constexpr Dim velocity = Dim::of(1, 0, -1, 0);
inline constexpr Dim acceleration = Dim::of(1, 0, -2, 0);
inline constexpr Dim angular_velocity = Dim::of(0, 0, -1, 1);
inline constexpr Dim force = Dim::of(1, 1, -2, 0);
inline constexpr Dim torque = Dim::of(2, 1, -2, 0);
inline constexpr Dim pressure = Dim::of(-1, 1, -2, 0);
inline constexpr Dim flow = Dim::of(3, 0, -1, 0);
inline constexpr Dim density = Dim::of(-3, 1, 0, 0);
inline constexpr Dim stiffness = Dim::of(0, 1, -2, 0);
inline constexpr Dim damping = Dim::of(0, 1, -1, 0);
inline constexpr Dim stiffness_per_area = Dim::of(-2, 1, -2, 0);  // N/m^3 (subgrade, bearing)
inline constexpr Dim damping_per_area = Dim::of(-2, 1, -1, 0);    // N s/m^3
inline constexpr Dim power = Dim::of(2, 1, -3, 0);
inline constexpr Dim inertia = Dim::of(2, 1, 0, 0);
inline constexpr Dim temperature = Dim::of(0, 0, 0, 0, 1);           // K (absolute; no offset units)
inline constexpr Dim heat_capacity = Dim::of(2, 1, -2, 0, -1);       // J/K
inline constexpr Dim thermal_conductance = Dim::of(2, 1, -3, 0, -1); // W/K
inline constexpr Dim specific_energy = Dim::of(2, 0, -2, 0);         // J/kg
}  // namespace dims

// A unit: SI value = factor * written value.
struct Unit {
  double factor = 1.0;
  Dim dim;
  double offset = 0.0;  // SI = factor * written + offset (degC only)
};

// One named unit of the table (m, km/h is written as km/h = km / h, ...).
struct UnitEntry {
  std::string_view name;
  double factor;
  Dim dim;
  std::string_view doc;
  double offset = 0.0;  // degC: 273.15
};
const std::vector<UnitEntry>& unit_table();
std::optional<Unit> find_unit(std::string_view name);

// Is this unit name an offset unit (degC, °C)? Such a unit cannot be combined with others.
bool is_offset_unit(std::string_view name);

// Parses a whole unit expression such as "km/h", "N m", "L/min", "m^3", "kg m/s^2" (or "°C" alone).
// Used by the tests and tools; the parser builds units token by token with the same rules.
std::optional<Unit> parse_unit(std::string_view text);

}  // namespace hudsim::dsl
