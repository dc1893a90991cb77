// The oracle trainer: its policy solves the cleaning table in the optimal 15 steps,
// and `consistency` sets how often its advice is that policy's action.
#include <gtest/gtest.h>

#include "irl/environment.h"
#include "irl/trainer.h"
#include "test_support.h"

namespace irl {
namespace {

TEST(Oracle, PolicyReachesTheFinalStateIn15Steps) {
  auto env = test::make_plugin<Environment>(Kind::environment, "cleaning_table");
  auto oracle = test::make_plugin<Trainer>(Kind::trainer, "oracle", {}, env.get());
  Rng rng(1);
  int s = env->initial_state(rng);
  double ret = 0;
  int steps = 0;
  while (steps < 100) {
    const Outcome o = env->step(s, oracle->advise(s, rng));
    ret += o.reward;
    ++steps;
    if (o.terminal) {
      EXPECT_FALSE(o.failed());
      break;
    }
    s = o.next;
  }
  EXPECT_EQ(steps, 15);
  EXPECT_NEAR(ret, 0.86, 1e-12);
}

TEST(Oracle, ConsistencySetsTheShareOfOptimalAdvice) {
  auto env = test::make_plugin<Environment>(Kind::environment, "cleaning_table");
  auto perfect = test::make_plugin<Trainer>(Kind::trainer, "oracle", {}, env.get());
  for (double consistency : {0.0, 0.5, 0.8}) {
    auto oracle = test::make_plugin<Trainer>(
        Kind::trainer, "oracle", {"consistency=" + std::to_string(consistency)}, env.get());
    Rng rng(11), other(12);
    int optimal = 0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
      const int s = static_cast<int>(rng.below(53));
      optimal += oracle->advise(s, rng) == perfect->advise(s, other);
    }
    EXPECT_NEAR(optimal / static_cast<double>(n), consistency, 0.015) << consistency;
  }
}

}  // namespace
}  // namespace irl
