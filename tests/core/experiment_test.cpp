// Experiments: includes, overrides, the expansion of conditions and sweep axes into
// points, and validation of every key against the parameter specifications.
#include <fstream>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "config/experiment.h"
#include "feedback/recording_bank.h"
#include "test_support.h"

namespace irl {
namespace {

namespace fs = std::filesystem;

const char* kBase = R"(name: t
environment: {plugin: cleaning_table}
learner: {plugin: sarsa}
run: {agents: 2, episodes: 3}
)";

Experiment load(const std::string& text, const std::vector<std::string>& overrides = {},
                const fs::path& dir = test::temp_dir("exp")) {
  test::write_file(dir / "e.yaml", text);
  return load_experiment(dir / "e.yaml", overrides, test::built_plugins());
}

std::string problems_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    load(text, overrides);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Experiment, DefaultsAreFilledIn) {
  const Experiment e = load(kBase);
  ASSERT_EQ(e.points.size(), 1u);
  const Point& p = e.points[0];
  EXPECT_EQ(p.id, "default");
  EXPECT_EQ(p.run.max_steps, 100);
  EXPECT_DOUBLE_EQ(p.feedback.probability, 0.3);
  EXPECT_DOUBLE_EQ(p.learner.params.get_real("alpha"), 0.3);
  EXPECT_EQ(p.trainer.descriptor().name, "oracle");
  EXPECT_EQ(p.resolved.find("learner")->find("epsilon")->text(), "0.1");
  EXPECT_EQ(p.resolved.find("environment")->find("initial_goblet")->text(), "left");
}

TEST(Experiment, ConditionsTimesSweepAxesInOrder) {
  const Experiment e = load(std::string(kBase) + R"(
conditions:
  rl: {feedback.probability: 0}
  irl: {feedback: {probability: 0.3}}
sweep:
  feedback.theta_min: [0, 0.5]
  learner.alpha: [0.1, 0.2]
)");
  std::vector<std::string> ids;
  for (const auto& p : e.points) ids.push_back(p.id);
  EXPECT_EQ(ids, (std::vector<std::string>{"rl+feedback.theta_min=0+learner.alpha=0.1",
                                           "irl+feedback.theta_min=0+learner.alpha=0.1",
                                           "rl+feedback.theta_min=0+learner.alpha=0.2",
                                           "irl+feedback.theta_min=0+learner.alpha=0.2",
                                           "rl+feedback.theta_min=0.5+learner.alpha=0.1",
                                           "irl+feedback.theta_min=0.5+learner.alpha=0.1",
                                           "rl+feedback.theta_min=0.5+learner.alpha=0.2",
                                           "irl+feedback.theta_min=0.5+learner.alpha=0.2"}));
  EXPECT_DOUBLE_EQ(e.points[0].feedback.probability, 0.0);
  EXPECT_DOUBLE_EQ(e.points[1].feedback.probability, 0.3);
  EXPECT_DOUBLE_EQ(e.points[7].feedback.theta_min, 0.5);
  EXPECT_DOUBLE_EQ(e.points[7].learner.params.get_real("alpha"), 0.2);
  EXPECT_NE(e.points[0].config_hash, e.points[1].config_hash);
}

TEST(Experiment, SweepOverThePluginItself) {
  const Experiment e = load(std::string(kBase) + "sweep: {learner.plugin: [sarsa, q_learning]}\n");
  ASSERT_EQ(e.points.size(), 2u);
  EXPECT_EQ(e.points[1].learner.descriptor().name, "q_learning");
}

TEST(Experiment, CommandLineOverridesWin) {
  const Experiment e = load(kBase, {"learner.alpha=0.7", "run.agents=5"});
  EXPECT_DOUBLE_EQ(e.points[0].learner.params.get_real("alpha"), 0.7);
  EXPECT_EQ(e.points[0].run.agents, 5);
}

TEST(Experiment, IncludesMergeUnderTheFile) {
  const fs::path dir = test::temp_dir("include");
  test::write_file(dir / "configs" / "l.yaml",
                   "learner: {plugin: sarsa, alpha: 0.2, epsilon: 0.05}\n");
  const Experiment e = load(
      "include: configs/l.yaml\nlearner: {alpha: 0.4}\n"
      "environment: {plugin: cleaning_table}\n",
      {}, dir);
  EXPECT_DOUBLE_EQ(e.points[0].learner.params.get_real("alpha"), 0.4);
  EXPECT_DOUBLE_EQ(e.points[0].learner.params.get_real("epsilon"), 0.05);
}

TEST(Experiment, ProjectConfigsAreFoundFromAnyDirectory) {
  const Experiment e = load(
      "environment: {plugin: cleaning_table}\n"
      "include: [configs/learners/sarsa.yaml]\n");
  EXPECT_EQ(e.points[0].learner.descriptor().name, "sarsa");
}

