#include "engine/engine_controls.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace hudsim::engine {
namespace {

TEST(Controls, FieldTableCoversEveryFieldOnce) {
  const auto fields = control_fields();
  std::set<std::string> names;
  for (const auto& f : fields) EXPECT_TRUE(names.insert(std::string(f.name)).second) << f.name;
  // Setting each field to a non-default value changes the struct, and no two fields alias.
  for (std::size_t i = 0; i < fields.size(); ++i) {
    Controls c;
    const double v = fields[i].kind == ControlKind::kAxis ? 0.5 * (fields[i].min + fields[i].max) + 0.25
                     : fields[i].kind == ControlKind::kGear ? 2.0
                     : (get_control(Controls{}, i) == 1.0 ? 0.0 : 1.0);
    set_control(c, i, v);
    EXPECT_NE(c, Controls{}) << fields[i].name;
    EXPECT_EQ(get_control(c, i), v) << fields[i].name;
    for (std::size_t j = 0; j < fields.size(); ++j)
      if (j != i) {
        EXPECT_EQ(get_control(c, j), get_control(Controls{}, j)) << fields[i].name << " vs " << fields[j].name;
      }
  }
  EXPECT_EQ(fields.size(), 13u);  // a field added to Controls needs its table entry
}

TEST(Controls, IndexByName) {
  EXPECT_EQ(control_field_index("throttle"), 1u);
  EXPECT_EQ(control_field_index("alarm_ack"), 12u);
  EXPECT_FALSE(control_field_index("Throttle"));
  EXPECT_EQ(get_control(Controls{}, *control_field_index("gear_select")), double(Controls::kKeepGear));
}

}  // namespace
}  // namespace hudsim::engine
