// The one checking path (dsl/dsl_check.h): an injected build check's findings are located at the
// key's source range with their notes; builders' text messages are parsed; a load that hit an
// import error is a failed load.
#include <gtest/gtest.h>

#include "dsl/dsl.h"
#include "dsl/dsl_check.h"

using namespace hudsim::dsl;

namespace {
const char* kMachine = R"(hudsim 1 machine
machine "m" {
  mechanism {
    body arm { mass = 1 kg  inertia = (1, 1, 1) kg m^2 }
    joint pin revolute { parent = ground  child = arm  position = [1, 2] }
    joint other revolute { parent = ground  child = arm }
  }
}
)";
}  // namespace

TEST(DslCheck, InjectedFindingsAreLocatedAtTheKeyWithNotes) {
  Session session;
  session.set_filesystem(false);
  session.add_virtual_file("m.machine", kMachine);
  CheckOptions checks;
  int calls = 0;
  checks.build = [&](const Session&, const ContentTree& tree, int, std::vector<BuildFinding>& out) {
    ++calls;
    ASSERT_EQ(tree.machine.mechanism.joints.size(), 2u);
    BuildFinding f;
    f.where = tree.machine.mechanism.joints[0].where;
    f.key = "position";
    f.message = "joint 'pin' (revolute) needs 1 initial position values, got 2";
    f.notes.push_back({tree.machine.mechanism.joints[1].where, "child", "joint 'other' holds the same body"});
    f.notes.push_back({tree.machine.mechanism.bodies[0].where, "com", "`com` is not written: a default"});
    out.push_back(f);
  };
  ContentTree tree;
  load_and_check(session, "m.machine", tree, checks);
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(session.diags.render_text(),
            "m.machine:5:67: error[E041]: joint 'pin' (revolute) needs 1 initial position values, got 2\n"
            " 5 |     joint pin revolute { parent = ground  child = arm  position = [1, 2] }\n"
            "   |                                                                   ^^^^^^\n"
            "m.machine:6:53: note: joint 'other' holds the same body\n"
            " 6 |     joint other revolute { parent = ground  child = arm }\n"
            "   |                                                     ^^^\n"
            "m.machine:4:5: note: `com` is not written: a default\n"
            " 4 |     body arm { mass = 1 kg  inertia = (1, 1, 1) kg m^2 }\n"
            "   |     ^^^^^^^^\n");
}

TEST(DslCheck, TheBuildCheckRunsOnlyOverACleanTree) {
  Session session;
  session.set_filesystem(false);
  std::string bad = kMachine;
  bad.replace(bad.find("mass = 1 kg"), 11, "mass = 1 m");
  session.add_virtual_file("m.machine", bad);
  CheckOptions checks;
  int calls = 0;
  checks.build = [&](const Session&, const ContentTree&, int, std::vector<BuildFinding>&) { ++calls; };
  ContentTree tree;
  load_and_check(session, "m.machine", tree, checks);
  EXPECT_EQ(calls, 0);
  EXPECT_TRUE(session.diags.has_errors());
}

TEST(DslCheck, BuildersTextMessagesAreParsed) {
  BuildFinding a = finding_from_message("x.machine: hydraulics: y/x.machine:12:3: error: hydraulics: valve 'v': bad");
  EXPECT_EQ(a.where.file, "y/x.machine");
  EXPECT_EQ(a.where.line, 12);
  EXPECT_EQ(a.where.column, 3);
  EXPECT_EQ(a.message, "hydraulics: valve 'v': bad");
  EXPECT_EQ(a.code, "E041");
  BuildFinding b = finding_from_message("content/m.machine: vehicle: wheel 'w': unknown body 'x'", "E046");
  EXPECT_EQ(b.where.line, 0);
  EXPECT_EQ(b.file, "content/m.machine");
  EXPECT_EQ(b.message, "vehicle: wheel 'w': unknown body 'x'");
  EXPECT_EQ(b.code, "E046");
  BuildFinding c = finding_from_message("terrain: slope angle 2 rad is not in (-pi/2, pi/2)");
  EXPECT_TRUE(c.file.empty());
  EXPECT_EQ(c.message, "terrain: slope angle 2 rad is not in (-pi/2, pi/2)");
}

// A machine importing a world is an error (E020) while following the imports; load_machine used
// to return true because only the lowering's errors counted.
TEST(DslCheck, LoadMachineFailsOnAnImportError) {
  Session session;
  session.set_filesystem(false);
  std::string text = kMachine;
  text.replace(text.find("machine \"m\""), 0, "import \"w.world\"\n");
  text.erase(text.find("    joint other"), std::string("    joint other revolute { parent = ground  child = arm }\n").size());
  session.add_virtual_file("m.machine", text);
  session.add_virtual_file("w.world", "hudsim 1 world\nworld \"w\" { }\n");
  MachineDesc desc;
  EXPECT_FALSE(load_machine(session, "m.machine", desc));
  ASSERT_EQ(session.diags.error_count(), 1) << session.diags.render_text();
  EXPECT_EQ(session.diags.all().front().code, "E020");
}
