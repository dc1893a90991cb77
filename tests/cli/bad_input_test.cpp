// Bad input, as a user would make it: each case exits with status 2, names the
// file, line, column and key with what was expected, and writes no results.
#include <gtest/gtest.h>

#include "test_support.h"

namespace irl {
namespace {

namespace fs = std::filesystem;

const char* kGood = R"(name: bad
environment: {plugin: cleaning_table}
learner: {plugin: sarsa, alpha: 0.3}
run: {agents: 2, episodes: 3}
)";

struct Case {
  const char* name;
  std::string experiment;               ///< written to e.yaml; empty: no file
  std::vector<std::string> extra_args;  ///< after the file
  std::vector<std::string> expected;    ///< substrings of stderr
};

std::vector<Case> cases() {
  const std::string good = kGood;
  const std::string faulty = IRL_FAULTY_PLUGIN_DIR;
  return {
      {"unknown_key",
       good + "feedback: {probabilty: 0.3}\n",
       {},
       {"e.yaml:5:12: feedback.probabilty: unknown key; did you mean 'probability'?"}},
      {"wrong_type",
       good + "seed: forty\n",
       {},
       {"e.yaml:5:7: seed: expected integer >= 0, got 'forty'"}},
      {"wrong_type_mapping",
       good + "feedback: {theta_min: [0.1]}\n",
       {},
       {"e.yaml:5:23: feedback.theta_min: expected real in [0, 1], got a list"}},
      {"alpha_zero",
       "environment: {plugin: cleaning_table}\nlearner: {plugin: sarsa, alpha: 0}\n",
       {},
       {"e.yaml:2:33: learner.alpha: expected real in (0, 1], got '0'"}},
      {"alpha_above_one",
       good,
       {"learner.alpha=1.01"},
       {"command line: learner.alpha: expected real in (0, 1], got '1.01'"}},
      {"probability_above_one",
       good + "feedback: {probability: 1.5}\n",
       {},
       {"e.yaml:5:25: feedback.probability: expected real in [0, 1], got '1.5'"}},
      {"consistency_negative",
       good + "trainer: {plugin: oracle, consistency: -0.1}\n",
       {},
       {"e.yaml:5:40: trainer.consistency: expected real in [0, 1], got '-0.1'"}},
      {"no_agents",
       "environment: {plugin: cleaning_table}\nlearner: {plugin: sarsa}\n"
       "run: {agents: 0}\n",
       {},
       {"e.yaml:3:15: run.agents: expected integer in [1, 1000000], got '0'"}},
      {"unknown_plugin",
       "environment: {plugin: cleaning_table}\nlearner: {plugin: sarsaa}\n",
       {},
       {"e.yaml:2:19: learner.plugin: no learner named 'sarsaa'; known: q_learning, sarsa (did you "
        "mean 'sarsa'?); searched: "}},
      {"unknown_environment",
       "environment: {plugin: cleaning}\nlearner: {plugin: sarsa}\n",
       {},
       {"e.yaml:1:23: environment.plugin: no environment named 'cleaning'"}},
      {"missing_environment",
       "learner: {plugin: sarsa}\n",
       {},
       {"environment: missing; add 'environment: {plugin: NAME}' (known: cleaning_table, "
        "cliff_walking, windy_gridworld)"}},

      {"missing_include",
       good + "include: [configs/nothing_here.yaml]\n",
       {},
       {"e.yaml:5:11: include: include file 'configs/nothing_here.yaml' not found; tried:"}},
      {"malformed_yaml",
       good + "sweep: {learner.alpha: [0.1, 0.2}\n",
       {},
       {"e.yaml:", "malformed YAML"}},
      {"tab_indentation", "learner:\n\tplugin: sarsa\n", {}, {"e.yaml:", "malformed YAML"}},
      {"sweep_missing_key",
       good + "sweep:\n  learner.alpah: [0.1, 0.2]\n",
       {},
       {"e.yaml:6:3: learner.alpah: unknown key; did you mean 'alpha'?"}},
      {"sweep_not_a_list",
       good + "sweep:\n  learner.alpha: 0.1\n",
       {},
       {"e.yaml:6:18: sweep.learner.alpha: expected a non-empty list of values"}},
      {"bad_condition",
       good + "conditions: {rl: 3}\n",
       {},
       {"e.yaml:5:18: conditions.rl: expected a mapping of keys to values"}},
      {"unknown_top_level",
       good + "learnr: {alpha: 0.1}\n",
       {},
       {"e.yaml:5:1: learnr: unknown key; did you mean 'learner'?"}},
      {"eta_above_one",
       good + "affordance: {plugin: affordance_oracle, eta: 1.5}\n",
       {},
       {"e.yaml:5:46: affordance.eta: expected real in [0, 1], got '1.5'"}},
      {"eta_negative",
       good,
       {"affordance.eta=-0.1"},
       {"command line: affordance.eta: expected real in [0, 1], got '-0.1'"}},
      {"unknown_affordance",
       good + "affordance: {plugin: affordance_mpl}\n",
       {},
       {"affordance.plugin: no affordance named 'affordance_mpl'", "did you mean 'affordance_mlp'?",
        "'none' switches it off"}},
      {"mlp_bad_hidden",
       good + "affordance: {plugin: affordance_mlp, hidden: 0}\n",
       {},
       {"affordance.hidden: expected integer in [1, 1024], got '0'"}},
      {"shard_out_of_range",
       good,
       {"--shard", "2/2"},
       {"--shard 2/2: the shard index must be below 2 (shards are numbered from 0)"}},
      {"shard_malformed", good, {"--shard", "half"}, {"--shard: expected I/N with 0 <= I < N"}},
      {"unknown_point",
       good,
       {"--points", "defualt"},
       {"--points: no point 'defualt' in experiment 'bad' (did you mean 'default'?)"}},
      {"point_index_out_of_range",
       good,
       {"--points", "0-3"},
       {"--points: '0-3' is out of range: the experiment has 1 points, indices 0 to 0"}},
      {"name_escapes_results",
       "name: ../../elsewhere\nenvironment: {plugin: cleaning_table}\n"
       "learner: {plugin: sarsa}\n",
       {},
       {"e.yaml:1:7: name: '../../elsewhere' cannot name a results folder"}},
      {"huge_run",
       good,
       {"run.agents=99999999999"},
       {"run.agents: expected integer in [1, 1000000], got '99999999999'"}},
      {"points_empty", good, {"--points", ",,"}, {"--points: no point named"}},
      {"two_documents", good + "---\nseed: 2\n", {}, {"e.yaml:6:1: more than one YAML document"}},
      {"name_per_condition",
       good + "conditions: {a: {name: first}, b: {name: second}}\n",
       {},
       {"every point must have the experiment's name"}},
      {"sweep_include",
       good + "sweep: {include: [a.yaml, b.yaml]}\n",
       {},
       {"sweep.include: 'include' cannot be swept"}},
      {"override_include",
       good,
       {"include=other.yaml"},
       {"include: includes cannot be overridden"}},
      {"override_without_value_key", good, {"=3"}, {"irl: error:"}},

      {"unknown_option", good, {"--treads", "2"}, {"unknown option --treads"}},
      {"bad_threads_flag",
       good,
       {"--threads", "0"},
       {"--threads: expected an integer in [1, 1024], got '0'"}},
      {"missing_file", "", {}, {"nothing.yaml: no such experiment file"}},
      {"no_plugin_file",
       good,
       {"--plugin-path", faulty + "/no_symbol"},
       {"irl_fault_no_symbol.so: not an irl plugin"}},
      {"wrong_api_plugin",
       good,
       {"--plugin-path", faulty + "/wrong_api"},
       {"irl_fault_wrong_api.so: built for API 3, host speaks API 2"}},
      {"duplicate_plugin",
       good,
       {"--plugin-path", faulty + "/duplicate"},
       {"two learner plugins named 'sarsa'"}},
  };
}

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class BadInput : public ::testing::TestWithParam<Case> {};

TEST_P(BadInput, ExitsWithStatus2AndAClearMessageAndWritesNothing) {
  const Case& c = GetParam();
  const fs::path cwd = test::temp_dir(c.name);
  std::vector<std::string> args{"run"};
  if (c.experiment.empty()) {
    args.push_back("nothing.yaml");
  } else {
    test::write_file(cwd / "e.yaml", c.experiment);
    args.push_back("e.yaml");
  }
  args.insert(args.end(), c.extra_args.begin(), c.extra_args.end());
  args.insert(args.end(), {"--results", "out"});
  const auto run = test::run_irl(args, cwd);
  EXPECT_EQ(run.status, 2) << run.err;
  for (const auto& e : c.expected)
    EXPECT_NE(run.err.find(e), std::string::npos) << e << "\n" << run.err;
  EXPECT_FALSE(fs::exists(cwd / "out")) << "a results folder was created";
  EXPECT_FALSE(fs::exists(cwd / "results"));
}

INSTANTIATE_TEST_SUITE_P(Catalogue, BadInput, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& param) {
                           return std::string(param.param.name);
                         });

TEST(BadInput, ValidateReportsTheSameProblems) {
  const fs::path cwd = test::temp_dir("validate-bad");
  test::write_file(cwd / "e.yaml", std::string(kGood) + "run: {episodes: 0}\n");
  const auto run = test::run_irl({"validate", "e.yaml"}, cwd);
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("e.yaml:"), std::string::npos) << run.err;
}

TEST(BadInput, UnknownCommandSuggests) {
  const auto run = test::run_irl({"rnu"});
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("unknown command 'rnu' (did you mean 'run'?)"), std::string::npos)
      << run.err;
}

}  // namespace
}  // namespace irl
