// The trainer contract (core/include/irl/trainer.h), for every trainer plugin the build
// makes with every environment its contract.yaml admits: in every state, over many
// episodes, it advises one of the environment's actions or none, and its latency is not
// negative. A new trainer is checked without a line added here.
#include <gtest/gtest.h>

#include "contract.h"
#include "irl/rng.h"
#include "irl/trainer.h"

namespace irl {
namespace {

class TrainerContract : public ::testing::TestWithParam<test::ContractCase> {};

TEST_P(TrainerContract, AdvisesALegalActionOrNone) {
  const auto env = test::contract_environment(GetParam().environment);
  const auto trainer = test::contract_plugin_as<Trainer>(Kind::trainer, GetParam(), *env, 7);
  EXPECT_GE(trainer->latency(), 0);
  Rng rng(13);
  for (int episode = 0; episode < 20; ++episode) {
    trainer->begin_episode(episode);
    for (int s = 0; s < env->num_states(); ++s) {
      if (env->is_final(s)) continue;
      const int a = trainer->advise(s, rng);
      ASSERT_TRUE(a == kNoAdvice || (a >= 0 && a < env->num_actions()))
          << "advised " << a << " in " << env->describe(s);
    }
  }
}

std::vector<test::ContractCase> cases() { return test::contract_cases(Kind::trainer); }

IRL_FOR_EVERY_PLUGIN(TrainerContract, cases)

}  // namespace
}  // namespace irl
