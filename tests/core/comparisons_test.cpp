// Comparisons (`compare:`): parsing with located errors, and the paired difference over
// replicates computed from summary rows.
#include <gtest/gtest.h>

#include "results/comparisons.h"
#include "config/experiment.h"
#include "results/results.h"
#include "util/stats.h"
#include "test_support.h"

namespace irl {
namespace {

namespace fs = std::filesystem;

const char* kBase = R"(name: t
environment: {plugin: cleaning_table}
learner: {plugin: sarsa}
run: {agents: 2, episodes: 3}
conditions: {rl: {feedback.probability: 0}, irl: {}}
)";

std::string problems_of(const std::string& text) {
  const fs::path dir = test::temp_dir("compare");
  test::write_file(dir / "e.yaml", text);
  try {
    load_experiment(dir / "e.yaml", {}, test::built_plugins());
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Comparisons, ParsedFromTheExperimentAndKeptInThePlanOrder) {
  const fs::path dir = test::temp_dir("compare");
  test::write_file(dir / "e.yaml", std::string(kBase) + "compare: {advice: [irl, rl], back: [rl, irl]}\n");
  const Experiment e = load_experiment(dir / "e.yaml", {}, test::built_plugins());
  ASSERT_EQ(e.comparisons.size(), 2u);
  EXPECT_EQ(e.comparisons[0].name, "advice");
  EXPECT_EQ(e.comparisons[0].a, "irl");
  EXPECT_EQ(e.comparisons[0].b, "rl");
  EXPECT_EQ(e.comparisons[1].a, "rl");
  EXPECT_EQ(e.points.size(), 2u);  // compare: is not a key of the points
}

TEST(Comparisons, BadEntriesNameFileLineAndKey) {
  const std::string unknown = problems_of(std::string(kBase) + "compare: {x: [irl, rll]}\n");
  EXPECT_NE(unknown.find("e.yaml:6:"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("compare.x: no condition named 'rll'; known: rl, irl"),
            std::string::npos) << unknown;
  EXPECT_NE(unknown.find("did you mean 'rl'"), std::string::npos) << unknown;
  EXPECT_NE(problems_of(std::string(kBase) + "compare: {x: [irl]}\n")
                .find("compare.x: expected two condition names: [a, b]"),
            std::string::npos);
  EXPECT_NE(problems_of(std::string(kBase) + "compare: {x: [irl, irl]}\n")
                .find("compares condition 'irl' with itself"),
            std::string::npos);
  EXPECT_NE(problems_of(std::string(kBase) + "compare: [irl, rl]\n").find("compare: expected a mapping"),
            std::string::npos);
  EXPECT_NE(problems_of(std::string(kBase) + "sweep: {compare.x: [1]}\n").find("cannot be swept"),
            std::string::npos);
}

PointSummary row(const std::string& condition, const std::string& eta, int replicate,
                 double mean, double half) {
  PointSummary r;
  r.condition = condition;
  r.id = condition + "+eta=" + eta + "+replicate=" + std::to_string(replicate);
  r.assignment = {{"affordance.eta", eta}, {"replicate", std::to_string(replicate)}};
  r.return_mean = mean;
  r.return_low = mean - half;
  r.return_high = mean + half;
  return r;
}

TEST(Comparisons, PairedWithinReplicateAndSweepValue) {
  // eta 0.5: a - b = 0.3, 0.1, 0.2 in the three replicates; eta 1: a - b = -0.1 each time.
  // b's first point comes before a's (as rl comes before irl in a plan).
  std::vector<PointSummary> rows = {
      row("b", "0.5", 1, 0.2, 0.04), row("a", "0.5", 1, 0.5, 0.03), row("a", "0.5", 2, 0.4, 0.03),
      row("b", "0.5", 2, 0.3, 0.04), row("a", "0.5", 3, 0.0, 0.03), row("b", "0.5", 3, -0.2, 0.04),
      row("a", "1", 1, 0.1, 0.03),   row("b", "1", 1, 0.2, 0.04),   row("a", "1", 2, 0.0, 0.03),
      row("b", "1", 2, 0.1, 0.04),   row("c", "1", 1, 9.0, 0.01)};
  const auto out = compare_points({{"ab", "a", "b"}}, rows);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].assignment, (std::vector<std::pair<std::string, std::string>>{{"affordance.eta", "0.5"}}));
  EXPECT_EQ(out[0].replicates, 3);
  EXPECT_NEAR(out[0].difference, 0.2, 1e-12);
  const std::vector<double> d = {0.3, 0.1, 0.2};
  const MeanCi m = mean_ci(d);
  EXPECT_NEAR(out[0].replicate_low, m.low, 1e-12);
  EXPECT_NEAR(out[0].replicate_high, m.high, 1e-12);
  EXPECT_NEAR(out[0].agents_half, 0.05, 1e-12);  // sqrt(0.03^2 + 0.04^2)
  EXPECT_EQ(out[0].a_better, 3);
  EXPECT_EQ(out[0].verdict, m.low > 0 ? "a" : "neither");
  EXPECT_EQ(out[1].replicates, 2);
  EXPECT_NEAR(out[1].difference, -0.1, 1e-12);
  EXPECT_EQ(out[1].a_better, 0);
  // Identical differences: a zero-width interval below 0.
  EXPECT_EQ(out[1].verdict, "b");
  const std::string csv = comparisons_csv(out);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "comparison,a,b,affordance.eta,replicates,difference,replicate_ci95_low,"
            "replicate_ci95_high,agents_ci95_half,a_better_replicates,verdict");
}

TEST(Comparisons, OneReplicateFallsBackToTheIntervalOverAgents) {
  PointSummary a, b;
  a.condition = "a";
  b.condition = "b";
  a.return_mean = 0.10, a.return_low = 0.07, a.return_high = 0.13;  // half 0.03
  b.return_mean = 0.07, b.return_low = 0.03, b.return_high = 0.11;  // half 0.04
  auto out = compare_points({{"ab", "a", "b"}}, {a, b});
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].replicates, 1);
  EXPECT_NEAR(out[0].agents_half, 0.05, 1e-12);
  EXPECT_NEAR(out[0].difference, 0.03, 1e-12);
  EXPECT_EQ(out[0].verdict, "neither");  // 0.03 - 0.05 < 0 < 0.03 + 0.05
  b.return_mean = 0.03, b.return_low = -0.01, b.return_high = 0.07;
  EXPECT_EQ(compare_points({{"ab", "a", "b"}}, {a, b})[0].verdict, "a");  // 0.07 - 0.05 > 0
}

}  // namespace
}  // namespace irl
