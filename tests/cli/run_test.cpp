// The irl tool end to end: the quick-start experiment reproduces IRL's advantage,
// results do not depend on the number of threads, and the other commands answer.
#include <gtest/gtest.h>

#include <sstream>

#include "test_support.h"

namespace irl {
namespace {

namespace fs = std::filesystem;

using test::read_csv;
using test::stable_metadata;

double column(const fs::path& file, const std::string& point, const std::string& name) {
  return test::csv_value(file, point, name);
}

TEST(Run, QuickStartExperimentShowsIrlAboveRl) {
  const fs::path results = test::temp_dir("quick") / "results";
  const auto run = test::run_irl({"run", test::source_path("experiments/rl_vs_irl.yaml").string(),
                                  "--results", results.string()});
  ASSERT_EQ(run.status, 0) << run.err;
  const fs::path dir = results / "rl_vs_irl";
  for (const char* point : {"rl", "irl"})
    for (const char* file : {"curve.csv", "returns.csv", "config.yaml", "metadata.yaml"})
      EXPECT_TRUE(fs::is_regular_file(dir / point / file)) << point << "/" << file;
  const fs::path summary = dir / "summary.csv";
  const double rl = column(summary, "rl", "return_mean");
  const double irl = column(summary, "irl", "return_mean");
  EXPECT_GT(irl - rl, 0.5) << "rl " << rl << " irl " << irl;
  EXPECT_EQ(column(summary, "rl", "advice_offered"), 0);
  EXPECT_GT(column(summary, "irl", "advice_offered"), 0);
  EXPECT_EQ(column(summary, "irl", "advice_accepted"), column(summary, "irl", "advice_correct"));
  // 500 episodes plus the header; 100 agents plus the header.
  EXPECT_EQ(read_csv(dir / "irl" / "curve.csv").size(), 501u);
  EXPECT_EQ(read_csv(dir / "irl" / "returns.csv").size(), 101u);
  EXPECT_NE(run.out.find("results: "), std::string::npos);
}

TEST(Run, OneThreadAndTwoThreadsWriteIdenticalResults) {
  const fs::path root = test::temp_dir("threads");
  for (const char* threads : {"1", "2"}) {
    const auto run = test::run_irl({"run", test::source_path("experiments/rl_vs_irl.yaml").string(),
                                    "run.agents=7", "run.episodes=50", "--threads", threads,
                                    "--results", (root / threads).string(), "--quiet"});
    ASSERT_EQ(run.status, 0) << run.err;
  }
  for (const char* point : {"rl", "irl"}) {
    for (const char* file : {"curve.csv", "returns.csv", "config.yaml"}) {
      const auto one = test::read_file(root / "1" / "rl_vs_irl" / point / file);
      EXPECT_FALSE(one.empty());
      EXPECT_EQ(one, test::read_file(root / "2" / "rl_vs_irl" / point / file)) << point << file;
    }
    EXPECT_EQ(stable_metadata(root / "1" / "rl_vs_irl" / point / "metadata.yaml"),
              stable_metadata(root / "2" / "rl_vs_irl" / point / "metadata.yaml"));
  }
  EXPECT_EQ(test::read_file(root / "1" / "rl_vs_irl" / "summary.csv"),
            test::read_file(root / "2" / "rl_vs_irl" / "summary.csv"));
}

TEST(Run, ADifferentSeedGivesDifferentReturns) {
  const fs::path root = test::temp_dir("seeds");
  for (const char* seed : {"seed=1", "seed=2"}) {
    const auto run = test::run_irl({"run", test::source_path("experiments/rl_vs_irl.yaml").string(),
                                    "run.agents=3", "run.episodes=20", seed, "--results",
                                    (root / seed).string(), "--quiet"});
    ASSERT_EQ(run.status, 0) << run.err;
  }
  EXPECT_NE(test::read_file(root / "seed=1" / "rl_vs_irl" / "irl" / "returns.csv"),
            test::read_file(root / "seed=2" / "rl_vs_irl" / "irl" / "returns.csv"));
}

TEST(Commands, ValidateChecksWithoutWriting) {
  const fs::path cwd = test::temp_dir("validate");
  const auto run =
      test::run_irl({"validate", test::source_path("experiments/rl_vs_irl.yaml").string()}, cwd);
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("valid; experiment 'rl_vs_irl', 2 point(s)"), std::string::npos)
      << run.out;
  EXPECT_TRUE(fs::is_empty(cwd));
}

TEST(Commands, PluginsListsKindNameVersionFileAndParameters) {
  const auto run = test::run_irl({"plugins"});
  ASSERT_EQ(run.status, 0) << run.err;
  for (const char* expected : {"environment  cleaning_table 1.0.0", "learner      sarsa 1.0.0",
                               "learner      q_learning 1.0.0", "trainer      oracle 1.0.0",
                               "irl_sarsa.so", "alpha", "real in (0, 1]", "consistency",
                               "    view: yes (irl replay and irl live draw it)"})
    EXPECT_NE(run.out.find(expected), std::string::npos) << expected << "\n" << run.out;
}

TEST(Commands, EnvTablePrintsAll371Pairs) {
  const auto run = test::run_irl({"env", "table", "cleaning_table"});
  ASSERT_EQ(run.status, 0) << run.err;
  std::istringstream in(run.out);
  std::string line;
  int rows = 0, failed = 0;
  std::getline(in, line);
  EXPECT_EQ(line, "state,encoding,description,action,outcome,next_state,reward");
  while (std::getline(in, line)) {
    ++rows;
    failed += line.find(",failed,") != std::string::npos;
  }
  EXPECT_EQ(rows, 371);
  EXPECT_EQ(failed, 176);
  EXPECT_NE(run.out.find("0,1 0 0 0 0 1 1 0 0 1 0 1 0,hand=free@home goblet=left left=dirty "
                         "right=dirty,grasp,moved,"),
            std::string::npos);
}

}  // namespace
}  // namespace irl
