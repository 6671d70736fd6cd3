// hudlint: exit codes (0/1/2, --strict, --max-warnings), output formats, the scenario checks
// (full text of each warning), and that every file in content/ lints clean.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "dsl/dsl.h"
#include "dsl/dsl_lint.h"

namespace fs = std::filesystem;
using namespace hudsim::dsl;

namespace {

// A scratch copy of content/ plus extra files, under the build folder.
fs::path scratch(const std::string& name) {
  fs::path dir = fs::path(HUDSIM_BUILD_DIR) / "dsl_lint_test" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::copy(HUDSIM_CONTENT_DIR, dir, fs::copy_options::recursive);
  return dir;
}
void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

const char* kBadScenario = R"(hudsim 1 scenario
import "../machines/tractor.machine"
import "../hud/default.hud"
scenario "Bad" {
  goal = sand.moved >= 1500 kg
  breakdown stall when engine.speed >= 0 rpm { }
  task a { done when bucket.mass > 2000 kg }
  task b { done when bucket.mass < 10 kg }
}
)";

int lint(const std::vector<std::string>& paths, LintOptions o, std::string* report = nullptr) {
  std::string out, summary;
  int code = run_hudlint(paths, o, out, summary);
  if (report) *report = out;
  return code;
}

}  // namespace

TEST(Lint, ContentLintsClean) {
  std::string report;
  LintOptions strict;
  strict.strict = true;
  EXPECT_EQ(lint({HUDSIM_CONTENT_DIR}, strict, &report), 0) << report;
  EXPECT_EQ(report, "");
}

TEST(Lint, ScenarioChecksFullText) {
  fs::path dir = scratch("checks");
  write(dir / "scenarios" / "bad.scenario", kBadScenario);
  std::string report;
  std::string file = (dir / "scenarios" / "bad.scenario").lexically_normal().string();
  EXPECT_EQ(lint({file}, {}, &report), 0);
  std::string f = file;
  std::string expected =
      f + ":5:10: warning[W105]: no task advances the goal\n"
      " 5 |   goal = sand.moved >= 1500 kg\n"
      "   |          ^^^^^^^^^^^^^^^^^^^^^\n"
      "help: mark the task that moves toward the goal with `advances = on`, or finish a task on a goal signal\n" +
      f + ":6:3: warning[W106]: breakdown 'stall' has no message\n"
      " 6 |   breakdown stall when engine.speed >= 0 rpm { }\n"
      "   |   ^^^^^^^^^\n"
      "help: add `message = \"...\"`: the trainee must be told what happened\n" +
      f + ":6:24: warning[W102]: the condition of breakdown 'stall' is always true over the signals' declared ranges\n"
      " 6 |   breakdown stall when engine.speed >= 0 rpm { }\n"
      "   |                        ^^^^^^^^^^^^^^^^^^^^^\n"
      "note: 'engine.speed' is declared 0..2600 rpm\n" +
      f + ":7:3: warning[W104]: task 'a' can never finish\n"
      " 7 |   task a { done when bucket.mass > 2000 kg }\n"
      "   |   ^^^^\n"
      "help: its done condition is never true\n" +
      f + ":7:22: warning[W101]: the done condition of task 'a' is never true over the signals' declared ranges\n"
      " 7 |   task a { done when bucket.mass > 2000 kg }\n"
      "   |                      ^^^^^^^^^^^^^^^^^^^^^\n"
      "note: 'bucket.mass' is declared 0..1200 kg\n" +
      f + ":8:3: warning[W103]: task 'b' is unreachable\n"
      " 8 |   task b { done when bucket.mass < 10 kg }\n"
      "   |   ^^^^\n"
      "note: task 'a' before it can never finish\n";
  EXPECT_EQ(report, expected);
}

TEST(Lint, ExitCodes) {
  fs::path dir = scratch("exit");
  std::string clean = (dir / "scenarios" / "default.scenario").string();
  write(dir / "scenarios" / "bad.scenario", kBadScenario);
  std::string warned = (dir / "scenarios" / "bad.scenario").string();
  write(dir / "scenarios" / "broken.scenario", "hudsim 1 scenario\nscenario \"x\" { goal = 3 }\n");
  std::string broken = (dir / "scenarios" / "broken.scenario").string();

  LintOptions plain;
  EXPECT_EQ(lint({clean}, plain), 0);
  EXPECT_EQ(lint({warned}, plain), 0) << "warnings alone pass";
  EXPECT_EQ(lint({broken}, plain), 1);
  EXPECT_EQ(lint({clean, broken}, plain), 1);
  LintOptions strict;
  strict.strict = true;
  EXPECT_EQ(lint({warned}, strict), 1);
  LintOptions max5;
  max5.max_warnings = 5;
  EXPECT_EQ(lint({warned}, max5), 1) << "6 warnings > 5";
  LintOptions max6;
  max6.max_warnings = 6;
  EXPECT_EQ(lint({warned}, max6), 0);
  EXPECT_EQ(lint({(dir / "no_such_file.scenario").string()}, plain), 2);
  EXPECT_EQ(lint({}, plain), 2);
  LintOptions bad_format;
  bad_format.format = "xml";
  EXPECT_EQ(lint({clean}, bad_format), 2);
  // A folder: every content file inside, scenario trees included.
  EXPECT_EQ(lint({(dir / "machines").string(), (dir / "hud").string()}, plain), 0);
  EXPECT_EQ(lint({dir.string()}, plain), 1);
  // --exclude leaves files out of a folder run (issue 20): by the path below the folder or by name.
  LintOptions skip_broken;
  skip_broken.exclude = {"broken.scenario"};
  EXPECT_EQ(lint({dir.string()}, skip_broken), 0);
  LintOptions skip_folder;
  skip_folder.exclude = {"scenarios/b*"};
  EXPECT_EQ(lint({dir.string()}, skip_folder), 0);
  LintOptions skip_other;
  skip_other.exclude = {"drafts/*"};
  EXPECT_EQ(lint({dir.string()}, skip_other), 1);
  // A file named on the command line is checked even when a pattern matches it.
  EXPECT_EQ(lint({broken}, skip_broken), 1);
}

