// The affordance contract (core/include/irl/affordance.h), for every affordance plugin
// the build makes with every environment its contract.yaml admits: it answers for every
// (state, action) of the states episodes visit, its effects are finite and of the
// encoding's size, and predicts_failure says what its predicted effect says. A new
// affordance model is checked without a line added here.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "contract.h"
#include "irl/affordance.h"

namespace irl {
namespace {

class AffordanceContract : public ::testing::TestWithParam<test::ContractCase> {};

TEST_P(AffordanceContract, AnswersForEveryStateAndAction) {
  const auto env = test::contract_environment(GetParam().environment);
  const auto model = test::contract_plugin_as<Affordance>(Kind::affordance, GetParam(), *env, 5);
  const auto n = static_cast<std::size_t>(env->encoding_size());
  std::vector<float> effect(n + 1);
  for (int s : episode_states(*env))
    for (int a = 0; a < env->num_actions(); ++a) {
      SCOPED_TRACE(env->describe(s) + " / " + std::string(env->action_name(a)));
      std::fill(effect.begin(), effect.end(), std::nanf(""));
      model->predict(s, a, std::span<float>(effect).first(n));
      for (std::size_t k = 0; k < n; ++k) ASSERT_TRUE(std::isfinite(effect[k])) << "output " << k;
      EXPECT_TRUE(std::isnan(effect[n])) << "wrote past encoding_size()";
      EXPECT_EQ(model->predicts_failure(s, a), effect_is_failure(std::span<float>(effect).first(n)));
      EXPECT_EQ(model->predicts_failure(s, a), model->predicts_failure(s, a));
    }
  for (double e : model->training_errors()) EXPECT_TRUE(std::isfinite(e));
}

std::vector<test::ContractCase> cases() { return test::contract_cases(Kind::affordance); }

IRL_FOR_EVERY_PLUGIN(AffordanceContract, cases)

}  // namespace
}  // namespace irl