TEST(Experiment, EveryProblemIsReportedWithFileLineColumnAndKey) {
  const std::string text = R"(environment: {plugin: cleaning_table}
learner:
  plugin: sarsa
  alpha: 1.5
  epsilom: 0.1
run: {agents: 0, episodes: many}
)";
  const std::string errors = problems_of(text);
  EXPECT_NE(errors.find("e.yaml:4:10: learner.alpha: expected real in (0, 1], got '1.5'"),
            std::string::npos)
      << errors;
  EXPECT_NE(errors.find("e.yaml:5:3: learner.epsilom: unknown key; did you mean 'epsilon'?"),
            std::string::npos)
      << errors;
  EXPECT_NE(errors.find("run.agents: expected integer in [1, 1000000], got '0'"), std::string::npos)
      << errors;
  EXPECT_NE(errors.find("run.episodes: expected integer in [1, 100000000], got 'many'"),
            std::string::npos)
      << errors;
}

TEST(Experiment, UnknownPluginSuggestsTheClosestName) {
  const std::string errors = problems_of(
      "environment: {plugin: cleaning_table}\n"
      "learner: {plugin: sarsaa}\n");
  EXPECT_NE(errors.find("e.yaml:2:19: learner.plugin: no learner named 'sarsaa'; known: " +
                        test::known(Kind::learner) + " (did you mean 'sarsa'?)"),
            std::string::npos)
      << errors;
}

TEST(Experiment, SweepOverAMissingKeyPointsAtTheSweep) {
  const std::string errors =
      problems_of(std::string(kBase) + "sweep:\n  learner.alpah: [0.1, 0.2]\n");
  EXPECT_NE(errors.find("e.yaml:6:3: learner.alpah: unknown key; did you mean 'alpha'?"),
            std::string::npos)
      << errors;
  // Reported once, not once per point.
  EXPECT_EQ(errors.find("alpah", errors.find("alpah") + 10), std::string::npos) << errors;
}

TEST(Experiment, MissingIncludeListsThePathsTried) {
  const std::string errors = problems_of(std::string(kBase) + "include: nowhere.yaml\n");
  EXPECT_NE(errors.find("include file 'nowhere.yaml' not found; tried:"), std::string::npos)
      << errors;
}

TEST(Experiment, OverrideOfAnUnknownKeyNamesTheCommandLine) {
  const std::string errors = problems_of(kBase, {"learner.gama=0.5"});
  EXPECT_NE(errors.find("command line: learner.gama: unknown key; did you mean 'gamma'?"),
            std::string::npos)
      << errors;
}

TEST(Experiment, ReplicatesArePointsOfTheirOwnWithTheSameConfigAndOtherSeeds) {
  const Experiment one = load(kBase + std::string("conditions: {rl: {}, irl: {}}\n"));
  ASSERT_EQ(one.points.size(), 2u);
  EXPECT_EQ(one.points[0].id, "rl");  // one replicate: the points as they were
  EXPECT_EQ(one.points[0].replicate, 0);
  const Experiment e =
      load(kBase + std::string("conditions: {rl: {}, irl: {}}\n"), {"run.replicates=3"});
  ASSERT_EQ(e.points.size(), 6u);
  EXPECT_EQ(e.points[0].id, "rl+replicate=1");
  EXPECT_EQ(e.points[2].id, "rl+replicate=3");
  EXPECT_EQ(e.points[3].id, "irl+replicate=1");
  EXPECT_EQ(e.points[2].replicate, 3);
  EXPECT_EQ(e.points[0].config_hash, e.points[1].config_hash);
  EXPECT_NE(e.points[0].seed_key(), e.points[1].seed_key());
  ASSERT_FALSE(e.points[1].assignment.empty());
  EXPECT_EQ(e.points[1].assignment.back(), (std::pair<std::string, std::string>{"replicate", "2"}));
}

TEST(Experiment, ReplicatesDifferingBetweenPointsAreRefused) {
  const std::string p =
      problems_of(kBase + std::string("conditions: {rl: {run.replicates: 2}, irl: {}}\n"));
  EXPECT_NE(p.find("run.replicates"), std::string::npos) << p;
  EXPECT_NE(p.find("every point of an experiment has the same number"), std::string::npos) << p;
  EXPECT_NE(problems_of(kBase, {"run.replicates=0"}).find("run.replicates"), std::string::npos);
}

TEST(Experiment, WhereACacheLiesIsNoPartOfAPointsIdentity) {
  // affordance_mlp's cache_dir names where it writes (names_output): moving the cache
  // must not make --resume refuse finished points; a parameter that shapes the
  // network must change the hash.
  const std::string base = std::string(kBase) + "affordance: {plugin: affordance_mlp}\n";
  const std::string hash = load(base).points[0].config_hash;
  EXPECT_EQ(load(base, {"affordance.cache_dir=/elsewhere/cache"}).points[0].config_hash, hash);
  EXPECT_NE(load(base, {"affordance.hidden=7"}).points[0].config_hash, hash);
  // The resolved config still names the cache (config.yaml says where it was).
  EXPECT_NE(load(base, {"affordance.cache_dir=/elsewhere/cache"}).points[0].resolved.to_yaml().find(
                "/elsewhere/cache"),
            std::string::npos);
}

