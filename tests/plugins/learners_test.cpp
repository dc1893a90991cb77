// SARSA and Q-learning updates on hand-computed examples, and epsilon-greedy
// selection within an action set.
#include <gtest/gtest.h>

#include "irl/environment.h"
#include "irl/learner.h"
#include "test_support.h"

namespace irl {
namespace {

class Learners : public ::testing::Test {
 protected:
  std::unique_ptr<Environment> env =
      test::make_plugin<Environment>(Kind::environment, "cleaning_table");
  std::unique_ptr<Learner> make(const std::string& name, std::vector<std::string> overrides = {}) {
    return test::make_plugin<Learner>(Kind::learner, name, overrides, env.get());
  }
};

TEST_F(Learners, SarsaUpdateBootstrapsOnTheChosenNextAction) {
  auto sarsa = make("sarsa");  // alpha 0.3, gamma 0.9
  sarsa->learn({1, 2, 1.0, 0, 0, true});
  EXPECT_DOUBLE_EQ(sarsa->value(1, 2), 0.3);  // 0.3 * (1 - 0)
  sarsa->learn({0, 3, -0.01, 1, 5, false});
  EXPECT_DOUBLE_EQ(sarsa->value(0, 3), 0.3 * (-0.01 + 0.9 * 0.0));  // Q(1, 5) = 0
  sarsa->learn({0, 3, -0.01, 1, 2, false});
  const double q = -0.003;
  EXPECT_DOUBLE_EQ(sarsa->value(0, 3), q + 0.3 * (-0.01 + 0.9 * 0.3 - q));
}

TEST_F(Learners, QLearningUpdateBootstrapsOnTheGreedyValue) {
  auto q_learning = make("q_learning");
  q_learning->learn({1, 2, 1.0, 0, 0, true});
  q_learning->learn({0, 3, -0.01, 1, 5, false});  // the chosen next action does not matter
  EXPECT_DOUBLE_EQ(q_learning->value(0, 3), 0.3 * (-0.01 + 0.9 * 0.3));
}

TEST_F(Learners, TerminalTransitionsDoNotBootstrap) {
  auto sarsa = make("sarsa", {"alpha=1", "initial_q=5"});
  sarsa->learn({0, 6, -1.0, 0, 0, true});
  EXPECT_DOUBLE_EQ(sarsa->value(0, 6), -1.0);
  EXPECT_DOUBLE_EQ(sarsa->value(0, 5), 5.0);
}

TEST_F(Learners, GreedyChoiceBreaksTiesUniformly) {
  auto sarsa = make("sarsa", {"epsilon=0"});
  Rng rng(3);
  std::vector<int> counts(7, 0);
  const int n = 70000;
  for (int i = 0; i < n; ++i)
    ++counts[static_cast<std::size_t>(sarsa->choose(0, ActionSet::first(7), rng))];
  for (int c : counts) EXPECT_NEAR(c, n / 7, 600);
  sarsa->learn({0, 4, 1.0, 0, 0, true});
  for (int i = 0; i < 100; ++i) EXPECT_EQ(sarsa->choose(0, ActionSet::first(7), rng), 4);
}

TEST_F(Learners, ChoiceStaysWithinTheAllowedActions) {
  for (const char* epsilon : {"epsilon=0", "epsilon=1", "epsilon=0.5"}) {
    auto sarsa = make("sarsa", {epsilon});
    sarsa->learn({0, 4, 1.0, 0, 0, true});  // the best action is not allowed
    ActionSet allowed = ActionSet::first(7);
    allowed.remove(4);
    allowed.remove(0);
    Rng rng(5);
    for (int i = 0; i < 1000; ++i) {
      const int a = sarsa->choose(0, allowed, rng);
      EXPECT_TRUE(allowed.contains(a)) << a;
    }
  }
}

TEST_F(Learners, EpsilonOneExploresUniformly) {
  auto sarsa = make("sarsa", {"epsilon=1"});
  sarsa->learn({0, 4, 1.0, 0, 0, true});
  Rng rng(9);
  int best = 0;
  const int n = 70000;
  for (int i = 0; i < n; ++i) best += sarsa->choose(0, ActionSet::first(7), rng) == 4;
  EXPECT_NEAR(best, n / 7, 600);
}

}  // namespace
}  // namespace irl
