#include "dsl/dsl_units.h"

#include <fmt/format.h>

#include <cctype>
#include <numbers>

namespace hudsim::dsl {

Dim Dim::operator*(const Dim& o) const {
  Dim d;
  for (size_t i = 0; i < d.e.size(); ++i) d.e[i] = static_cast<int8_t>(e[i] + o.e[i]);
  return d;
}
Dim Dim::operator/(const Dim& o) const {
  Dim d;
  for (size_t i = 0; i < d.e.size(); ++i) d.e[i] = static_cast<int8_t>(e[i] - o.e[i]);
  return d;
}
Dim Dim::pow(int n) const {
  Dim d;
  for (size_t i = 0; i < d.e.size(); ++i) d.e[i] = static_cast<int8_t>(e[i] * n);
  return d;
}

namespace {
struct NamedDim {
  Dim dim;
  const char* name;
  const char* si;
};
const NamedDim kNamedDims[] = {
    {dims::none, "dimensionless", "1"},
    {dims::length, "length", "m"},
    {dims::area, "area", "m^2"},
    {dims::volume, "volume", "m^3"},
    {dims::mass, "mass", "kg"},
    {dims::time, "time", "s"},
    {dims::frequency, "frequency", "Hz"},
    {dims::angle, "angle", "rad"},
    {dims::velocity, "velocity", "m/s"},
    {dims::acceleration, "acceleration", "m/s^2"},
    {dims::angular_velocity, "angular velocity", "rad/s"},
    {dims::force, "force", "N"},
    {dims::torque, "torque", "N m"},
    {dims::pressure, "pressure", "Pa"},
    {dims::flow, "volume flow", "m^3/s"},
    {dims::density, "density", "kg/m^3"},
    {dims::stiffness, "stiffness", "N/m"},
    {dims::damping, "damping", "N s/m"},
    {dims::stiffness_per_area, "stiffness per area", "N/m^3"},
    {dims::damping_per_area, "damping per area", "N s/m^3"},
    {dims::power, "power", "W"},
    {dims::inertia, "moment of inertia", "kg m^2"},
    {dims::temperature, "temperature", "K"},
    {dims::heat_capacity, "heat capacity", "J/K"},
    {dims::thermal_conductance, "thermal conductance", "W/K"},
    {dims::specific_energy, "specific energy", "J/kg"},
};
constexpr const char* kBaseSymbols[5] = {"m", "kg", "s", "rad", "K"};

std::string formula(const Dim& d) {
  std::string out;
  for (size_t i = 0; i < d.e.size(); ++i) {
    if (d.e[i] == 0) continue;
    if (!out.empty()) out += ' ';
    out += kBaseSymbols[i];
    if (d.e[i] != 1) out += fmt::format("^{}", d.e[i]);
  }
  return out.empty() ? "1" : out;
}
}  // namespace

std::string Dim::name() const {
  for (const auto& n : kNamedDims)
    if (n.dim == *this) return n.name;
  return formula(*this);
}

std::string Dim::si_unit() const {
  for (const auto& n : kNamedDims)
    if (n.dim == *this) return n.si;
  return formula(*this);
}

const std::vector<UnitEntry>& unit_table() {
  constexpr double pi = std::numbers::pi;
  static const std::vector<UnitEntry> table = {
      {"m", 1.0, dims::length, "metre"},
      {"cm", 1e-2, dims::length, "centimetre"},
      {"mm", 1e-3, dims::length, "millimetre"},
      {"km", 1e3, dims::length, "kilometre"},
      {"kg", 1.0, dims::mass, "kilogram"},
      {"t", 1e3, dims::mass, "tonne"},
      {"g", 1e-3, dims::mass, "gram (fuel maps: g/kWh, g/h)"},
      {"s", 1.0, dims::time, "second"},
      {"ms", 1e-3, dims::time, "millisecond"},
      {"min", 60.0, dims::time, "minute"},
      {"h", 3600.0, dims::time, "hour (km/h is km / h)"},
      {"Hz", 1.0, dims::frequency, "hertz"},
      {"rad", 1.0, dims::angle, "radian"},
      {"deg", pi / 180.0, dims::angle, "degree"},
      {"arcmin", pi / 10800.0, dims::angle, "minute of arc"},
      {"rpm", 2.0 * pi / 60.0, dims::angular_velocity, "revolutions per minute"},
      {"N", 1.0, dims::force, "newton"},
      {"kN", 1e3, dims::force, "kilonewton"},
      {"Pa", 1.0, dims::pressure, "pascal"},
      {"kPa", 1e3, dims::pressure, "kilopascal"},
      {"bar", 1e5, dims::pressure, "bar"},
      {"MPa", 1e6, dims::pressure, "megapascal"},
      {"L", 1e-3, dims::volume, "litre"},
      {"mL", 1e-6, dims::volume, "millilitre"},
      {"W", 1.0, dims::power, "watt"},
      {"kW", 1e3, dims::power, "kilowatt"},
      {"J", 1.0, dims::torque, "joule (same dimension as N m)"},
      {"kWh", 3.6e6, dims::torque, "kilowatt hour (fuel maps: g/kWh)"},
      {"kJ", 1e3, dims::torque, "kilojoule"},
      {"MJ", 1e6, dims::torque, "megajoule"},
      {"K", 1.0, dims::temperature, "kelvin (absolute temperature: 95 C is 368.15 K)"},
      {"%", 0.01, dims::none, "percent"},
      {"degC", 1.0, dims::temperature,
       "degree Celsius, a temperature reading: 90 degC is 363.15 K; alone only (rates in K/s); as a step or "
       "deadband 1 degC is 1 K. Also written \u00b0C",
       273.15},
      {"\u00b0C", 1.0, dims::temperature, "degree Celsius (the same as degC)", 273.15},
  };
  return table;
}

std::optional<Unit> find_unit(std::string_view name) {
  for (const auto& u : unit_table())
    if (u.name == name) return Unit{u.factor, u.dim, u.offset};
  return std::nullopt;
}

bool is_offset_unit(std::string_view name) {
  auto u = find_unit(name);
  return u && u->offset != 0.0;
}

std::optional<Unit> parse_unit(std::string_view text) {
  {
    size_t b = text.find_first_not_of(' '), e = text.find_last_not_of(' ');
    std::string_view whole = b == std::string_view::npos ? std::string_view{} : text.substr(b, e - b + 1);
    if (is_offset_unit(whole)) return find_unit(whole);
  }
  Unit result;
  size_t i = 0;
  bool divide = false;
  bool any = false;
  auto skip = [&] {
    while (i < text.size() && (text[i] == ' ' || text[i] == '*')) ++i;
  };
  skip();
  while (i < text.size()) {
    if (text[i] == '/') {
      if (divide || !any) return std::nullopt;
      divide = true;
      ++i;
      skip();
      continue;
    }
    size_t start = i;
    if (text[i] == '%') {
      ++i;
    } else {
      while (i < text.size() && std::isalpha(static_cast<unsigned char>(text[i]))) ++i;
    }
    if (i == start) return std::nullopt;
    auto unit = find_unit(text.substr(start, i - start));
    if (!unit || unit->offset != 0.0) return std::nullopt;  // degC stands alone
    int power = 1;
    if (i < text.size() && text[i] == '^') {
      ++i;
      bool negative = i < text.size() && text[i] == '-';
      if (negative) ++i;
      if (i >= text.size() || !std::isdigit(static_cast<unsigned char>(text[i]))) return std::nullopt;
      power = text[i++] - '0';
      if (negative) power = -power;
    }
    double factor = 1.0;
    for (int k = 0; k < (power < 0 ? -power : power); ++k) factor *= unit->factor;
    if (power < 0) factor = 1.0 / factor;
    Dim dim = unit->dim.pow(power);
    if (divide) {
      result.factor /= factor;
      result.dim = result.dim / dim;
      divide = false;
    } else {
      result.factor *= factor;
      result.dim = result.dim * dim;
    }
    any = true;
    skip();
  }
  if (!any || divide) return std::nullopt;
  return result;
}

}  // namespace hudsim::dsl
