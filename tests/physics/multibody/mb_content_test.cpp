// The mechanism files shipped in content/mechanisms/ load through the DSL, compile, assemble with
// the expected degrees of freedom and run; the four-bar file is the benchmark four-bar.
#include <gtest/gtest.h>

#include <cmath>

#include "dsl/dsl.h"
#include "physics/physics.h"

namespace hudsim::physics {
namespace {

Model load(const std::string& file) {
  dsl::Session session;
  dsl::MachineDesc desc;
  const std::string path = std::string(HUDSIM_CONTENT_DIR) + "/mechanisms/" + file;
  EXPECT_TRUE(dsl::load_machine(session, path, desc)) << session.diags.render_text();
  return build_model(desc.mechanism);
}

struct Expect {
  const char* file;
  int dof;
  bool conservative;
};

TEST(Content, MechanismFilesLoadAssembleAndRun) {
  for (const Expect& e : {Expect{"four_bar.machine", 1, true}, Expect{"pendulum.machine", 1, true},
                          Expect{"double_pendulum.machine", 2, true}, Expect{"slider_crank.machine", 1, false},
                          Expect{"bricard.machine", 1, true}, Expect{"spring_mass.machine", 1, true}}) {
    examples::Simulation sim(load(e.file));
    EXPECT_EQ(degrees_of_freedom(sim.model(), sim.state(), sim.workspace()), e.dof) << e.file;
    const double E0 = sim.energy();
    for (int i = 0; i < 1538; ++i) ASSERT_TRUE(sim.step().ok()) << e.file;
    if (e.conservative) {
      EXPECT_NEAR(sim.energy(), E0, 1e-4) << e.file;
    }
    EXPECT_LT(sim.closure_error(), 1e-5) << e.file;
  }
}

TEST(Content, FourBarFileIsTheBenchmarkFourBar) {
  examples::Simulation file(load("four_bar.machine")), code(examples::four_bar());
  for (int i = 0; i < 769; ++i) {
    ASSERT_TRUE(file.step().ok());
    ASSERT_TRUE(code.step().ok());
  }
  // the file writes I = m L^2 / 12 with 12 digits: the runs agree to ~1e-8 rad
  EXPECT_NEAR(file.state().q[0], code.state().q[0], 1e-7);
  EXPECT_NEAR(file.state().q[0] * 180.0 / 3.14159265358979323846, 379.142, 1e-3);
}

TEST(Content, BadMechanismIsReportedWithItsLocation) {
  dsl::Session session;
  session.add_virtual_file("bad.machine", R"(hudsim 1 machine
machine "bad" {
  mechanism {
    body a { mass = 1 kg  inertia = (1, 1, 1) kg m^2 }
    joint j revolute { parent = ground  child = b }
  }
}
)");
  session.set_filesystem(false);
  dsl::MachineDesc desc;
  EXPECT_FALSE(dsl::load_machine(session, "bad.machine", desc));
  const std::string text = session.diags.render_text();
  EXPECT_NE(text.find("bad.machine:5:"), std::string::npos) << text;
  EXPECT_NE(text.find("unknown body 'b'"), std::string::npos) << text;
}

TEST(Content, ImpossibleInertiaIsABuildError) {
  dsl::MechanismDesc d;
  dsl::BodyDesc b;
  b.name = "odd";
  b.mass = 1.0;
  b.inertia = {1, 0, 0, 0, 1, 0, 0, 0, 5};
  b.where = {"x.machine", 3, 5};
  d.bodies.push_back(b);
  dsl::JointDesc j;
  j.name = "j";
  j.child = "odd";
  d.joints.push_back(j);
  try {
    build_model(d);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("x.machine:3:5: body 'odd'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hudsim::physics
