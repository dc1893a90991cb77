// The simulated user's dials and the agent trainer, on the cleaning table: each dial
// measured against what it promises (exactly, or within a binomial bound).
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "irl/environment.h"
#include "irl/optimal_policy.h"
#include "irl/q_table_file.h"
#include "run/interactive_loop.h"
#include "irl/trainer.h"
#include "test_support.h"

namespace irl {
namespace {

struct Table {
  std::unique_ptr<Environment> env =
      test::make_plugin<Environment>(Kind::environment, "cleaning_table");
  OptimalPolicy optimal{*env, 0.9};
  std::vector<int> states = episode_states(*env);
  std::unique_ptr<Trainer> user(const std::vector<std::string>& overrides, std::uint64_t seed = 1) {
    return test::make_plugin<Trainer>(Kind::trainer, "simulated_user", overrides, env.get(), seed);
  }
};

// Value iteration is shared between environments of the same model (every agent has
// its own instance): the same model gives the same values, another model or another
// discount its own.
TEST(OptimalPolicy, SharedOnlyBetweenTheSameModelAndDiscount) {
  Table t;
  const OptimalPolicy again(*t.env, 0.9), other_gamma(*t.env, 0.5);
  auto harsh_env = test::make_plugin<Environment>(Kind::environment, "cleaning_table",
                                                  {"reward_step=-0.2"});
  const OptimalPolicy harsh(*harsh_env, 0.9);
  bool gamma_differs = false, model_differs = false;
  for (int s : t.states)
    for (int a = 0; a < t.env->num_actions(); ++a) {
      EXPECT_EQ(again.value(s, a), t.optimal.value(s, a));
      gamma_differs |= other_gamma.value(s, a) != t.optimal.value(s, a);
      model_differs |= harsh.value(s, a) != t.optimal.value(s, a);
    }
  EXPECT_TRUE(gamma_differs);
  EXPECT_TRUE(model_differs);
  // Gamma 0.5 from scratch: the first state's best action is worth
  // reward_step + 0.5 * V(next) along the optimal path, as value iteration gives.
  const int s0 = t.states.front();
  const Outcome o = t.env->step(s0, other_gamma.best(s0));
  ASSERT_FALSE(o.terminal);
  double v_next = other_gamma.value(o.next, other_gamma.best(o.next));
  EXPECT_NEAR(other_gamma.value(s0, other_gamma.best(s0)), o.reward + 0.5 * v_next, 1e-12);
}

/// |count - n p| within four standard deviations of a binomial(n, p).
void expect_binomial(int count, int n, double p) {
  EXPECT_NEAR(count, n * p, 4 * std::sqrt(n * p * (1 - p)) + 1e-9) << "p " << p;
}

/// How many of `n` answers in state `s` are advice.
int presence(Trainer& user, int s, int n) {
  Rng rng(7);
  int present = 0;
  for (int i = 0; i < n; ++i) present += user.advise(s, rng) != kNoAdvice;
  return present;
}

TEST(SimulatedUser, DefaultsAdviseExactlyAsTheOracle) {
  Table t;
  auto user = t.user({});
  auto oracle = test::make_plugin<Trainer>(Kind::trainer, "oracle", {}, t.env.get());
  Rng a(3), b(3);
  for (int s : t.states) EXPECT_EQ(user->advise(s, a), oracle->advise(s, b)) << s;
  EXPECT_EQ(a.next(), b.next()) << "accuracy 1 draws nothing";
}

TEST(SimulatedUser, AccuracyZeroNeverAdvisesTheOptimalAction) {
  Table t;
  auto user = t.user({"accuracy=0"});
  Rng rng(4);
  std::vector<int> counts(static_cast<std::size_t>(t.env->num_actions()), 0);
  const int s = t.states[3];
  for (int i = 0; i < 20000; ++i) {
    for (int state : t.states) ASSERT_NE(user->advise(state, rng), t.optimal.best(state));
    ++counts[static_cast<std::size_t>(user->advise(s, rng))];
  }
  // Uniform among the others.
  const int others = t.env->num_actions() - 1;
  for (int a = 0; a < t.env->num_actions(); ++a)
    if (a != t.optimal.best(s)) expect_binomial(counts[static_cast<std::size_t>(a)], 20000, 1.0 / others);
}

TEST(SimulatedUser, AccuracySetsTheShareOfOptimalAdvice) {
  Table t;
  for (double accuracy : {0.5, 0.75, 0.9}) {
    auto user = t.user({"accuracy=" + std::to_string(accuracy)});
    Rng rng(5);
    int optimal = 0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
      const int s = t.states[static_cast<std::size_t>(i) % t.states.size()];
      optimal += user->advise(s, rng) == t.optimal.best(s);
    }
    expect_binomial(optimal, n, accuracy);
  }
}

TEST(SimulatedUser, SecondBestMistakesAdviseTheSecondHighestValue) {
  Table t;
  auto user = t.user({"accuracy=0", "mistakes=second_best"});
  Rng rng(6);
  int differing = 0;
  for (int s : t.states) {
    if (t.env->is_final(s)) continue;
    const int best = t.optimal.best(s);
    int second = -1;
    for (int a = 0; a < t.env->num_actions(); ++a)
      if (a != best && (second < 0 || t.optimal.value(s, a) > t.optimal.value(s, second) + 1e-12))
        second = a;
    const int advised = user->advise(s, rng);
    EXPECT_EQ(advised, second) << s;
    EXPECT_NE(advised, best);
    differing += advised != second;
  }
  EXPECT_EQ(differing, 0);
}

TEST(SimulatedUser, AvailabilityIsThePresenceRateOverManyDecisions) {
  Table t;
  for (double availability : {0.1, 0.3, 0.5}) {
    auto user = t.user({"availability=" + std::to_string(availability)});
    expect_binomial(presence(*user, t.states[5], 20000), 20000, availability);
  }
}

TEST(SimulatedUser, AvailabilityHalvesEveryHalfLife) {
  Table t;
  auto user = t.user({"availability=0.8", "availability_half_life=10"});
  for (const auto& [episode, expected] :
       std::vector<std::pair<int, double>>{{0, 0.8}, {10, 0.4}, {20, 0.2}, {35, 0.8 / std::pow(2, 3.5)}}) {
    user->begin_episode(episode);
    expect_binomial(presence(*user, t.states[5], 20000), 20000, expected);
  }
}

TEST(SimulatedUser, KnowledgeIsAFixedShareOfStatesDrawnFromTheSeed) {
  Table t;
  auto known = [&](std::uint64_t seed) {
    auto user = t.user({"knowledge=0.5"}, seed);
    std::set<int> out;
    Rng rng(1);
    for (int s : t.states) {
      const int first = user->advise(s, rng);
      for (int i = 0; i < 20; ++i) EXPECT_EQ(user->advise(s, rng), first) << "fixed per state";
      if (first != kNoAdvice) out.insert(s);
    }
    return out;
  };
  const std::set<int> a = known(11), again = known(11), b = known(12);
  EXPECT_EQ(a.size(), static_cast<std::size_t>(std::lround(0.5 * t.states.size())));
  EXPECT_EQ(a, again);
  EXPECT_NE(a, b);
  EXPECT_EQ(b.size(), a.size());
}

TEST(SimulatedUser, LatencyIsReportedToTheLoop) {
  Table t;
  EXPECT_EQ(t.user({})->latency(), 0);
  EXPECT_EQ(t.user({"latency=3"})->latency(), 3);
}

/// Q(s, a) = s - a / 10, except where a state's best is set: a known greedy policy.
class FixedValues final : public Learner {
 public:
  int choose(int, ActionSet, Rng&) override { return 0; }
  void learn(const Experience&) override {}
  double value(int s, int a) const override { return s % 5 == a ? 1.0 / 3 : -0.1 * a - s; }
};

TEST(AgentTrainer, AdvisesTheGreedyActionOfASavedTable) {
  Table t;
  const auto dir = test::temp_dir("agent_trainer");
  const FixedValues values;
  test::write_file(dir / "q.csv", q_table_csv(values, *t.env, "cleaning_table"));
  // The file reads back exactly.
  const std::vector<double> q = read_q_table(dir / "q.csv", *t.env, "cleaning_table");
  const int actions = t.env->num_actions();
  for (int s = 0; s < t.env->num_states(); ++s)
    for (int a = 0; a < actions; ++a)
      ASSERT_EQ(q[static_cast<std::size_t>(s * actions + a)], values.value(s, a));
  auto trainer = test::make_plugin<Trainer>(Kind::trainer, "agent_trainer",
                                            {"q_table=" + (dir / "q.csv").string()}, t.env.get());
  Rng rng(1);
  for (int s = 0; s < t.env->num_states(); ++s)
    EXPECT_EQ(trainer->advise(s, rng), s % 5 < actions ? s % 5 : 0) << s;
}

/// Hears every advised class as the next one, with confidence 0.9, and keeps what it
/// was given (the loop runs on this thread only).
class Mishearing final : public FeedbackChannel {
 public:
  explicit Mishearing(int classes) : classes_(classes) {}
  Prediction deliver(int advised, Rng&) const override {
    given.push_back(advised);
    return {(advised + 1) % classes_, 0.9};
  }
  mutable std::vector<int> given;

