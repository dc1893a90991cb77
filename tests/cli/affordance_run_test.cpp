// Contextual affordances in the loop, end to end: with the exact model always
// available no failing action is ever executed; with eta = 0 the run equals the run
// without affordances; and bad affordance input is refused with status 2.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <sstream>

#include "irl/hash.h"
#include "test_support.h"

namespace irl {
namespace {

namespace fs = std::filesystem;

const std::string kExperiment = test::source_path("experiments/rl_vs_irl.yaml").string();

test::Run run(const fs::path& root, std::vector<std::string> overrides) {
  std::vector<std::string> args{"run",       kExperiment,   "run.agents=10", "run.episodes=100",
                                "--results", root.string(), "--quiet"};
  args.insert(args.end(), overrides.begin(), overrides.end());
  return test::run_irl(args);
}

using test::csv_column;

TEST(AffordanceRun, ExactModelAlwaysAvailableNeverExecutesAFailingAction) {
  const fs::path root = test::temp_dir("no-failures");
  const auto r = run(root, {"affordance.plugin=affordance_oracle", "affordance.eta=1"});
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* point : {"rl", "irl"}) {
    const fs::path curve = root / "rl_vs_irl" / point / "curve.csv";
    const auto failures = csv_column(curve, "failure");
    ASSERT_EQ(failures.size(), 100u);
    for (double f : failures) EXPECT_EQ(f, 0.0) << point;
    double bypasses = 0;
    for (double b : csv_column(curve, "bypasses")) bypasses += b;
    EXPECT_GT(bypasses, 0) << point;
  }
}

TEST(AffordanceRun, EtaZeroEqualsTheRunWithoutAffordances) {
  const fs::path root = test::temp_dir("eta-zero");
  ASSERT_EQ(run(root / "none", {}).status, 0);
  ASSERT_EQ(run(root / "zero", {"affordance.plugin=affordance_oracle", "affordance.eta=0"}).status,
            0);
  ASSERT_EQ(
      run(root / "half", {"affordance.plugin=affordance_oracle", "affordance.eta=0.5"}).status, 0);
  for (const char* point : {"rl", "irl"})
    for (const char* file : {"curve.csv", "returns.csv"}) {
      const auto none = test::read_file(root / "none" / "rl_vs_irl" / point / file);
      EXPECT_EQ(none, test::read_file(root / "zero" / "rl_vs_irl" / point / file)) << point << file;
      EXPECT_NE(none, test::read_file(root / "half" / "rl_vs_irl" / point / file)) << point << file;
    }
}

/// A network file as save_network writes it, with the given shape.
std::string network_text(int inputs, int hidden, int outputs) {
  std::string text = fmt::format(
      "irl-affordance-mlp 1\ninputs {}\nhidden {}\noutputs {}\noutput linear\ntraining_hash x\n"
      "final_mse 0\nw1",
      inputs, hidden, outputs);
  for (int i = 0; i < hidden * (inputs + 1); ++i) text += " 0.1";
  text += "\nw2";
  for (int i = 0; i < outputs * (hidden + 1); ++i) text += " 0.2";
  text += "\n";
  return text + fmt::format("checksum {:016x}\n", fnv1a(text));
}

TEST(AffordanceRun, SavedNetworksAreCheckedAgainstTheEnvironment) {
  const fs::path dir = test::temp_dir("load");
  test::write_file(dir / "fits.net", network_text(20, 3, 13));
  test::write_file(dir / "wrong_shape.net", network_text(19, 3, 13));
  std::string damaged = network_text(20, 3, 13);
  damaged[damaged.find("w2 ") + 4] = '7';
  test::write_file(dir / "damaged.net", damaged);

  const auto fits = run(dir / "r1", {"affordance.plugin=affordance_mlp",
                                     "affordance.load=" + (dir / "fits.net").string()});
  EXPECT_EQ(fits.status, 0) << fits.err;

  const auto wrong = run(dir / "r2", {"affordance.plugin=affordance_mlp",
                                      "affordance.load=" + (dir / "wrong_shape.net").string()});
  EXPECT_EQ(wrong.status, 2);
  EXPECT_NE(wrong.err.find("wrong_shape.net: the network has 19 inputs and 13 outputs; this "
                           "environment needs 20 inputs (13 state components + 7 actions)"),
            std::string::npos)
      << wrong.err;
  EXPECT_FALSE(fs::exists(dir / "r2"));

  const auto bad = run(dir / "r3", {"affordance.plugin=affordance_mlp",
                                    "affordance.load=" + (dir / "damaged.net").string()});
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("damaged.net: checksum mismatch"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir / "r3"));

  const auto missing = run(dir / "r4", {"affordance.plugin=affordance_mlp",
                                        "affordance.load=" + (dir / "nothing.net").string()});
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("nothing.net: cannot read"), std::string::npos) << missing.err;
}

TEST(AffordanceCommand, EvaluatesTheOracleAsExact) {
  const auto r =
      test::run_irl({"affordance", "eval", kExperiment, "affordance.plugin=affordance_oracle"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("all pairs: 371 pairs, 371 exactly right (100.00%)"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("prediction: "), std::string::npos);
}

TEST(AffordanceCommand, TrainsWithAHoldout) {
  const fs::path cwd = test::temp_dir("holdout");
  const auto r = test::run_irl(
      {"affordance", "train", kExperiment, "affordance.plugin=affordance_mlp",
       "affordance.hidden=6", "affordance.epochs=5", "--holdout", "0.25", "--every", "1"},
      cwd);
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* expected :
       {"     5  ", "trained pairs: 278 pairs", "held-out pairs: 93 pairs", "predicted fails"})
    EXPECT_NE(r.out.find(expected), std::string::npos) << expected << "\n" << r.out;
  EXPECT_TRUE(fs::exists(cwd / "cache" / "affordance_mlp"));
}

TEST(AffordanceCommand, ABadHoldoutIsOneMessageNotOnePerPoint) {
  // affordances.yaml has several points, each of which gets the bad value.
  const auto r = test::run_irl({"affordance", "eval",
                                test::source_path("experiments/affordances.yaml").string(),
                                "--holdout", "1.5"});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err,
            "irl: error: command line: affordance.holdout: expected real in [0, 1), got "
            "'1.5'\n");
  EXPECT_EQ(r.out, "");
}

TEST(AffordanceCommand, NeedsAPointWithAnAffordanceModel) {
  const auto r = test::run_irl({"affordance", "eval", kExperiment});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("no point uses an affordance model"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace irl
