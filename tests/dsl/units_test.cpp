// Unit conversion table: every unit of the issue converts to SI with the right factor and dimension.
#include <gtest/gtest.h>

#include <numbers>

#include "dsl/dsl.h"

using namespace hudsim::dsl;

namespace {
struct Row {
  const char* unit;
  double si_per_unit;
  Dim dim;
};
constexpr double pi = std::numbers::pi;
const Row kRows[] = {
    {"m", 1.0, dims::length},
    {"cm", 0.01, dims::length},
    {"mm", 0.001, dims::length},
    {"km", 1000.0, dims::length},
    {"km/h", 1000.0 / 3600.0, dims::velocity},
    {"m/s", 1.0, dims::velocity},
    {"deg", pi / 180.0, dims::angle},
    {"rad", 1.0, dims::angle},
    {"rpm", 2.0 * pi / 60.0, dims::angular_velocity},
    {"rad/s", 1.0, dims::angular_velocity},
    {"kg", 1.0, dims::mass},
    {"t", 1000.0, dims::mass},
    {"N", 1.0, dims::force},
    {"kN", 1000.0, dims::force},
    {"N m", 1.0, dims::torque},
    {"Pa", 1.0, dims::pressure},
    {"kPa", 1e3, dims::pressure},
    {"bar", 1e5, dims::pressure},
    {"MPa", 1e6, dims::pressure},
    {"L", 1e-3, dims::volume},
    {"m^3", 1.0, dims::volume},
    {"L/min", 1e-3 / 60.0, dims::flow},
    {"s", 1.0, dims::time},
    {"ms", 1e-3, dims::time},
    {"min", 60.0, dims::time},
    {"%", 0.01, dims::none},
    {"m/s^2", 1.0, dims::acceleration},
    {"kg/m^3", 1.0, dims::density},
    {"N s/m", 1.0, dims::damping},
    {"kg m^2", 1.0, dims::inertia},
    {"deg/s", pi / 180.0, dims::angular_velocity},
    {"K", 1.0, dims::temperature},
};

// Parses `v = <number> <unit>` through the whole language and returns the SI value.
Expr parse_value(const std::string& text, Session& s) {
  int src = s.sources.add("<test>", text);
  Expr x;
  EXPECT_TRUE(parse_expr(s.sources, src, s.diags, x)) << text << "\n" << s.diags.render_text();
  return x;
}
}  // namespace

TEST(Units, TableConvertsToSi) {
  for (const Row& row : kRows) {
    auto u = parse_unit(row.unit);
    ASSERT_TRUE(u.has_value()) << row.unit;
    EXPECT_NEAR(u->factor, row.si_per_unit, 1e-12 * row.si_per_unit) << row.unit;
    EXPECT_EQ(u->dim, row.dim) << row.unit << ": " << u->dim.name();
  }
}

TEST(Units, NumbersInTheLanguageCarryUnits) {
  for (const Row& row : kRows) {
    Session s;
    Expr x = parse_value(std::string("2.5 ") + row.unit, s);
    ASSERT_EQ(x.kind, ExprKind::Number) << row.unit;
    EXPECT_TRUE(x.has_unit);
    EXPECT_NEAR(x.number, 2.5 * row.si_per_unit, 1e-12 * row.si_per_unit) << row.unit;
    EXPECT_EQ(x.dim, row.dim) << row.unit;
  }
}

TEST(Units, RangeUnitAppliesToBothEnds) {
  Session s;
  Expr x = parse_value("0..2500 rpm", s);
  ASSERT_EQ(x.kind, ExprKind::Range);
  EXPECT_DOUBLE_EQ(x.args[0].number, 0.0);
  EXPECT_NEAR(x.args[1].number, 2500 * 2 * pi / 60, 1e-9);
  EXPECT_EQ(x.args[0].dim, dims::angular_velocity);
  Expr y = parse_value("-5..5 deg", s);
  EXPECT_NEAR(y.args[0].number, -5 * pi / 180, 1e-15);
  EXPECT_EQ(y.args[0].dim, dims::angle);
  Expr t = parse_value("(10, -2) m", s);
  ASSERT_EQ(t.kind, ExprKind::Tuple);
  EXPECT_EQ(t.args[1].dim, dims::length);
  EXPECT_DOUBLE_EQ(t.args[1].number, -2.0);
}

TEST(Units, DimensionNames) {
  EXPECT_EQ(dims::length.name(), "length");
  EXPECT_EQ(dims::pressure.name(), "pressure");
  EXPECT_EQ(dims::angular_velocity.name(), "angular velocity");
  EXPECT_EQ(Dim::of(1, 1, 0, 0).name(), "m kg");
  EXPECT_EQ(Dim::of(-2, 0, 3, 0).name(), "m^-2 s^3");
}

TEST(Units, UnknownUnitsAreRejected) {
  EXPECT_FALSE(parse_unit("rmp").has_value());
  EXPECT_FALSE(parse_unit("m/").has_value());
  EXPECT_FALSE(parse_unit("").has_value());
}

// Degrees Celsius (issue 20): a temperature reading with an offset; it stands alone.
TEST(Units, CelsiusIsATemperatureReading) {
  for (const char* name : {"degC", "\u00b0C"}) {
    auto u = parse_unit(name);
    ASSERT_TRUE(u.has_value()) << name;
    EXPECT_EQ(u->dim, dims::temperature);
    EXPECT_DOUBLE_EQ(u->offset, 273.15);
    EXPECT_FALSE(parse_unit(std::string(name) + "/s").has_value()) << "a rate is K/s";
  }
  Session s;
  EXPECT_NEAR(parse_value("90 \u00b0C", s).number, 363.15, 1e-12);
  EXPECT_NEAR(parse_value("-10 degC", s).number, 263.15, 1e-12);
  Expr r = parse_value("-40..130 \u00b0C", s);
  ASSERT_EQ(r.kind, ExprKind::Range);
  EXPECT_NEAR(r.args[0].number, 233.15, 1e-12);
  EXPECT_NEAR(r.args[1].number, 403.15, 1e-12);
  // A difference (a tick step, a deadband) is the number less the offset: 20 degC steps 20 K.
  Expr step = parse_value("20 degC", s);
  EXPECT_NEAR(step.number - step.offset, 20.0, 1e-12);
}