 private:
  int classes_;
};

TEST(Trainers, RecognisedAdviceGoesThroughTheChannelWithEveryTrainer) {
  Table t;
  const auto dir = test::temp_dir("channel_trainers");
  const FixedValues values;
  test::write_file(dir / "q.csv", q_table_csv(values, *t.env, "cleaning_table"));
  struct Case {
    std::string plugin;
    std::vector<std::string> overrides;
    bool deterministic;
  };
  const std::vector<Case> cases = {
      {"oracle", {}, true},
      {"oracle", {"consistency=0.5"}, false},
      {"simulated_user", {}, true},
      {"simulated_user", {"accuracy=0.6", "availability=0.5", "latency=2", "knowledge=0.5"}, false},
      {"agent_trainer", {"q_table=" + (dir / "q.csv").string()}, true},
  };
  const int n = t.env->num_actions();
  for (const auto& c : cases) {
    for (FeedbackType type : {FeedbackType::advice, FeedbackType::persistent}) {
      auto trainer = test::make_plugin<Trainer>(Kind::trainer, c.plugin, c.overrides, t.env.get());
      auto reference = test::make_plugin<Trainer>(Kind::trainer, c.plugin, c.overrides, t.env.get());
      auto learner = test::make_plugin<Learner>(Kind::learner, "sarsa", {}, t.env.get());
      const Mishearing channel(n);
      const LoopParts parts{.environment = *t.env,
                            .learner = *learner,
                            .trainer = *trainer,
                            .channel = channel,
                            .feedback_probability = 0.5,
                            .theta_min = 0.5,
                            .max_steps = 100,
                            .type = type,
                            .retention = 0};
      InteractiveLoop loop(parts, 21, 22);
      std::vector<StepRecord> steps;
      std::size_t call = 0;
      int offered = 0;
      for (int e = 0; e < 20; ++e) {
        channel.given.clear();
        call = 0;
        const EpisodeRecord r = loop.run_episode(steps);
        offered += r.advice_offered;
        for (const auto& step : steps) {
          if (!step.advice_offered) continue;
          ASSERT_LT(call, channel.given.size()) << c.plugin;
          const int advised = channel.given[call++];
          EXPECT_TRUE(step.advised);
          EXPECT_EQ(step.action, (advised + 1) % n) << c.plugin << " state " << step.state;
          Rng unused(1);
          if (c.deterministic) {
            EXPECT_EQ(advised, reference->advise(step.state, unused)) << c.plugin;
          }
        }
        // Every delivery is an executed decision's, but for the truncated last one.
        EXPECT_GE(channel.given.size(), call);
        EXPECT_LE(channel.given.size(), call + 1);
      }
      EXPECT_GT(offered, 0) << c.plugin;
    }
  }
}

}  // namespace
}  // namespace irl