TEST(Experiment, TheSplitIsBySpeakerUnlessTheFileSaysTeacher) {
  // The default leaves the resolved config (and so the config hash of every earlier
  // point) as it was: the keys appear only where the file names them.
  const Point plain = load(kBase).points[0];
  EXPECT_EQ(plain.feedback.split, "speaker");
  EXPECT_EQ(plain.resolved.to_yaml().find("split"), std::string::npos);
  EXPECT_EQ(plain.resolved.to_yaml().find("train_per_class"), std::string::npos);
  const Point teacher =
      load(kBase, {"feedback.split=teacher", "feedback.train_per_class=3"}).points[0];
  EXPECT_EQ(teacher.feedback.split, "teacher");
  EXPECT_EQ(teacher.feedback.train_per_class, 3);
  EXPECT_NE(teacher.config_hash, plain.config_hash);
  EXPECT_NE(teacher.resolved.to_yaml().find("split: teacher"), std::string::npos);
  EXPECT_EQ(load(kBase, {"feedback.split=teacher"}).points[0].feedback.train_per_class, 4);
  // Named, it is part of the config, as every named key is.
  EXPECT_NE(load(kBase, {"feedback.split=speaker"}).points[0].config_hash, plain.config_hash);
  const std::string bad = problems_of(kBase, {"feedback.split=speakers"});
  EXPECT_NE(bad.find("feedback.split: expected one of: speaker, teacher, got 'speakers' (did "
                     "you mean 'speaker'?)"),
            std::string::npos)
      << bad;
  EXPECT_NE(problems_of(kBase, {"feedback.train_per_class=2"})
                .find("feedback.train_per_class: applies to feedback.split: teacher only"),
            std::string::npos);
  EXPECT_NE(problems_of(kBase, {"feedback.split=teacher", "feedback.train_per_class=0"})
                .find("feedback.train_per_class: expected integer in [1, 1000], got '0'"),
            std::string::npos);
}

TEST(RecordingBank, ARedrawnSplitKeepsSpeakersWholeAndTheTrainCount) {
  Bank bank;
  for (int s = 0; s < 10; ++s)
    for (int c = 0; c < 3; ++c)
      bank.recordings.push_back({"f", c, "s" + std::to_string(s), 1, s >= 4});
  auto split = [](const Bank& b) {
    std::string out;
    for (const auto& r : b.recordings) out += r.test ? 't' : 'T';
    return out;
  };
  Bank a = bank, b = bank, c = bank;
  redraw_split(a, 1);
  redraw_split(b, 1);
  redraw_split(c, 2);
  EXPECT_EQ(split(a), split(b));  // deterministic for a seed
  EXPECT_NE(split(a), split(c));  // another draw for another seed
  for (const Bank* x : {&a, &c}) {
    std::map<std::string, std::set<bool>> per_speaker;
    int train = 0;
    for (const auto& r : x->recordings) {
      per_speaker[r.speaker].insert(r.test);
      train += !r.test;
    }
    EXPECT_EQ(train, 4 * 3);  // as many train speakers as before
    for (const auto& [speaker, flags] : per_speaker) EXPECT_EQ(flags.size(), 1u) << speaker;
  }
}

/// A two-speaker bank of one class in `dir`: its manifest and the files it names.
std::filesystem::path write_bank(const std::filesystem::path& dir, const std::string& extra = "") {
  std::ofstream manifest(dir / "manifest.csv");
  manifest << "path,class,speaker,take,split\n";
  for (const char* speaker : {"ann", "bob", "cy", "dee"}) {
    const std::string file = std::string(speaker) + ".wav";
    std::ofstream(dir / file) << speaker;
    manifest << file << ",move_left," << speaker << ",1," << (speaker[0] < 'c' ? "train" : "test")
             << "\n";
  }
  manifest << extra;
  return dir / "manifest.csv";
}

TEST(RecordingBank, AReplicatesSplitDependsOnTheBanksContentNotItsFolder) {
  // The same bank in two folders (two clones, two machines) draws the same split; a
  // bank with other content another one. The folder once entered the seed, and a fresh
  // clone's README tables differed from the committed ones.
  const std::vector<std::string> classes{"move_left"};
  const Bank here = read_bank(write_bank(test::temp_dir("bank_here")), classes);
  const Bank there = read_bank(write_bank(test::temp_dir("bank_there")), classes);
  const Bank other =
      read_bank(write_bank(test::temp_dir("bank_other"), "ann.wav,move_left,ann,2,train\n"),
                classes);
  for (int replicate = 1; replicate <= 3; ++replicate) {
    EXPECT_EQ(split_seed(2018, here, replicate), split_seed(2018, there, replicate));
    EXPECT_NE(split_seed(2018, here, replicate), split_seed(2018, other, replicate));
    EXPECT_NE(split_seed(2018, here, replicate), split_seed(2019, here, replicate));
  }
  EXPECT_NE(split_seed(2018, here, 1), split_seed(2018, here, 2));
}

}  // namespace
}  // namespace irl
