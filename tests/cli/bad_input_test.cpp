// Bad input, as a user would make it: each case exits with status 2, names the
// file, line, column and key with what was expected, and writes no results.
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <functional>
#include <optional>
#include <set>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "irl/hash.h"
#include "irl/plugin.h"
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
  std::string experiment;                                  ///< written to e.yaml; empty: no file
  std::vector<std::string> extra_args;                     ///< after the file
  std::vector<std::string> expected;                       ///< substrings of stderr
  std::function<void(const fs::path&)> prepare = nullptr;  ///< run in the case's folder first
};

/// Makes `plugins/` in the case's folder with `dir_mode`, holding a copy of a faulty
/// plugin with `file_mode` if given (were it loaded, the message would say "not an irl
/// plugin": the refusal comes before any code is loaded).
std::function<void(const fs::path&)> plugin_dir(fs::perms dir_mode,
                                                std::optional<fs::perms> file_mode = {}) {
  return [=](const fs::path& cwd) {
    const fs::path dir = cwd / "plugins";
    fs::create_directories(dir);
    if (file_mode) {
      const fs::path file = dir / "irl_fault_no_symbol.so";
      fs::copy_file(fs::path(IRL_FAULTY_PLUGIN_DIR) / "no_symbol" / "irl_fault_no_symbol.so", file);
      fs::permissions(file, *file_mode, fs::perm_options::replace);
    }
    fs::permissions(dir, dir_mode, fs::perm_options::replace);
  };
}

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
       {"e.yaml:2:19: learner.plugin: no learner named 'sarsaa'; known: " + test::known(Kind::learner) +
        " (did you mean 'sarsa'?); searched: "}},
      {"unknown_environment",
       "environment: {plugin: cleaning}\nlearner: {plugin: sarsa}\n",
       {},
       {"e.yaml:1:23: environment.plugin: no environment named 'cleaning'"}},
      {"missing_environment",
       "learner: {plugin: sarsa}\n",
       {},
       {"environment: missing; add 'environment: {plugin: NAME}' (known: " +
        test::known(Kind::environment) + ")"}},

      {"missing_include",
       good + "include: [configs/nothing_here.yaml]\n",
       {},
       {"e.yaml:5:11: include: include file 'configs/nothing_here.yaml' not found; tried:"}},
      // An error inside an included file names that file's line and column, also two
      // includes deep (sub/part.yaml includes inner.yaml, found beside it).
      {"error_in_include",
       good + "include: [part.yaml]\n",
       {},
       {"part.yaml:3:16: trainer.consistency: expected real in [0, 1], got '1.5'"},
       [](const fs::path& cwd) {
         test::write_file(cwd / "part.yaml", "trainer:\n  plugin: oracle\n  consistency: 1.5\n");
       }},
      {"unknown_key_in_nested_include",
       good + "include: [sub/part.yaml]\n",
       {},
       {"sub/inner.yaml:2:3: feedback.probabilty: unknown key; did you mean 'probability'?"},
       [](const fs::path& cwd) {
         test::write_file(cwd / "sub" / "part.yaml", "include: inner.yaml\nseed: 3\n");
         test::write_file(cwd / "sub" / "inner.yaml", "feedback:\n  probabilty: 0.3\n");
       }},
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
       {"--threads", "-1"},
       {"--threads: expected a thread count (0: all cores) in [0, 1024], got '-1'"}},
      {"sweep_overrides_a_condition",
       good +
           "conditions: {a: {learner: {alpha: 0.2}}, b: {}}\nsweep: {learner.alpha: [0.1, 0.3]}\n",
       {},
       {"sweep.learner.alpha: condition 'a' sets learner.alpha too (", "e.yaml:5:"}},
      {"override_with_a_space",
       good,
       {"run.agents", "10"},
       {"unexpected argument 'run.agents' after the experiment file; an override is one "
        "argument, run.agents=10"}},
      {"missing_file", "", {}, {"nothing.yaml: no such experiment file"}},
      // Plugins load when an experiment names them (irl_<name>.so).
      {"no_plugin_file",
       good,
       {"--plugin-path", faulty + "/no_symbol", "learner.plugin=fault_no_symbol"},
       {"irl_fault_no_symbol.so: not an irl plugin"}},
      {"wrong_api_plugin",
       good,
       {"--plugin-path", faulty + "/wrong_api", "learner.plugin=fault_wrong_api"},
       {fmt::format("irl_fault_wrong_api.so: built for API {}, host speaks API {}", kApiVersion + 1,
                    kApiVersion)}},
      {"wrong_layout_plugin",
       good,
       {"--plugin-path", faulty + "/wrong_layout", "learner.plugin=fault_wrong_layout"},
       {"irl_fault_wrong_layout.so: built against another plugin ABI: Descriptor of ",
        "libirl_core.so has "}},
      {"misnamed_plugin",
       good,
       {"--plugin-path", faulty + "/duplicate", "learner.plugin=fault_duplicate_a"},
       {"irl_fault_duplicate_a.so: declares the learner 'sarsa', but a plugin's file is named "
        "irl_<its name>.so"}},
      {"duplicate_plugin",
       good,
       {"--plugin-path", "plugins"},
       {"two plugins named 'sarsa': ", "/plugins/irl_sarsa.so and "},
       [](const fs::path& cwd) {
         fs::create_directories(cwd / "plugins");
         fs::copy_file(fs::path(IRL_BUILD_PLUGIN_DIR) / "irl_sarsa.so",
                       cwd / "plugins" / "irl_sarsa.so");
       }},

      // The plugin trust boundary: plugins are code that runs as the user, so nobody else
      // may write where they load from, an experiment names plugins and never points at
      // their files, and no point folder lands outside the results root.
      {"plugin_dir_world_writable",
       good,
       {"--plugin-path", "plugins"},
       {"/plugins: plugin directory is writable by all users (mode 0777)",
        "refused. Fix: chmod go-w "},
       plugin_dir(fs::perms::all)},
      {"plugin_dir_group_writable",
       good,
       {"--plugin-path", "plugins"},
       {"/plugins: plugin directory is writable by its group (mode 0775)"},
       plugin_dir(fs::perms::all & ~fs::perms::others_write)},
      {"plugin_file_world_writable",
       good,
       {"--plugin-path", "plugins"},
       {"/plugins/irl_fault_no_symbol.so: plugin file is writable by all users (mode 0666)"},
       plugin_dir(fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                      fs::perms::others_read | fs::perms::others_exec,
                  fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read |
                      fs::perms::group_write | fs::perms::others_read | fs::perms::others_write)},
      {"plugin_named_by_path",
       good + "trainer: {plugin: ../plugins/irl_oracle}\n",
       {},
       {"e.yaml:5:19: trainer.plugin: no trainer named '../plugins/irl_oracle'; known: " +
            test::known(Kind::trainer),
        "a plugin is given by its name, not by a file: plugins load only from the search path"}},
      {"plugin_named_by_file",
       good,
       {"learner.plugin=/tmp/irl_sarsa.so"},
       {"command line: learner.plugin: no learner named '/tmp/irl_sarsa.so'; known: " +
            test::known(Kind::learner),
        "plugins load only from the search path"}},
      {"condition_escapes_results",
       good + "conditions: {\"../x\": {}}\n",
       {},
       {"e.yaml:5:14: conditions.../x: a condition name uses letters, digits, '_' and '-'"}},
      {"condition_with_slash",
       good + "conditions: {a/b: {}}\n",
       {},
       {"e.yaml:5:14: conditions.a/b: a condition name uses letters, digits, '_' and '-'"}},
      {"sweep_key_escapes_results",
       good + "sweep: {\"learner/../../x\": [1]}\n",
       {},
       {"e.yaml:5:9: learner/: unknown key"}},
  };
}

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class BadInput : public ::testing::TestWithParam<Case> {};

