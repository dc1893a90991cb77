// The config tree: origins survive parsing, merging and dotted overrides, and
// malformed YAML is reported at its line.
#include <gtest/gtest.h>

#include "config/config_node.h"

namespace irl {
namespace {

TEST(ConfigNode, KeepsLineAndColumnOfKeysAndValues) {
  const ConfigNode tree = parse_yaml("a: 1\nlearner:\n  alpha: 0.3\n", "x.yaml");
  const ConfigNode* alpha = tree.find("learner")->find("alpha");
  ASSERT_NE(alpha, nullptr);
  EXPECT_EQ(alpha->text(), "0.3");
  EXPECT_EQ(alpha->origin().where(), "x.yaml:3:10");
  EXPECT_EQ(tree.find("learner")->entries()[0].key_origin.where(), "x.yaml:3:3");
}

TEST(ConfigNode, MalformedYamlNamesTheLine) {
  try {
    parse_yaml("a: 1\nb: [1, 2\n", "bad.yaml");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("malformed YAML"), std::string::npos) << e.what();
  }
}

TEST(ConfigNode, DuplicateKeysAreAnError) {
  EXPECT_THROW(parse_yaml("a: 1\na: 2\n", "d.yaml"), ConfigError);
}

TEST(ConfigNode, MergeIsDeepAndLaterWins) {
  ConfigNode base = parse_yaml("learner: {plugin: sarsa, alpha: 0.3}\nseed: 1\n", "base");
  base.merge(parse_yaml("learner: {alpha: 0.5}\nrun: {agents: 2}\n", "over"));
  EXPECT_EQ(base.find("learner")->find("plugin")->text(), "sarsa");
  EXPECT_EQ(base.find("learner")->find("alpha")->text(), "0.5");
  EXPECT_EQ(base.find("learner")->find("alpha")->origin().file, "over");
  EXPECT_EQ(base.find("run")->find("agents")->text(), "2");
}

TEST(ConfigNode, SetPathCreatesMappingsAndRefusesToReplaceAScalar) {
  ConfigNode tree = parse_yaml("seed: 1\n", "t");
  tree.set_path("feedback.theta_min", ConfigNode::scalar("0.5", {}), {});
  EXPECT_EQ(tree.find("feedback")->find("theta_min")->text(), "0.5");
  EXPECT_THROW(tree.set_path("seed.value", ConfigNode::scalar("2", {}), {}), ConfigError);
}

TEST(ConfigNode, RoundTripsThroughYaml) {
  const ConfigNode tree = parse_yaml("a: {b: 1, c: [x, y]}\nd: text\n", "t");
  const ConfigNode again = parse_yaml(tree.to_yaml(), "again");
  EXPECT_EQ(again.to_yaml(), tree.to_yaml());
  EXPECT_EQ(again.find("a")->find("c")->items().size(), 2u);
}

}  // namespace
}  // namespace irl
