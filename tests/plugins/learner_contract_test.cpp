// The learner contract (core/include/irl/learner.h), for every learner plugin the build
// makes with every environment: its choice is one of the allowed actions, whatever
// the set allowed, and its values stay finite while it learns from the environment's
// transitions. A new learner is checked without a line added here.
#include <gtest/gtest.h>

#include <cmath>

#include "contract.h"
#include "irl/learner.h"
#include "irl/rng.h"
#include "test_support.h"

namespace irl {
namespace {

class LearnerContract : public ::testing::TestWithParam<test::ContractCase> {
 protected:
  void SetUp() override {
    env_ = test::contract_environment(GetParam().environment);
    learner_ = test::contract_plugin_as<Learner>(Kind::learner, GetParam(), *env_, 3);
  }
  std::unique_ptr<Environment> env_;
  std::unique_ptr<Learner> learner_;
};

TEST_P(LearnerContract, ChoosesAnAllowedActionAndLearnsFiniteValues) {
  const Environment& env = *env_;
  Learner& learner = *learner_;
  Rng rng(11);
  const ActionSet all = ActionSet::first(env.num_actions());
  for (int episode = 0; episode < 30; ++episode) {
    learner.begin_episode();
    int s = env.initial_state(rng);
    // Every few decisions an allowed set of fewer actions, as affordances leave one.
    auto allowed_in = [&](int step) {
      ActionSet a = all;
      if (step % 3 == 1)
        for (int k = 0; k < env.num_actions() && a.size() > 1; k += 2) a.remove(k);
      return a;
    };
    ActionSet allowed = allowed_in(0);
    int a = learner.choose(s, allowed, rng);
    for (int step = 0; step < 60; ++step) {
      ASSERT_TRUE(allowed.contains(a)) << "chose " << a << " in " << env.describe(s);
      const Outcome o = env.step(s, a);
      Experience e{s, a, o.reward, o.next, 0, o.terminal};
      if (!o.terminal) {
        allowed = allowed_in(step + 1);
        e.next_action = learner.choose(o.next, allowed, rng);
      }
      learner.learn(e);
      if (o.terminal) break;
      s = o.next;
      a = e.next_action;
    }
  }
  for (int st = 0; st < env.num_states(); ++st)
    for (int ac = 0; ac < env.num_actions(); ++ac)
      ASSERT_TRUE(std::isfinite(learner.value(st, ac)))
          << "Q(" << env.describe(st) << ", " << env.action_name(ac) << ")";
}

TEST_P(LearnerContract, AOneActionSetLeavesNoChoice) {
  Rng rng(5);
  for (int a = 0; a < env_->num_actions(); ++a) {
    ActionSet only;
    only = ActionSet::first(a + 1);
    for (int k = 0; k < a; ++k) only.remove(k);
    EXPECT_EQ(learner_->choose(env_->initial_state(rng), only, rng), a);
  }
}

std::vector<test::ContractCase> cases() { return test::contract_cases(Kind::learner); }

IRL_FOR_EVERY_PLUGIN(LearnerContract, cases)

}  // namespace
}  // namespace irl