TEST_P(BadInput, ExitsWithStatus2AndAClearMessageAndWritesNothing) {
  const Case& c = GetParam();
  const fs::path cwd = test::temp_dir(c.name);
  if (c.prepare) c.prepare(cwd);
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

TEST(BadInput, ResultsNamingAFileIsRefusedBeforeAnythingRuns) {
  const fs::path cwd = test::temp_dir("results-file");
  test::write_file(cwd / "e.yaml", kGood);
  test::write_file(cwd / "notes.txt", "a file of the user's\n");
  for (const auto& [results, message] : std::vector<std::pair<std::string, std::string>>{
           {"notes.txt", "--results notes.txt: notes.txt is a file, not a folder"},
           {"notes.txt/out",
            "--results notes.txt/out: notes.txt is a file, not a folder (a folder above it)"}}) {
    for (const char* command : {"run", "plan", "slurm"}) {
      const auto run = test::run_irl({command, "e.yaml", "--results", results}, cwd);
      EXPECT_EQ(run.status, 2) << command << " " << results << "\n" << run.err;
      EXPECT_NE(run.err.find(message), std::string::npos) << command << "\n" << run.err;
    }
  }
  EXPECT_EQ(test::read_file(cwd / "notes.txt"), "a file of the user's\n");
}

TEST(BadInput, UnknownCommandSuggests) {
  const auto run = test::run_irl({"rnu"});
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("unknown command 'rnu' (did you mean 'run'?)"), std::string::npos)
      << run.err;
}

