// The step: no heap allocation, failures detected and named with the state left at the last good
// step, determinism, and the four-bar's crank angle against the reference of semirecursive.md.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "../alloc_counter.h"
#include "physics/physics.h"


namespace hudsim::physics {
namespace {

// An element with one internal state x (decaying as xdot = -x / tau) that pushes body 1 along
// world x with force k x; optionally injects a NaN after t_bad.
class DecayPush : public ForceElement {
 public:
  explicit DecayPush(double t_bad = 1e9, bool bad_rate = false) : t_bad_(t_bad), bad_rate_(bad_rate) {}
  std::string_view name() const override { return "decay_push"; }
  std::size_t state_count() const override { return 1; }
  void initial_state(std::span<double> x) const override { x[0] = 1.0; }
  void evaluate(const ElementContext& ctx, std::span<const double> x, std::span<double> xdot, Loads& loads) override {
    const bool bad = ctx.t > t_bad_;
    xdot[0] = bad && bad_rate_ ? std::nan("") : -x[0] / 0.5;
    const double f = bad && !bad_rate_ ? std::nan("") : 2.0 * x[0];
    loads.add_force_at(BodyIndex{1}, Vec3(f, 0, 0), ctx.bodies[1].p_WBcm);
  }
  void begin_step(const ElementContext&, double, std::span<double>) override { ++begins; }
  void end_step(const ElementContext&, double, std::span<double>) override { ++ends; }
  int begins = 0, ends = 0;

 private:
  double t_bad_;
  bool bad_rate_;
};

Model slider_with_element(std::shared_ptr<ForceElement> e, Integrator integ = Integrator::kRk4) {
  ModelBuilder b("slider");
  const int blk = b.add_body("block", 1.0, Vec3::Zero(), 0.1 * Mat3::Identity());
  ModelBuilder::Frame F{Vec3::Zero(), Quat::FromTwoVectors(Vec3::UnitZ(), Vec3::UnitX()).toRotationMatrix()};
  b.add_joint("rail", JointType::kPrismatic, 0, F, blk, F);
  b.add_spring("spring", 0, Vec3(-1, 0, 0), blk, Vec3::Zero(), 50.0, 0.5, 1.0);
  b.add_element(std::move(e));
  b.set_integrator(integ);
  b.set_gravity(Vec3(0, -9.81, 0));
  return b.build();
}

TEST(Step, NoHeapAllocationInsideTheStep) {
  std::vector<Model> models;
  models.push_back(examples::four_bar(Integrator::kRk4, LoopMethod::kPenalty));
  models.push_back(examples::four_bar(Integrator::kTrapezoidal, LoopMethod::kPenalty));
  models.push_back(examples::four_bar(Integrator::kTrapezoidal, LoopMethod::kAli3p));
  models.push_back(examples::chain13());
  models.push_back(examples::tree13_three_loops(Integrator::kTrapezoidal, LoopMethod::kAli3p));
  models.push_back(slider_with_element(std::make_shared<DecayPush>()));
  models.push_back(slider_with_element(std::make_shared<DecayPush>(), Integrator::kTrapezoidal));
  {  // the counter works: building a workspace allocates
    const long c0 = hudsim::test::allocation_count();
    const Workspace ws = make_workspace(models[0]);
    EXPECT_GT(hudsim::test::allocation_count() - c0, 0);
  }
  for (const Model& m : models) {
    examples::Simulation sim(m);
    ASSERT_TRUE(sim.step().ok());  // warm-up
    const long before = hudsim::test::allocation_count();
    for (int i = 0; i < 200; ++i) ASSERT_TRUE(sim.step().ok());
    EXPECT_EQ(hudsim::test::allocation_count() - before, 0) << m.name;
  }
}

TEST(Step, ElementStatesAreIntegratedWithTheMultibodyStates) {
  auto e = std::make_shared<DecayPush>();
  examples::Simulation sim(slider_with_element(e));
  for (int i = 0; i < 769; ++i) ASSERT_TRUE(sim.step().ok());
  // xdot = -2 x: x(t) = exp(-2 t) (RK4 at h = 1.3 ms: relative error ~ 1e-12)
  EXPECT_NEAR(sim.state().x[0], std::exp(-2.0 * sim.state().t), 1e-10);
  EXPECT_EQ(e->begins, 769);
  EXPECT_EQ(e->ends, 769);
}

TEST(Step, NonFiniteElementRateIsReportedNamingTheElement) {
  examples::Simulation sim(slider_with_element(std::make_shared<DecayPush>(0.05, true)));
  Status st;
  for (int i = 0; i < 100 && st.ok(); ++i) st = sim.step();
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.code, Status::kNonFinite);
  EXPECT_NE(describe(sim.model(), st).find("decay_push"), std::string::npos) << describe(sim.model(), st);
  for (double x : sim.state().x) EXPECT_TRUE(std::isfinite(x));
  EXPECT_LE(sim.state().t, 0.0501 + 1.3e-3);
}

TEST(Step, NonFiniteForceIsReportedNamingTheJointAndTheStateIsKept) {
  for (Integrator integ : {Integrator::kRk4, Integrator::kTrapezoidal}) {
    examples::Simulation sim(slider_with_element(std::make_shared<DecayPush>(0.05, false), integ));
    Status st;
    double t_good = 0.0;
    for (int i = 0; i < 100 && st.ok(); ++i) {
      t_good = sim.state().t;
      st = sim.step();
    }
    ASSERT_FALSE(st.ok());
    const std::string msg = describe(sim.model(), st);
    EXPECT_NE(msg.find("rail"), std::string::npos) << msg;
    EXPECT_NE(msg.find("block"), std::string::npos) << msg;
    EXPECT_EQ(sim.state().t, t_good);
    for (double q : sim.state().q) EXPECT_TRUE(std::isfinite(q));
    for (double v : sim.state().v) EXPECT_TRUE(std::isfinite(v));
  }
}

TEST(Step, DivergenceIsReported) {
  ModelBuilder b("runaway");
  const int blk = b.add_body("block", 1.0, Vec3::Zero(), 0.1 * Mat3::Identity());
  b.add_joint("rail", JointType::kPrismatic, 0, ModelBuilder::Frame{}, blk, ModelBuilder::Frame{});
  b.add_point_load("rocket", blk, Vec3::Zero(), Vec3(0, 0, 1e9), Vec3::Zero());
  Model m = b.build();
  examples::Simulation sim(m);
  Status st;
  for (int i = 0; i < 10 && st.ok(); ++i) st = sim.step();
  EXPECT_EQ(st.code, Status::kDiverged);
  EXPECT_NE(describe(sim.model(), st).find("rail"), std::string::npos);
}

TEST(Step, IsDeterministic) {
  auto run = [] {
    examples::Simulation sim(examples::tree13_three_loops());
    for (int i = 0; i < 500; ++i) sim.step();
    return sim.state().q;
  };
  const auto a = run(), b = run();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]);  // bit-identical
}