TEST(Lint, JsonAndSarif) {
  fs::path dir = scratch("formats");
  write(dir / "scenarios" / "bad.scenario", kBadScenario);
  std::string file = (dir / "scenarios" / "bad.scenario").lexically_normal().string();
  LintOptions json;
  json.format = "json";
  std::string report;
  lint({file}, json, &report);
  EXPECT_EQ(report.front(), '[');
  EXPECT_NE(report.find("{\"file\": \"" + file +
                        "\", \"line\": 7, \"col\": 3, \"end_line\": 7, \"end_col\": 7, \"severity\": \"warning\", "
                        "\"code\": \"W104\", \"message\": \"task 'a' can never finish\", \"notes\": [\"help: its done "
                        "condition is never true\"]}"),
            std::string::npos)
      << report;
  LintOptions sarif;
  sarif.format = "sarif";
  lint({file}, sarif, &report);
  EXPECT_NE(report.find("\"version\": \"2.1.0\""), std::string::npos);
  EXPECT_NE(report.find("\"$schema\": \"https://json.schemastore.org/sarif-2.1.0.json\""), std::string::npos);
  EXPECT_NE(report.find("{\"ruleId\": \"W103\", \"level\": \"warning\""), std::string::npos);
  EXPECT_NE(report.find("\"region\": {\"startLine\": 8, \"startColumn\": 3, \"endLine\": 8, \"endColumn\": 7}"),
            std::string::npos)
      << report;
}

TEST(Lint, Imports) {
  // Imports resolve relative to the importing file; a diamond loads shared files once; cycles fail.
  Session s;
  s.set_filesystem(false);
  s.add_virtual_file("a/m.machine", "hudsim 1 machine\nmachine \"M\" { }\n");
  s.add_virtual_file("b/h.hud", "hudsim 1 hud\nimport \"../a/m.machine\"\nhud \"H\" { }\n");
  s.add_virtual_file("c/s.scenario",
                     "hudsim 1 scenario\nimport \"../a/m.machine\"\nimport \"../b/h.hud\"\n"
                     "scenario \"S\" { goal = true }\n");
  ContentTree tree;
  EXPECT_TRUE(load_scenario(s, "c/s.scenario", tree)) << s.diags.render_text();
  EXPECT_EQ(s.loaded_count(), 3) << "m.machine is loaded once";
  EXPECT_EQ(tree.scenario.machine_file, "a/m.machine");
  EXPECT_EQ(tree.scenario.hud_file, "b/h.hud");
}

TEST(Lint, GaugeSourcesAreSensors) {
  fs::path dir = scratch("signals");
  write(dir / "scenarios" / "s.scenario", R"(hudsim 1 scenario
import "../machines/tractor.machine"
import "../hud/bad.hud"
scenario "S" {
  goal = sand.moved >= 1500 kg
  task dump { show speed; advances = on; done when bucket.mass <= 20 kg }
}
)");
  write(dir / "hud" / "bad.hud", R"(hudsim 1 hud
hud "Bad" {
  gauge speed digital { source = vehicle.sped  at = (0.5, 0.5)  size = 0.1 }
}
)");
  std::string f = (dir / "scenarios" / "s.scenario").lexically_normal().string();
  std::string h = (dir / "hud" / "bad.hud").lexically_normal().string();
  std::string m = (dir / "machines" / "tractor.machine").lexically_normal().string();
  std::string report;
  EXPECT_EQ(lint({f}, {}, &report), 1);
  EXPECT_EQ(report, h + ":3:3: error[E023]: gauge 'speed' shows 'vehicle.sped', which is not a sensor of " + m + "\n"
                        " 3 |   gauge speed digital { source = vehicle.sped  at = (0.5, 0.5)  size = 0.1 }\n"
                        "   |   ^^^^^\n"
                        "help: did you mean 'vehicle.speed'?\n"
                        "note: the sensors are: brake.parking, brake.pedal, bucket.height, bucket.mass, "
                        "bucket.mass_estimate, bucket.tilt, bucket.tilt_link, cabin.pitch, cabin.roll, "
                        "engine.coolant_temp, engine.speed, fuel.level, gear, hydraulics.pressure, sand.moved, "
                        "sand.spilled, vehicle.heading, vehicle.speed, vehicle.x, vehicle.y\n");
}
