// The force-element contract of physics/physics_element.h as the multibody solver runs it: the
// coupling pass before every evaluation and before begin_step, and step_failure() turning into a
// failed step that names the element (physics::step, physics::describe).
#include "physics/physics_element.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "alloc_counter.h"
#include "physics/multibody/mb_model.h"
#include "physics/multibody/mb_state.h"
#include "physics/multibody/mb_step.h"

namespace hudsim::physics {
namespace {

// Publishes a value in couple() and records what evaluate() and begin_step() saw.
class Probe final : public ForceElement {
 public:
  explicit Probe(std::string name, double load) : name_(std::move(name)), load_(load) {}
  std::string_view name() const override { return name_; }
  void couple(const ElementContext& ctx, std::span<const double>) override {
    ctx.coupling->engine_load_torque += load_;
    ++couples;
  }
  void evaluate(const ElementContext& ctx, std::span<const double>, std::span<double>, Loads&) override {
    seen_in_evaluate = ctx.coupling->engine_load_torque;
    ++evaluations;
  }
  void begin_step(const ElementContext& ctx, double, std::span<double>) override {
    failure_.clear();
    seen_in_begin = ctx.coupling->engine_load_torque;
    if (fail_at_begin) failure_ = name_ + ": refused to begin";
  }
  void end_step(const ElementContext&, double, std::span<double>) override {
    if (fail_at_end) failure_ = name_ + ": solver did not converge";
  }
  std::string_view step_failure() const override { return failure_; }

  double seen_in_evaluate = -1.0, seen_in_begin = -1.0;
  int couples = 0, evaluations = 0;
  bool fail_at_begin = false, fail_at_end = false;

 private:
  std::string name_, failure_;
  double load_;
};

struct Pendulum {
  std::shared_ptr<Probe> a = std::make_shared<Probe>("first", 10.0);
  std::shared_ptr<Probe> b = std::make_shared<Probe>("second", 32.0);
  Model model;
  State state;
  Workspace ws;
  Pendulum() {
    ModelBuilder mb("pendulum");
    const int body = mb.add_body("bob", 1.0, Vec3(0.5, 0, 0), Mat3::Identity() * 0.01);
    ModelBuilder::Frame F;
    F.R << 1, 0, 0, 0, 0, -1, 0, 1, 0;  // z along -y: gravity swings it
    mb.add_joint("pin", JointType::kRevolute, 0, F, body, {}, {0.3});
    mb.add_element(a);
    mb.add_element(b);
    model = mb.build();
    state = make_state(model);
    ws = make_workspace(model);
  }
};

TEST(PhysicsElement, EveryEvaluationSeesTheCouplingOfAllElementsWhateverTheOrder) {
  Pendulum p;
  ASSERT_TRUE(step(p.model, p.state, p.ws).ok());
  // Reset, then 10 + 32 from both couple() calls before either evaluate(): no lag, no build-up.
  EXPECT_EQ(p.a->seen_in_evaluate, 42.0);
  EXPECT_EQ(p.b->seen_in_evaluate, 42.0);
  EXPECT_EQ(p.a->seen_in_begin, 42.0);
  EXPECT_EQ(p.a->couples, p.a->evaluations + 1);  // one more pass before begin_step
  for (int i = 0; i < 100; ++i) ASSERT_TRUE(step(p.model, p.state, p.ws).ok());
  EXPECT_EQ(p.a->seen_in_evaluate, 42.0);
}

TEST(PhysicsElement, AFailureAfterEndStepFailsTheStepNamingTheElement) {
  Pendulum p;
  ASSERT_TRUE(step(p.model, p.state, p.ws).ok());
  const long before = hudsim::test::allocation_count();
  for (int i = 0; i < 50; ++i) ASSERT_TRUE(step(p.model, p.state, p.ws).ok());
  EXPECT_EQ(hudsim::test::allocation_count() - before, 0);  // the success path does not allocate
  const State good = p.state;
  p.b->fail_at_end = true;
  const Status st = step(p.model, p.state, p.ws);
  EXPECT_EQ(st.code, Status::kElementFailed);
  EXPECT_EQ(st.element, 1);
  EXPECT_EQ(p.state.q, good.q);  // left at the last good step
  EXPECT_EQ(p.state.t, good.t);
  const std::string message = describe(p.model, st);
  EXPECT_NE(message.find("s: element failed in element 'second': second: solver did not converge"), std::string::npos)
      << message;
  // A failure in begin_step stops the step before integrating.
  p.b->fail_at_end = false;
  p.a->fail_at_begin = true;
  const Status st2 = step(p.model, p.state, p.ws);
  EXPECT_EQ(st2.code, Status::kElementFailed);
  EXPECT_EQ(st2.element, 0);
  EXPECT_EQ(p.state.q, good.q);
  p.a->fail_at_begin = false;
  EXPECT_TRUE(step(p.model, p.state, p.ws).ok());  // cleared at the next begin_step
}

}  // namespace
}  // namespace hudsim::physics
