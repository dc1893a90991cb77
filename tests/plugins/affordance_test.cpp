// The contextual-affordance models on the cleaning table: the oracle is exact, and
// the Levenberg-Marquardt network of docs/method.md section 4 predicts at least 99% of the
// 371 outcomes exactly; its trained network is cached and reused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "irl/affordance.h"
#include "test_support.h"

namespace irl {
namespace {

class Affordances : public ::testing::Test {
 protected:
  std::unique_ptr<Environment> env =
      test::make_plugin<Environment>(Kind::environment, "cleaning_table");
  std::unique_ptr<Affordance> make(const std::string& name, std::vector<std::string> overrides = {},
                                   std::uint64_t seed = 2018) {
    return test::make_plugin<Affordance>(Kind::affordance, name, overrides, env.get(), seed);
  }
};

TEST_F(Affordances, DataSetHas371PairsAndTargetsAreNextEncodingsOrZeros) {
  const auto pairs = affordance_pairs(*env, 0, 1);
  EXPECT_EQ(pairs.size(), 371u);
  int zeros = 0;
  std::vector<float> input(20), target(13);
  for (const auto& p : pairs) {
    affordance_input(*env, p.state, p.action, input);
    EXPECT_EQ(input[static_cast<std::size_t>(13 + p.action)], 1.0f);
    affordance_target(*env, p.state, p.action, target);
    zeros += effect_is_failure(target);
  }
  EXPECT_EQ(zeros, 176);
  const auto split = affordance_pairs(*env, 0.2, 1);
  EXPECT_EQ(std::count_if(split.begin(), split.end(), [](auto& p) { return p.held_out; }), 74);
  EXPECT_EQ(affordance_pairs(*env, 0.2, 1)[5].held_out, split[5].held_out);  // deterministic
}

TEST_F(Affordances, OracleIsExact) {
  auto oracle = make("affordance_oracle");
  const auto pairs = affordance_pairs(*env, 0, 1);
  const AffordanceAccuracy a = evaluate_affordance(*oracle, *env, pairs, false);
  EXPECT_EQ(a.exact, 371);
  EXPECT_EQ(a.fails_predicted_fails, 176);
  EXPECT_EQ(a.ok_predicted_ok, 195);
  for (const auto& p : pairs)
    EXPECT_EQ(oracle->predicts_failure(p.state, p.action), env->step(p.state, p.action).failed());
}

TEST_F(Affordances, NetworkPredictsAtLeast99PercentOfOutcomes) {
  const auto cache = test::temp_dir("mlp-cache");
  auto net = make("affordance_mlp", {"cache_dir=" + cache.string()});
  const auto errors = net->training_errors();
  ASSERT_EQ(errors.size(), 101u);  // before training, then 100 epochs
  EXPECT_LT(errors.back(), errors.front() / 10);
  const auto pairs = affordance_pairs(*env, 0, 1);
  const AffordanceAccuracy a = evaluate_affordance(*net, *env, pairs, false);
  RecordProperty("accuracy", std::to_string(a.share()));
  EXPECT_GE(a.share(), 0.99) << a.exact << " of " << a.pairs;
  // The table the loop reads agrees with the network's own predictions.
  std::vector<float> effect(13);
  for (const auto& p : pairs) {
    net->predict(p.state, p.action, effect);
    EXPECT_EQ(net->predicts_failure(p.state, p.action), effect_is_failure(effect));
  }
  // A second creation reuses the saved network: no training, same predictions.
  auto again = make("affordance_mlp", {"cache_dir=" + cache.string()});
  EXPECT_TRUE(again->training_errors().empty());
  std::vector<float> first(13), second(13);
  net->predict(3, 2, first);
  again->predict(3, 2, second);
  EXPECT_EQ(first, second);
  // Another seed is another training set hash: trained anew.
  auto other = make("affordance_mlp", {"cache_dir=" + cache.string(), "epochs=2"}, 7);
  EXPECT_EQ(other->training_errors().size(), 3u);
}

TEST_F(Affordances, DamagedCacheIsRetrainedNotUsed) {
  const auto cache = test::temp_dir("damaged-cache");
  const std::vector<std::string> small{"cache_dir=" + cache.string(), "hidden=4", "epochs=3"};
  make("affordance_mlp", small);
  std::filesystem::path file;
  for (const auto& f : std::filesystem::directory_iterator(cache)) file = f.path();
  ASSERT_FALSE(file.empty());
  const std::string original = test::read_file(file);
  std::string damaged = original;
  damaged[damaged.find("w2 ") + 3] = damaged[damaged.find("w2 ") + 3] == '1' ? '2' : '1';
  test::write_file(file, damaged);
  auto retrained = make("affordance_mlp", small);
  EXPECT_EQ(retrained->training_errors().size(), 4u);
  // Retrained and rewritten: training is deterministic, so the first file's bytes.
  const std::string rewritten = test::read_file(file);
  EXPECT_NE(rewritten, damaged);
  EXPECT_EQ(rewritten, original);
  // The rewritten cache is good again: the next creation loads it, no training.
  auto reused = make("affordance_mlp", small);
  EXPECT_TRUE(reused->training_errors().empty());
  std::vector<float> a(13), b(13);
  retrained->predict(3, 2, a);
  reused->predict(3, 2, b);
  EXPECT_EQ(a, b);
}

TEST_F(Affordances, HoldoutKeepsPairsOutOfTraining) {
  const std::vector<std::string> small{"cache_dir=", "hidden=8", "epochs=20"};
  std::vector<std::string> half = small;
  half.push_back("holdout=0.5");
  auto net = make("affordance_mlp", half);
  const auto pairs = affordance_pairs(*env, 0.5, 2018);
  const auto trained = evaluate_affordance(*net, *env, pairs, false);
  const auto held = evaluate_affordance(*net, *env, pairs, true);
  EXPECT_EQ(trained.pairs, 185);
  EXPECT_EQ(held.pairs, 186);
  // What training saw: its last error is the network's error on the 185 pairs not
  // held out, not on all 371.
  const double last = net->training_errors().back();
  auto everything = affordance_pairs(*env, 0, 2018);
  const double on_all = evaluate_affordance(*net, *env, everything, false).mean_squared_error;
  EXPECT_NEAR(trained.mean_squared_error, last, 1e-6 * last);
  EXPECT_GT(std::abs(on_all - last), 1e-3 * last) << on_all << " vs " << last;
  // The pairs held out are predicted worse than those trained on.
  EXPECT_GT(held.mean_squared_error, trained.mean_squared_error);
  // A network trained on every pair (same seed, same start) is another network.
  auto all = make("affordance_mlp", small);
  EXPECT_NE(all->training_errors().back(), last);
}

}  // namespace
}  // namespace irl
