// Sutton and Barto's qualitative results through the whole tool: on cliff walking
// SARSA's online return settles clearly above Q-learning's (figure 6.4), and on the
// windy gridworld episodes get shorter until they take about the optimal 15 steps
// plus exploration (figure 6.3).
#include <gtest/gtest.h>

#include <sstream>

#include "test_support.h"

namespace irl {
namespace {

namespace fs = std::filesystem;

const char* kExperiment = R"(name: book
seed: 7
run: {agents: 30, episodes: 300, max_steps: 100000}
environment: {plugin: cliff_walking}
learner: {plugin: sarsa, alpha: 0.5, gamma: 1.0, epsilon: 0.1}
feedback: {probability: 0}
conditions:
  cliff_sarsa: {}
  cliff_q_learning: {learner.plugin: q_learning}
  windy_sarsa: {environment: {plugin: windy_gridworld}, run.episodes: 170}
)";

TEST(Textbook, SarsaAboveQLearningOnTheCliffAndWindyEpisodesShorten) {
  const fs::path dir = test::temp_dir("textbook");
  test::write_file(dir / "book.yaml", kExperiment);
  const auto r = test::run_irl({"run", "book.yaml", "--quiet"}, dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const fs::path summary = dir / "results" / "book" / "summary.csv";
  const double sarsa = test::csv_value(summary, "cliff_sarsa", "return_mean");
  const double q = test::csv_value(summary, "cliff_q_learning", "return_mean");
  EXPECT_GT(sarsa - q, 10) << "sarsa " << sarsa << " q-learning " << q;
  EXPECT_GT(sarsa, -40);
  EXPECT_LT(q, -40);
  // Windy gridworld: the last 100 of 170 episodes average well under 30 steps, at
  // least the optimal 15, while the first episode takes hundreds.
  const double steps = test::csv_value(summary, "windy_sarsa", "steps");
  EXPECT_GT(steps, 15);
  EXPECT_LT(steps, 30);
  const auto episode_steps =
      test::csv_column(dir / "results" / "book" / "windy_sarsa" / "curve.csv", "steps");
  EXPECT_GT(episode_steps.at(0), 200) << "steps of the first episode";
}

}  // namespace
}  // namespace irl
