// The integration contract (core/include/irl/integration.h), for every integration
// plugin the build makes: bound to the paper's modalities (speech, then gestures), its
// answer to any predictions is the label of one of them or none, with a confidence in
// [0, 1]; nothing in, nothing out; and a rule whose contract.yaml says
// `order_independent: true` answers the same to the modalities in either order. A new
// rule is checked without a line added here.
#include <gtest/gtest.h>

#include <array>
#include <set>
#include <string>

#include "contract.h"
#include "irl/integration.h"
#include "irl/rng.h"

namespace irl {
namespace {

class IntegrationContract : public ::testing::TestWithParam<test::ContractCase> {
 protected:
  void SetUp() override {
    env_ = test::contract_environment(GetParam().environment);
    rule_ = test::contract_plugin_as<Integration>(Kind::integration, GetParam(), *env_, 1);
    rule_->bind(kNames);
  }
  /// A recogniser's answer: a label (or none, one time in five) and a confidence.
  Prediction draw(Rng& rng) const {
    if (rng.uniform() < 0.2) return {kNoLabel, 0.0};
    const double c = rng.uniform();
    return {static_cast<int>(rng.uniform() * env_->num_actions()), c < 0.1 ? 0.0 : c > 0.9 ? 1.0 : c};
  }
  const std::array<std::string, 2> kNames{"speech", "gestures"};
  std::unique_ptr<Environment> env_;
  std::unique_ptr<Integration> rule_;
};

TEST_P(IntegrationContract, AnswersALabelOfAnInputOrNoneWithAConfidenceInZeroOne) {
  Rng rng(17);
  for (int i = 0; i < 20000; ++i) {
    const std::array<Prediction, 2> in{draw(rng), draw(rng)};
    const Prediction out = rule_->integrate(in);
    SCOPED_TRACE(testing::Message() << "speech " << in[0].label << " (" << in[0].confidence
                                    << "), gestures " << in[1].label << " (" << in[1].confidence << ")");
    ASSERT_GE(out.confidence, 0.0);
    ASSERT_LE(out.confidence, 1.0);
    if (out.label == kNoLabel) continue;
    ASSERT_TRUE(out.label == in[0].label || out.label == in[1].label) << "answered " << out.label;
  }
}

TEST_P(IntegrationContract, NothingInIsNothingOut) {
  const std::array<Prediction, 2> none{Prediction{kNoLabel, 0.0}, Prediction{kNoLabel, 0.0}};
  EXPECT_EQ(rule_->integrate(none).label, kNoLabel);
}

TEST_P(IntegrationContract, AnswersTheSameInEitherOrderWhereItSaysSo) {
  if (!test::contract_flag(GetParam().plugin, "order_independent"))
    GTEST_SKIP() << GetParam().plugin << " does not say it is order-independent (contract.yaml)";
  Rng rng(19);
  for (int i = 0; i < 20000; ++i) {
    const std::array<Prediction, 2> in{draw(rng), draw(rng)}, swapped{in[1], in[0]};
    const Prediction a = rule_->integrate(in), b = rule_->integrate(swapped);
    ASSERT_EQ(a.label, b.label);
    ASSERT_DOUBLE_EQ(a.confidence, b.confidence);
  }
}

/// One case per rule: a rule does not depend on the environment but for its classes.
std::vector<test::ContractCase> cases() {
  std::vector<test::ContractCase> out;
  std::set<std::string> seen;
  for (const auto& c : test::contract_cases(Kind::integration))
    if (seen.insert(c.plugin).second) out.push_back(c);
  return out;
}

IRL_FOR_EVERY_PLUGIN(IntegrationContract, cases)

}  // namespace
}  // namespace irl
