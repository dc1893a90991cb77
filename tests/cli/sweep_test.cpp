// Sweeps in pieces: shards and point lists merged equal a local run file for file,
// --resume skips finished points and refuses changed ones, and merge checks what it
// is given.
#include <gtest/gtest.h>

#include <sstream>

#include "test_support.h"

namespace irl {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kSweep{test::source_path("experiments/rl_vs_irl.yaml").string(),
                                      "run.agents=6", "run.episodes=40",
                                      "sweep={learner.alpha: [0.1, 0.3, 0.5]}", "--quiet"};

test::Run irl_run(const fs::path& cwd, std::vector<std::string> extra) {
  std::vector<std::string> args{"run"};
  args.insert(args.end(), kSweep.begin(), kSweep.end());
  args.insert(args.end(), extra.begin(), extra.end());
  return test::run_irl(args, cwd);
}

/// Every file under `dir` with its content; metadata without what may differ
/// between machines and runs (host, threads, timings).
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& f : fs::recursive_directory_iterator(dir)) {
    if (!f.is_regular_file()) continue;
    const std::string rel = fs::relative(f.path(), dir).string();
    if (rel.rfind("slurm", 0) == 0) continue;
    files[rel] = f.path().filename() == "metadata.yaml" ? test::stable_metadata(f.path())
                                                        : test::read_file(f.path());
  }
  return files;
}

TEST(Sweep, ShardsMergedEqualALocalRun) {
  const fs::path local = test::temp_dir("local"), pieces = test::temp_dir("pieces");
  ASSERT_EQ(irl_run(local, {}).status, 0);
  ASSERT_EQ(irl_run(pieces, {"--shard", "0/2"}).status, 0);
  EXPECT_FALSE(fs::exists(pieces / "results" / "rl_vs_irl" / "summary.csv"));
  const auto merge_early = test::run_irl({"merge", "results/rl_vs_irl"}, pieces);
  EXPECT_EQ(merge_early.status, 1);
  EXPECT_NE(merge_early.out.find("missing (3): irl+learner.alpha=0.1 irl+learner.alpha=0.3 "
                                 "irl+learner.alpha=0.5"),
            std::string::npos)
      << merge_early.out;
  EXPECT_NE(merge_early.out.find("resubmit: irl run "), std::string::npos);
  EXPECT_NE(merge_early.out.find("--points irl+learner.alpha=0.1,irl+learner.alpha=0.3,"
                                 "irl+learner.alpha=0.5 --resume"),

            std::string::npos)
      << merge_early.out;
  ASSERT_EQ(irl_run(pieces, {"--points", "1,3-3", "--threads", "1"}).status, 0);
  ASSERT_EQ(irl_run(pieces, {"--shard", "1/2", "--resume"}).status, 0);  // 5 is left
  const auto merged = test::run_irl({"merge", "results/rl_vs_irl"}, pieces);
  ASSERT_EQ(merged.status, 0) << merged.out << merged.err;
  const auto a = snapshot(local / "results"), b = snapshot(pieces / "results");
  EXPECT_EQ(a.size(), b.size());
  for (const auto& [file, text] : a) EXPECT_EQ(text, b.count(file) ? b.at(file) : "") << file;
}

TEST(Sweep, TheResubmitCommandKeepsTheRunsCache) {
  const fs::path dir = test::temp_dir("resubmit-cache");
  ASSERT_EQ(irl_run(dir, {"--shard", "0/2", "--cache", "my cache"}).status, 0);
  EXPECT_NE(test::read_file(dir / "results/rl_vs_irl/plan.yaml").find("cache: my cache"),
            std::string::npos);
  const auto merged = test::run_irl({"merge", "results/rl_vs_irl"}, dir);
  EXPECT_EQ(merged.status, 1);
  EXPECT_NE(merged.out.find(" --cache 'my cache' --resume\n"), std::string::npos) << merged.out;
  // Without --cache the plan names none, and the command adds none.
  const fs::path plain = test::temp_dir("resubmit-no-cache");
  ASSERT_EQ(irl_run(plain, {"--shard", "0/2"}).status, 0);
  const auto again = test::run_irl({"merge", "results/rl_vs_irl"}, plain);
  EXPECT_EQ(again.out.find("--cache"), std::string::npos) << again.out;
}

