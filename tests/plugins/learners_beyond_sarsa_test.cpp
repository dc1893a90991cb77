// Expected SARSA and SARSA(lambda) against updates computed by hand (docs/learners.md),
// on the cleaning table's sizes with Experience fed directly: Expected SARSA's target
// at epsilon 0 (Q-learning's), 1 (the mean) and between; SARSA(lambda) at lambda 0
// (SARSA bit for bit), a three-step episode with a revisited pair (replacing and
// accumulating traces differ there), traces cleared by begin_episode, and the
// parameters' ranges.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "util/errors.h"
#include "irl/environment.h"
#include "irl/learner.h"
#include "test_support.h"

namespace irl {
namespace {

class LearnersBeyondSarsa : public ::testing::Test {
 protected:
  std::unique_ptr<Environment> env =
      test::make_plugin<Environment>(Kind::environment, "cleaning_table");
  std::unique_ptr<Learner> make(const std::string& name, std::vector<std::string> overrides = {}) {
    return test::make_plugin<Learner>(Kind::learner, name, overrides, env.get());
  }
  /// Q(1, .) = (1, 0, -0.5, 0, 0, 0, 0) through two terminal updates at alpha 1.
  static void seed_next_state(Learner& l) {
    l.learn({1, 0, 1.0, 0, 0, true});
    l.learn({1, 2, -0.5, 0, 0, true});
  }
};

TEST_F(LearnersBeyondSarsa, ExpectedSarsaAtEpsilonZeroIsQLearning) {
  auto expected = make("expected_sarsa", {"epsilon=0", "alpha=1"});
  auto q_learning = make("q_learning", {"epsilon=0", "alpha=1"});
  for (Learner* l : {expected.get(), q_learning.get()}) {
    seed_next_state(*l);
    l->learn({0, 3, 0.1, 1, 5, false});  // the chosen next action (5, Q = 0) does not count
  }
  EXPECT_DOUBLE_EQ(expected->value(0, 3), 0.1 + 0.9 * 1.0);
  EXPECT_EQ(expected->value(0, 3), q_learning->value(0, 3));
}

TEST_F(LearnersBeyondSarsa, ExpectedSarsaAtEpsilonOneBootstrapsOnTheMean) {
  auto expected = make("expected_sarsa", {"epsilon=1", "alpha=1"});
  seed_next_state(*expected);
  expected->learn({0, 3, 0.1, 1, 0, false});
  EXPECT_DOUBLE_EQ(expected->value(0, 3), 0.1 + 0.9 * (1.0 - 0.5) / 7);
}

TEST_F(LearnersBeyondSarsa, ExpectedSarsaWeighsTheMeanByEpsilonAndTheMaximumByTheRest) {
  auto expected = make("expected_sarsa", {"epsilon=0.2", "alpha=0.5"});
  seed_next_state(*expected);  // alpha 0.5: Q(1, 0) = 0.5, Q(1, 2) = -0.25
  expected->learn({0, 3, 0.1, 1, 2, false});
  // E = 0.2 * (0.5 - 0.25) / 7 + 0.8 * 0.5; Q(0, 3) = 0.5 * (0.1 + 0.9 * E).
  EXPECT_DOUBLE_EQ(expected->value(0, 3), 0.5 * (0.1 + 0.9 * (0.2 * 0.25 / 7 + 0.8 * 0.5)));
  expected->learn({0, 4, -1.0, 1, 0, true});  // terminal: no bootstrap
  EXPECT_DOUBLE_EQ(expected->value(0, 4), -0.5);
}

// lambda 0: every trace is 1 on its step and 0 after it, so each update is SARSA's.
// Both learners see the same transitions, chosen by the SARSA learner's policy so that
// they depend on its values, over episodes ending in the terminal state or cut off.
TEST_F(LearnersBeyondSarsa, SarsaLambdaAtLambdaZeroIsSarsaBitForBit) {
  for (const char* traces : {"traces=replacing", "traces=accumulating"}) {
    auto sarsa = make("sarsa");
    auto lambda = make("sarsa_lambda", {"lambda=0", traces});
    Rng rng(7);
    const ActionSet all = ActionSet::first(env->num_actions());
    for (int episode = 0; episode < 200; ++episode) {
      sarsa->begin_episode();
      lambda->begin_episode();
      int s = env->initial_state(rng);
      int a = sarsa->choose(s, all, rng);
      for (int t = 0; t < 30; ++t) {
        const Outcome o = env->step(s, a);
        const int next = o.terminal ? 0 : sarsa->choose(o.next, all, rng);
        const Experience e{s, a, o.reward, o.terminal ? 0 : o.next, next, o.terminal};
        sarsa->learn(e);
        lambda->learn(e);
        if (o.terminal) break;
        s = o.next;
        a = next;
      }
    }
    int differ = 0, nonzero = 0;
    for (int s = 0; s < env->num_states(); ++s)
      for (int a = 0; a < env->num_actions(); ++a) {
        differ += sarsa->value(s, a) != lambda->value(s, a);
        nonzero += sarsa->value(s, a) != 0;
      }
    EXPECT_EQ(differ, 0) << traces;
    EXPECT_GT(nonzero, 50) << traces;  // the episodes reached much of the table
  }
}

// alpha 0.5, gamma 0.8, lambda 0.5 (traces decay by gamma * lambda = 0.4 a step),
// Q = 0. Pairs A = (0, 2) and B = (1, 3); the episode is A, B, A (terminal):
//   1. A, r 1, next B: delta = 1 + 0.8 * 0 - 0 = 1; e(A) = 1; Q(A) = 0.5 * 1 = 0.5;
//      decay: e(A) = 0.4.
//   2. B, r 0, next A: delta = 0 + 0.8 * 0.5 - 0 = 0.4; e(B) = 1;
//      Q(A) = 0.5 + 0.5 * 0.4 * 0.4 = 0.58, Q(B) = 0.5 * 0.4 * 1 = 0.2;
//      decay: e(A) = 0.16, e(B) = 0.4.
//   3. A, r 2, terminal: delta = 2 - 0.58 = 1.42;
//      replacing:    e(A) = 1,        Q(A) = 0.58 + 0.5 * 1.42 * 1    = 1.29;
//      accumulating: e(A) = 1.16,     Q(A) = 0.58 + 0.5 * 1.42 * 1.16 = 1.4036;
//      both:         Q(B) = 0.2 + 0.5 * 1.42 * 0.4 = 0.484.
void three_step_episode(Learner& l) {
  l.begin_episode();
  l.learn({0, 2, 1.0, 1, 3, false});
  EXPECT_NEAR(l.value(0, 2), 0.5, 1e-12);
  l.learn({1, 3, 0.0, 0, 2, false});
  EXPECT_NEAR(l.value(0, 2), 0.58, 1e-12);
  EXPECT_NEAR(l.value(1, 3), 0.2, 1e-12);
  l.learn({0, 2, 2.0, 0, 0, true});
}

TEST_F(LearnersBeyondSarsa, SarsaLambdaReplacingTracesOnAThreeStepEpisode) {
  auto l = make("sarsa_lambda", {"alpha=0.5", "gamma=0.8", "lambda=0.5", "traces=replacing"});
  three_step_episode(*l);
  EXPECT_NEAR(l->value(0, 2), 1.29, 1e-12);
  EXPECT_NEAR(l->value(1, 3), 0.484, 1e-12);
  EXPECT_EQ(l->value(1, 2), 0.0);  // a pair never visited has no trace
}

TEST_F(LearnersBeyondSarsa, SarsaLambdaAccumulatingTracesOnAThreeStepEpisode) {
  auto l = make("sarsa_lambda", {"alpha=0.5", "gamma=0.8", "lambda=0.5", "traces=accumulating"});
  three_step_episode(*l);
  EXPECT_NEAR(l->value(0, 2), 1.4036, 1e-12);
  EXPECT_NEAR(l->value(1, 3), 0.484, 1e-12);
}

// An episode cut off after A (no terminal update; e(A) = 0.4 left), then a second
// episode C = (5, 1), r 1, next (5, 2), then A again, r 1, next (5, 2). With the
// traces cleared at the second episode's start:
//   C: delta = 1; Q(C) = 0.5; A is untouched (0.5);
//   A: delta = 1 + 0 - 0.5 = 0.5; e(A) = 1; Q(A) = 0.5 + 0.25 = 0.75,
//      Q(C) = 0.5 + 0.5 * 0.5 * 0.4 = 0.6.
// Left over, e(A) = 0.4 would have moved Q(A) to 0.7 on C's step.
TEST_F(LearnersBeyondSarsa, SarsaLambdaTracesAreClearedAtEveryEpisodeStart) {
  for (const char* traces : {"traces=replacing", "traces=accumulating"}) {
    auto l = make("sarsa_lambda", {"alpha=0.5", "gamma=0.8", "lambda=0.5", traces});
    l->begin_episode();
    l->learn({0, 2, 1.0, 1, 3, false});
    ASSERT_NEAR(l->value(0, 2), 0.5, 1e-12);
    l->begin_episode();
    l->learn({5, 1, 1.0, 5, 2, false});
    EXPECT_NEAR(l->value(5, 1), 0.5, 1e-12) << traces;
    EXPECT_NEAR(l->value(0, 2), 0.5, 1e-12) << traces;
    l->learn({0, 2, 1.0, 5, 2, false});
    EXPECT_NEAR(l->value(0, 2), 0.75, 1e-12) << traces;
    EXPECT_NEAR(l->value(5, 1), 0.6, 1e-12) << traces;
  }
}

TEST_F(LearnersBeyondSarsa, SarsaLambdaParametersAreCheckedByTheDescriptor) {
  const auto message = [&](const std::string& override) {
    try {
      make("sarsa_lambda", {override});
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("lambda=1.5").find("lambda: expected real in [0, 1], got '1.5'"),
            std::string::npos)
      << message("lambda=1.5");
  EXPECT_NE(message("lambda=-0.1").find("lambda: expected real in [0, 1]"), std::string::npos);
  EXPECT_NE(message("traces=dutch").find("traces: expected one of: replacing, accumulating"),
            std::string::npos)
      << message("traces=dutch");
  EXPECT_EQ(message("lambda=1"), "accepted");
  EXPECT_NE(message("alpha=0").find("alpha: expected real in (0, 1]"), std::string::npos);
}

}  // namespace
}  // namespace irl