// Only root can give a folder away; as anyone else the case cannot be made.
TEST(TrustBoundary, APluginDirectoryOwnedByAnotherUserIsRefused) {
  if (::geteuid() != 0) GTEST_SKIP() << "needs root to chown a folder to another user";
  const fs::path cwd = test::temp_dir("foreign-plugins");
  test::write_file(cwd / "e.yaml", kGood);
  fs::create_directories(cwd / "plugins");
  ASSERT_EQ(::chown((cwd / "plugins").c_str(), 65534, 65534), 0);
  const auto run =
      test::run_irl({"run", "e.yaml", "--plugin-path", "plugins", "--results", "out"}, cwd);
  EXPECT_EQ(run.status, 2) << run.err;
  EXPECT_NE(run.err.find("/plugins: plugin directory is owned by user id 65534, not by you (0) or "
                         "root (mode 0755): refused"),
            std::string::npos)
      << run.err;
  EXPECT_FALSE(fs::exists(cwd / "out"));
}

// An empty entry of the search path ("::", a trailing ':') is nothing, not the current
// directory; "." written out is the user's choice and is searched.
TEST(TrustBoundary, EmptySearchPathEntriesAreNotTheCurrentDirectory) {
  const fs::path cwd = test::temp_dir("empty-entries");
  test::write_file(cwd / "e.yaml", kGood);
  test::write_file(cwd / "irl_planted.so", "not a library: loading it is an error\n");
  for (const char* path : {":", "::", "/nonexistent::"}) {
    const auto run = test::run_irl({"validate", "e.yaml", "--plugin-path", path}, cwd);
    EXPECT_EQ(run.status, 0) << path << "\n" << run.err;
  }
  const auto dot = test::run_irl({"plugins", "--plugin-path", "."}, cwd);
  EXPECT_EQ(dot.status, 2);
  EXPECT_NE(dot.err.find("irl_planted.so: cannot load as a plugin library"), std::string::npos)
      << dot.err;
}

// A sweep value becomes part of a folder name: its '/' are replaced, so no value leads
// out of results/<experiment>/.
TEST(TrustBoundary, SweepValuesStayInsideTheResultsRoot) {
  const fs::path cwd = test::temp_dir("sweep-escape");
  test::write_file(cwd / "e.yaml",
                   std::string(kGood) + "sweep: {description: [../../x, /abs, .., a/../../b]}\n");
  const auto run = test::run_irl({"run", "e.yaml", "--results", "out", "--quiet"}, cwd);
  ASSERT_EQ(run.status, 0) << run.err;
  std::set<std::string> top, points;
  for (const auto& f : fs::directory_iterator(cwd)) top.insert(f.path().filename().string());
  for (const auto& f : fs::directory_iterator(cwd / "out" / "bad"))
    if (f.is_directory()) points.insert(f.path().filename().string());
  EXPECT_EQ(top, (std::set<std::string>{"e.yaml", "out"}));
  EXPECT_EQ(points, (std::set<std::string>{"description=.._.._x", "description=_abs",
                                           "description=..", "description=a_.._.._b"}));
  EXPECT_FALSE(fs::exists("/abs"));
}