TEST(Sweep, AnEarlierRunsPointFoldersAreNamedAndLeftOutOfTheSummary) {
  const fs::path dir = test::temp_dir("stray-points");
  ASSERT_EQ(irl_run(dir, {}).status, 0);
  const fs::path experiment = dir / "results" / "rl_vs_irl";
  fs::copy(experiment / "irl+learner.alpha=0.3", experiment / "rl_old",
           fs::copy_options::recursive);
  const auto again = irl_run(dir, {});
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_NE(again.err.find("1 folder(s) not of this plan, left alone and not in summary.csv or "
                           "the figures (an earlier run's points?): rl_old"),
            std::string::npos)
      << again.err;
  EXPECT_EQ(test::read_file(experiment / "summary.csv").find("rl_old"), std::string::npos);
  EXPECT_TRUE(fs::exists(experiment / "rl_old"));
}

TEST(Sweep, AFailedMergeRemovesTheOlderSummary) {
  const fs::path dir = test::temp_dir("stale-summary");
  ASSERT_EQ(irl_run(dir, {}).status, 0);
  const fs::path experiment = dir / "results" / "rl_vs_irl";
  ASSERT_TRUE(fs::exists(experiment / "summary.csv"));
  fs::remove_all(experiment / "irl+learner.alpha=0.3");  // a point lost since
  const auto merged = test::run_irl({"merge", "results/rl_vs_irl"}, dir);
  EXPECT_EQ(merged.status, 1) << merged.out << merged.err;
  EXPECT_FALSE(fs::exists(experiment / "summary.csv"));
  EXPECT_FALSE(fs::exists(experiment / "comparisons.csv"));
  EXPECT_NE(merged.err.find("removed the older "), std::string::npos) << merged.err;
}

TEST(Sweep, ResumeSkipsFinishedPointsAndRefusesChangedOnes) {
  const fs::path cwd = test::temp_dir("resume");
  ASSERT_EQ(irl_run(cwd, {"--points", "0"}).status, 0);
  const auto before = test::read_file(cwd / "results/rl_vs_irl/rl+learner.alpha=0.1/metadata.yaml");
  const auto resumed = irl_run(cwd, {"--resume"});
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("1 of 6 points already finished"), std::string::npos) << resumed.err;
  EXPECT_EQ(before, test::read_file(cwd / "results/rl_vs_irl/rl+learner.alpha=0.1/metadata.yaml"));
  const auto changed = irl_run(cwd, {"--resume", "learner.epsilon=0.2"});
  EXPECT_EQ(changed.status, 2);
  EXPECT_NE(changed.err.find("--resume: point 'rl+learner.alpha=0.1' in results/rl_vs_irl was run "
                             "with another config"),
            std::string::npos)
      << changed.err;
  EXPECT_NE(changed.err.find("learner.epsilon: 0.1 -> 0.2"), std::string::npos) << changed.err;
}

TEST(Sweep, MergeRefusesWhatIsNotThisExperiment) {
  const fs::path cwd = test::temp_dir("merge-bad");
  const auto none = test::run_irl({"merge", "nowhere"}, cwd);
  EXPECT_EQ(none.status, 2);
  EXPECT_NE(none.err.find("nowhere: no such results folder"), std::string::npos) << none.err;
  fs::create_directories(cwd / "plain");
  const auto plain = test::run_irl({"merge", "plain"}, cwd);
  EXPECT_EQ(plain.status, 2);
  EXPECT_NE(plain.err.find("not an irl results folder (no plan.yaml)"), std::string::npos);

  // A point folder of another experiment copied into this one's results.
  ASSERT_EQ(irl_run(cwd, {}).status, 0);
  ASSERT_EQ(test::run_irl({"run", test::source_path("experiments/rl_vs_irl.yaml").string(),
                           "name=other", "run.agents=2", "run.episodes=5", "--quiet"},
                          cwd)
                .status,
            0);
  fs::remove_all(cwd / "results/rl_vs_irl/rl+learner.alpha=0.1");
  fs::copy(cwd / "results/other/rl", cwd / "results/rl_vs_irl/rl+learner.alpha=0.1");
  const auto mixed = test::run_irl({"merge", "results/rl_vs_irl"}, cwd);
  EXPECT_EQ(mixed.status, 2);
  EXPECT_NE(mixed.err.find("point 'rl+learner.alpha=0.1' belongs to experiment 'other', not "
                           "'rl_vs_irl'"),
            std::string::npos)
      << mixed.err;
  // Running another experiment into a folder that holds this one is refused too.
  fs::remove_all(cwd / "results/other");
  fs::copy(cwd / "results/rl_vs_irl", cwd / "results/other", fs::copy_options::recursive);
  const auto into = test::run_irl(
      {"run", test::source_path("experiments/rl_vs_irl.yaml").string(), "name=other", "--quiet"},
      cwd);
  EXPECT_EQ(into.status, 2);
  EXPECT_NE(into.err.find("holds another experiment's results"), std::string::npos) << into.err;
}

