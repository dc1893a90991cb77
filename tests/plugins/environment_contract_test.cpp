// The environment contract (core/include/irl/environment.h), checked for every
// environment plugin the build makes, at its default parameters: what the loop, the
// oracle and the affordance model rely on. A new environment plugin is checked by
// these tests without a line added here (in the spirit of OpenSpiel's basic tests).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <set>

#include "irl/action_set.h"
#include "irl/environment.h"
#include "irl/view.h"
#include "registry/registry.h"
#include "test_support.h"

namespace irl {
namespace {

class EnvironmentContract : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    env_ = test::make_plugin<Environment>(Kind::environment, GetParam());
    ASSERT_NE(env_, nullptr);
  }
  std::unique_ptr<Environment> env_;
};

TEST_P(EnvironmentContract, SizesAndNamesAreConsistent) {
  const Environment& env = *env_;
  ASSERT_GE(env.num_states(), 1);
  ASSERT_GE(env.num_actions(), 1);
  ASSERT_LE(env.num_actions(), kMaxActions);
  std::set<std::string> names;
  for (int a = 0; a < env.num_actions(); ++a) {
    const std::string name(env.action_name(a));
    EXPECT_FALSE(name.empty()) << "action " << a;
    EXPECT_TRUE(names.insert(name).second) << "two actions named " << name;
  }
  std::set<std::string> described;
  for (int s = 0; s < env.num_states(); ++s) {
    const std::string d = env.describe(s);
    EXPECT_FALSE(d.empty()) << "state " << s;
    EXPECT_TRUE(described.insert(d).second) << "two states described as " << d;
  }
  ASSERT_GE(env.encoding_size(), 1);
}

TEST_P(EnvironmentContract, InitialStatesAreStatesAndTheOnesInitialStateReturns) {
  const Environment& env = *env_;
  const std::vector<int> initial = env.initial_states();
  ASSERT_FALSE(initial.empty());
  const std::set<int> listed(initial.begin(), initial.end());
  for (int s : initial) {
    EXPECT_GE(s, 0);
    EXPECT_LT(s, env.num_states());
    EXPECT_FALSE(env.is_final(s)) << "an episode that starts finished: " << env.describe(s);
  }
  Rng rng(7);
  for (int i = 0; i < 200; ++i) {
    const int s = env.initial_state(rng);
    EXPECT_TRUE(listed.count(s)) << "initial_state() returned " << s << ", not listed";
  }
}

TEST_P(EnvironmentContract, TheModelIsDeterministicAndClosedOverItsStates) {
  const Environment& env = *env_;
  for (int s = 0; s < env.num_states(); ++s)
    for (int a = 0; a < env.num_actions(); ++a) {
      const Outcome o = env.step(s, a), again = env.step(s, a);
      SCOPED_TRACE(env.describe(s) + " / " + std::string(env.action_name(a)));
      EXPECT_EQ(o.next, again.next);
      EXPECT_EQ(o.reward, again.reward);
      EXPECT_EQ(o.terminal, again.terminal);
      EXPECT_TRUE(std::isfinite(o.reward));
      if (o.failed()) {
        EXPECT_TRUE(o.terminal) << "a failed state ends the episode";
        continue;
      }
      ASSERT_GE(o.next, 0);
      ASSERT_LT(o.next, env.num_states());
      EXPECT_EQ(o.terminal, env.is_final(o.next)) << "terminal exactly on entering a final state";
    }
}

TEST_P(EnvironmentContract, EveryStateIsReachedAndEpisodeStatesAreASubset) {
  const Environment& env = *env_;
  // States are what the model reaches from the initial states (through final states too).
  std::vector<bool> seen(static_cast<std::size_t>(env.num_states()), false);
  std::vector<int> frontier = env.initial_states();
  for (int s : frontier) seen[static_cast<std::size_t>(s)] = true;
  while (!frontier.empty()) {
    const int s = frontier.back();
    frontier.pop_back();
    for (int a = 0; a < env.num_actions(); ++a) {
      const Outcome o = env.step(s, a);
      if (!o.failed() && !seen[static_cast<std::size_t>(o.next)]) {
        seen[static_cast<std::size_t>(o.next)] = true;
        frontier.push_back(o.next);
      }
    }
  }
  for (int s = 0; s < env.num_states(); ++s)
    EXPECT_TRUE(seen[static_cast<std::size_t>(s)]) << "state " << env.describe(s) << " is unreachable";
  const std::vector<int> visited = episode_states(env);
  EXPECT_FALSE(visited.empty());
  EXPECT_LE(visited.size(), static_cast<std::size_t>(env.num_states()));
  for (int s : visited) {
    EXPECT_GE(s, 0);
    EXPECT_LT(s, env.num_states());
  }
}