// reference/semirecursive.md: a tight-tolerance reference gives the crank at 379.142 degrees
// after 1 s (769 steps of 1.3 ms, as that check was run).
TEST(Step, FourBarCrankAngleMatchesReferenceAfterOneSecond) {
  examples::Simulation sim(examples::four_bar());
  for (int i = 0; i < 769; ++i) ASSERT_TRUE(sim.step().ok());
  EXPECT_NEAR(sim.state().q[0] * 180.0 / 3.14159265358979323846, 379.142, 1e-3);
}

TEST(Assembly, ImpossibleLoopIsAClearError) {
  ModelBuilder b("broken");
  Mat3 I = Mat3::Zero();
  I(1, 1) = I(2, 2) = 0.1;
  const int a = b.add_body("a", 1.0, Vec3(0.5, 0, 0), I);
  const int c = b.add_body("c", 1.0, Vec3(0.5, 0, 0), I);
  b.add_joint("pa", JointType::kRevolute, 0, ModelBuilder::Frame{}, a, ModelBuilder::Frame{});
  b.add_joint("pc", JointType::kRevolute, 0, ModelBuilder::Frame{Vec3(5, 0, 0), Mat3::Identity()}, c, ModelBuilder::Frame{});
  b.add_cut_joint("close", JointType::kRevolute, a, ModelBuilder::Frame{Vec3(1, 0, 0), Mat3::Identity()}, c,
                  ModelBuilder::Frame{Vec3(1, 0, 0), Mat3::Identity()});
  const Model m = b.build();
  State s = make_state(m);
  Workspace ws = make_workspace(m);
  const AssemblyResult r = assemble(m, s, ws);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("no consistent assembly"), std::string::npos);
  EXPECT_NE(r.message.find("close"), std::string::npos);
}

}  // namespace
}  // namespace hudsim::physics