TEST(Sweep, MergeRefusesDamagedPointFiles) {
  const fs::path cwd = test::temp_dir("merge-damaged");
  ASSERT_EQ(irl_run(cwd, {}).status, 0);
  const fs::path returns = cwd / "results/rl_vs_irl/irl+learner.alpha=0.3/returns.csv";
  const std::string header =
      test::read_file(returns).substr(0, test::read_file(returns).find('\n') + 1);
  test::write_file(returns, "agent,1,2\n");
  const auto r = test::run_irl({"merge", "results/rl_vs_irl/"}, cwd);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(
      r.err.find("returns.csv:1: expected the header agent,1,...,40 (41 fields), got 3 fields"),
      std::string::npos)
      << r.err;
  test::write_file(returns, header);
  const auto empty = test::run_irl({"merge", "results/rl_vs_irl/"}, cwd);
  EXPECT_EQ(empty.status, 2);
  EXPECT_NE(empty.err.find("returns.csv: no agents (damaged point)"), std::string::npos)
      << empty.err;
}

TEST(Sweep, TheLastDecisionOfATruncatedEpisodeIsNotCounted) {
  const fs::path cwd = test::temp_dir("truncated");
  const auto r = test::run_irl(
      {"run", test::source_path("experiments/rl_vs_irl.yaml").string(), "run.agents=3",
       "run.episodes=5", "run.max_steps=1", "conditions.irl.feedback.probability=1", "--quiet"},
      cwd);
  ASSERT_EQ(r.status, 0) << r.err;
  for (double offered : test::csv_column(cwd / "results/rl_vs_irl/irl/curve.csv", "advice_offered"))
    EXPECT_EQ(offered, 1.0);  // one executed decision per one-step episode
}

TEST(Sweep, PlanListsThePoints) {
  const fs::path cwd = test::temp_dir("plan");
  std::vector<std::string> args{"plan"};
  args.insert(args.end(), kSweep.begin(), kSweep.end() - 1);
  const auto r = test::run_irl(args, cwd);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("     5  "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("irl+learner.alpha=0.5"), std::string::npos);
  EXPECT_TRUE(fs::is_regular_file(cwd / "results/rl_vs_irl/plan.yaml"));
}

}  // namespace
}  // namespace irl

namespace irl {
namespace {

// An axis of keys swept together: its points set every key to the value of the same
// position, are named by the axis and its first key's value, and lists of two lengths
// are refused with where.
TEST(Sweep, KeysSweptTogetherSetEachOthersValueByValue) {
  const fs::path cwd = test::temp_dir("together");
  const std::string exp = test::source_path("experiments/rl_vs_irl.yaml").string();
  const auto r = test::run_irl(
      {"plan", exp, "run.agents=2", "run.episodes=5",
       "sweep={step: {learner.alpha: [0.1, 0.3], learner.gamma: [0.5, 0.9]}}"},
      cwd);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("irl+step=0.3"), std::string::npos) << r.out;
  const std::string plan = test::read_file(cwd / "results/rl_vs_irl/plan.yaml");
  EXPECT_NE(plan.find("id: irl+step=0.3\n    condition: irl\n    config_hash: "), std::string::npos);
  EXPECT_NE(plan.find("    sweep:\n      learner.alpha: 0.3\n      learner.gamma: 0.9\n"),
            std::string::npos)
      << plan;
  EXPECT_EQ(plan.find("learner.alpha: 0.3\n      learner.gamma: 0.5"), std::string::npos) << plan;
  EXPECT_EQ(plan.find("id: irl+step=0.9"), std::string::npos) << "4 points, not 8";
  EXPECT_EQ(plan.find("index: 4"), std::string::npos) << plan;
  const auto bad = test::run_irl(
      {"plan", exp, "sweep={step: {learner.alpha: [0.1, 0.3], learner.gamma: [0.5]}}"}, cwd);
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("sweep.step.learner.gamma: 1 values; the keys swept together need "
                         "lists of one length"),
            std::string::npos)
      << bad.err;
}

}  // namespace
}  // namespace irl