// irl recognizer eval finds a bank as irl run does (the current folder, beside the
// config, the source tree) and, when there is none, says where it looked and how to
// make it.
TEST(BadInput, AMissingEvalBankSaysWhereItLookedAndHowToMakeIt) {
  const fs::path cwd = test::temp_dir("eval-missing-bank");
  test::write_file(cwd / "cfg" / "eval.yaml",
                   "environment: {plugin: cleaning_table}\n"
                   "recognizer: {plugin: gesture_gwr}\nbank: banks/nowhere/manifest_depth.csv\n");
  const auto run = test::run_irl({"recognizer", "eval", "cfg/eval.yaml", "--out", "out"}, cwd);
  EXPECT_EQ(run.status, 2) << run.err;
  for (const std::string& part : std::vector<std::string>{
           "cfg/eval.yaml:3:7: bank: no bank manifest at 'banks/nowhere/manifest_depth.csv' (looked "
        "at banks/nowhere/manifest_depth.csv, cfg/banks/nowhere/manifest_depth.csv, ",
        test::source_path("banks/nowhere/manifest_depth.csv").string(),
        "make it with tools/make_gesture_bank --depth"})
    EXPECT_NE(run.err.find(part), std::string::npos) << part << "\n" << run.err;
  EXPECT_FALSE(fs::exists(cwd / "out"));
}

/// The line of `out` that starts with `prefix`.
std::string line_with(const std::string& out, const std::string& prefix) {
  const auto at = out.find(prefix);
  return at == std::string::npos ? "" : out.substr(at, out.find('\n', at) - at);
}

/// A small gesture bank (`subjects`: make_gesture_bank's subject flags) and eval.yaml,
/// gesture_gwr on it without saved networks, in `cwd`.
bool gesture_eval_in(const fs::path& cwd, const std::string& subjects) {
  const fs::path tool = fs::path(IRL_EXE).parent_path() / "irl_make_gesture_bank";
  const std::string make = tool.string() + " --out " + (cwd / "bank").string() + " " + subjects +
                           " --takes 1 > /dev/null 2>&1";
  if (std::system(make.c_str()) != 0) return false;
  test::write_file(cwd / "eval.yaml",
                   "environment: {plugin: cleaning_table}\n"
                   "recognizer: {plugin: gesture_gwr, model_dir: ''}\nbank: bank/manifest.csv\n");
  return true;
}

// The recognisers' progress in a log (stderr not a terminal) is whole lines, as `irl
// run`'s is: no carriage returns, and the last line counts every recording.
TEST(RecognizerProgress, InALogIsWholeLinesWithoutCarriageReturns) {
  const fs::path cwd = test::temp_dir("recognizer-progress");
  ASSERT_TRUE(gesture_eval_in(cwd, "--subjects 2 --train-subjects 1"));
  const auto r =
      test::run_irl({"recognizer", "eval", "eval.yaml", "--out", "out", "--cache", ""}, cwd);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos) << r.err;
  EXPECT_TRUE(r.err.ends_with("[irl] gesture_gwr: 7/7 recordings recognised\n")) << r.err;
}