TEST_P(EnvironmentContract, EncodingsAreFiniteAndTellStatesApart) {
  const Environment& env = *env_;
  const auto n = static_cast<std::size_t>(env.encoding_size());
  std::set<std::vector<float>> codes;
  std::vector<float> code(n);
  for (int s = 0; s < env.num_states(); ++s) {
    std::fill(code.begin(), code.end(), std::nanf(""));
    env.encode(s, code);
    for (float v : code) EXPECT_TRUE(std::isfinite(v)) << "state " << env.describe(s);
    EXPECT_TRUE(codes.insert(code).second) << "state " << env.describe(s) << " encoded as another";
  }
}

/// A canvas of `width` x `height` over `pixels`, filled with a colour no view draws.
Canvas sentinel_canvas(std::vector<std::uint8_t>& pixels, int width, int height) {
  pixels.assign(static_cast<std::size_t>(width * height * 3), 0);
  for (std::size_t i = 0; i < pixels.size(); ++i) pixels[i] = static_cast<std::uint8_t>(1 + i % 3);
  return {pixels.data(), width, height, static_cast<std::size_t>(width * 3)};
}

/// Pixels still of the sentinel colour.
long undrawn(const std::vector<std::uint8_t>& pixels) {
  long n = 0;
  for (std::size_t i = 0; i + 2 < pixels.size(); i += 3)
    n += pixels[i] == 1 && pixels[i + 1] == 2 && pixels[i + 2] == 3;
  return n;
}

// The view (irl/view.h), where the environment has one: every state an episode visits
// drawn as a still fills the whole canvas, at the host's scene size and at a smaller
// one, and no two states look the same; every step from those states is drawn at its
// middle and end, failed steps and every verdict included.
TEST_P(EnvironmentContract, AViewDrawsEveryStateDistinctlyAndEveryStep) {
  const Descriptor& d = *test::built_plugins().find(Kind::environment, GetParam())->descriptor;
  if (d.view == nullptr) GTEST_SKIP() << GetParam() << " has no view";
  const Environment& env = *env_;
  const std::unique_ptr<View> view = d.view(env);
  ASSERT_NE(view, nullptr);
  std::vector<std::uint8_t> pixels;
  std::map<std::vector<std::uint8_t>, int> seen;
  for (const int s : episode_states(env)) {
    for (const auto& [w, h] : {std::pair{kSceneWidth, kSceneHeight}, std::pair{320, 180}}) {
      const Canvas canvas = sentinel_canvas(pixels, w, h);
      view->draw({s, s, -1, 1, Verdict::none}, canvas);
      EXPECT_EQ(undrawn(pixels), 0) << env.describe(s) << " at " << w << " x " << h;
    }
    const auto [other, fresh] = seen.emplace(pixels, s);
    EXPECT_TRUE(fresh) << env.describe(s) << " looks like " << env.describe(other->second);
    for (int a = 0; a < env.num_actions(); ++a) {
      const Outcome o = env.step(s, a);
      for (const double t : {0.5, 1.0}) {
        const Verdict verdict = t < 1                 ? Verdict::none
                                : o.failed()          ? Verdict::failed
                                : env.is_final(o.next) ? Verdict::final
                                                       : Verdict::truncated;
        const Canvas canvas = sentinel_canvas(pixels, kSceneWidth, kSceneHeight);
        view->draw({s, o.next, a, t, verdict}, canvas);
        EXPECT_EQ(undrawn(pixels), 0) << env.describe(s) << " / " << env.action_name(a) << " at " << t;
      }
    }
  }
}

std::vector<std::string> environments() { return test::built_plugins().names(Kind::environment); }

INSTANTIATE_TEST_SUITE_P(EveryEnvironmentPlugin, EnvironmentContract,
                         ::testing::ValuesIn(environments()),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

// The instantiation above must not be empty: a registry that lost its plugins would
// otherwise pass by checking nothing.
TEST(EnvironmentContractCoverage, TheBuildMakesAnEnvironment) {
  EXPECT_FALSE(environments().empty()) << "no environment plugin was built";
}

}  // namespace
}  // namespace irl