// A damaged prediction cache is not an error: it is reported, none of it is used, and
// it is rebuilt to what an undamaged run computes.
TEST(DamagedCache, APredictionCacheIsRebuiltNotUsed) {
  const fs::path cwd = test::temp_dir("damaged-prediction-cache");
  ASSERT_TRUE(gesture_eval_in(cwd, "--subjects 3 --train-subjects 2"));
  const std::vector<std::string> eval{"recognizer", "eval", "eval.yaml", "--quiet", "--out", "out"};
  const auto first = test::run_irl(eval, cwd);
  ASSERT_EQ(first.status, 0) << first.err;
  const std::string computed = line_with(first.out, "gesture_gwr on ");
  ASSERT_NE(computed.find(" recognised now, 0 from the cache"), std::string::npos) << first.out;
  const std::string n = computed.substr(
      computed.find("split): ") + 8, computed.find(" recognised") - computed.find("split): ") - 8);
  const fs::path cache = fs::directory_iterator(cwd / "cache" / "predictions")->path();
  const std::string good = test::read_file(cache);
  const std::string predictions = test::read_file(cwd / "out" / "predictions.csv");
  ASSERT_EQ(good.rfind("# irl prediction cache v2 checksum ", 0), 0u) << good;

  const std::string body = good.substr(good.find('\n') + 1);
  const auto label = body.find('\t') + 1;  // the first line's label
  std::string flipped = good;
  flipped[good.find('\n') + 1 + label] = body[label] == '3' ? '4' : '3';
  std::string malformed = body;  // with a checksum that matches it
  malformed.replace(label, 1, "x");
  malformed =
      fmt::format("# irl prediction cache v2 checksum {:016x}\n", fnv1a(malformed)) + malformed;
  const std::vector<std::pair<std::string, std::string>> damages{
      {flipped, "checksum mismatch"},
      {malformed, "line 2: "},
      {body, "no '# irl prediction cache v2' header"},  // a cache from before the checksum
      {good.substr(0, good.size() / 2), "checksum mismatch"}};
  for (const auto& [text, why] : damages) {
    test::write_file(cache, text);
    const auto rerun = test::run_irl(eval, cwd);
    ASSERT_EQ(rerun.status, 0) << rerun.err;
    EXPECT_NE(rerun.err.find(cache.filename().string() + ": damaged prediction cache"),
              std::string::npos)
        << rerun.err;
    EXPECT_NE(rerun.err.find(why), std::string::npos) << why << "\n" << rerun.err;
    EXPECT_NE(rerun.out.find(n + " recognised now, 0 from the cache"), std::string::npos)
        << rerun.out;
    EXPECT_EQ(test::read_file(cwd / "out" / "predictions.csv"), predictions) << why;
    EXPECT_EQ(test::read_file(cache), good) << why;
  }
  const auto again = test::run_irl(eval, cwd);  // valid again: used, no warning
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_NE(again.out.find("0 recognised now, " + n + " from the cache"), std::string::npos)
      << again.out;
  EXPECT_EQ(again.err.find("damaged"), std::string::npos) << again.err;
}

// A damaged saved affordance network in the cache is retrained and replaced (a
// warning, not an error); the run equals one with an undamaged cache.
TEST(DamagedCache, AnAffordanceNetworkIsRetrainedNotUsed) {
  const fs::path cwd = test::temp_dir("damaged-network-cache");
  test::write_file(cwd / "e.yaml", std::string(kGood) +
                                       "affordance: {plugin: affordance_mlp, hidden: 4, epochs: 3, "
                                       "cache_dir: cache, eta: 1.0}\n");
  const auto first = test::run_irl({"run", "e.yaml", "--results", "first", "--quiet"}, cwd);
  ASSERT_EQ(first.status, 0) << first.err;
  ASSERT_NE(first.err.find("affordance_mlp: trained 3 epochs"), std::string::npos) << first.err;
  const fs::path net = fs::directory_iterator(cwd / "cache")->path();
  const std::string good = test::read_file(net);
  std::string damaged = good;
  const auto w2 = damaged.find("w2 ") + 3;
  damaged[w2] = damaged[w2] == '1' ? '2' : '1';
  test::write_file(net, damaged);
  const auto second = test::run_irl({"run", "e.yaml", "--results", "second", "--quiet"}, cwd);
  ASSERT_EQ(second.status, 0) << second.err;
  EXPECT_NE(second.err.find("affordance_mlp: unusable cache (cache/" + net.filename().string() +
                            ": checksum mismatch"),
            std::string::npos)
      << second.err;
  EXPECT_NE(second.err.find("retraining"), std::string::npos) << second.err;
  EXPECT_EQ(test::read_file(net), good);
  EXPECT_EQ(test::read_file(cwd / "second" / "bad" / "default" / "returns.csv"),
            test::read_file(cwd / "first" / "bad" / "default" / "returns.csv"));
  const auto third = test::run_irl({"run", "e.yaml", "--results", "third", "--quiet"}, cwd);
  ASSERT_EQ(third.status, 0) << third.err;
  EXPECT_EQ(third.err.find("affordance_mlp: "), std::string::npos) << third.err;  // reused
}

}  // namespace
}  // namespace irl
