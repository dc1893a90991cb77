#include "contract.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "config/config_node.h"
#include "config/experiment.h"
#include "config/instantiate.h"
#include "config/params_check.h"
#include "irl/learner.h"
#include "irl/q_table_file.h"
#include "test_support.h"

namespace irl::test {

namespace fs = std::filesystem;

namespace {

/// A plugin's contract.yaml, or an empty mapping.
ConfigNode contract_file(const std::string& plugin) {
  const fs::path file = source_path("plugins/" + plugin + "/contract.yaml");
  if (!fs::exists(file)) return ConfigNode::mapping({});
  ConfigNode node = load_yaml_file(file, file.string());
  if (!node.is_mapping()) throw std::runtime_error(file.string() + ": expected a mapping");
  return node;
}

/// `text` with its placeholders filled for `env`.
std::string fill(std::string text, const std::string& environment, const Environment& env) {
  const auto replace = [&](const std::string& key, auto&& make) {
    for (auto at = text.find(key); at != std::string::npos; at = text.find(key))
      text.replace(at, key.size(), make());
  };
  replace("{temp}", [] { return temp_dir("contract").string(); });
  replace("{q_table}", [&] {
    // A learner's table after no learning: legal, and the same on every machine.
    const auto learners = built_plugins().names(Kind::learner);
    if (learners.empty()) throw std::runtime_error("{q_table}: no learner plugin was built");
    const auto learner = make_plugin<Learner>(Kind::learner, learners.front(), {}, &env);
    const fs::path file = temp_dir("contract-q") / "q.csv";
    write_file(file, q_table_csv(*learner, env, environment));
    return file.string();
  });
  return text;
}

}  // namespace

std::vector<ContractCase> contract_cases(Kind kind) {
  std::vector<ContractCase> cases;
  const auto environments = built_plugins().names(Kind::environment);
  for (const auto& plugin : built_plugins().names(kind)) {
    const ConfigNode contract = contract_file(plugin);
    std::vector<std::string> admitted = environments;
    if (const ConfigNode* only = contract.find("environments")) {
      admitted.clear();
      for (const auto& e : only->items()) admitted.push_back(e.text());
    }
    for (const auto& e : admitted) {
      if (std::find(environments.begin(), environments.end(), e) == environments.end())
        throw std::runtime_error("plugins/" + plugin + "/contract.yaml: no environment '" + e +
                                 "' was built");
      cases.push_back({plugin, e});
    }
  }
  return cases;
}

std::string case_name(const ContractCase& c) { return c.plugin + "_on_" + c.environment; }

bool contract_flag(const std::string& plugin, const std::string& key) {
  const ConfigNode contract = contract_file(plugin);
  const ConfigNode* v = contract.find(key);
  return v != nullptr && v->text() == "true";
}

std::unique_ptr<Environment> contract_environment(const std::string& name) {
  return make_plugin<Environment>(Kind::environment, name);
}

std::unique_ptr<Plugin> contract_plugin(Kind kind, const ContractCase& c, const Environment& env,
                                        std::uint64_t seed) {
  PluginChoice choice;
  choice.entry = built_plugins().find(kind, c.plugin);
  if (choice.entry == nullptr) throw std::runtime_error("plugin not built: " + c.plugin);
  ConfigNode section = ConfigNode::mapping({});
  std::vector<std::string> overrides;
  const ConfigNode contract = contract_file(c.plugin);
  if (const ConfigNode* params = contract.find("params"))
    for (const auto& e : params->entries())
      overrides.push_back(e.key + "=" + fill(e.value.text(), c.environment, env));
  apply_overrides(section, overrides);
  std::vector<Diagnostic> problems;
  ConfigNode resolved = ConfigNode::mapping({});
  choice.params = check_params(section, c.plugin, choice.descriptor().params, {}, problems, resolved);
  if (!problems.empty()) throw ConfigError(problems);
  return instantiate<Plugin>(choice, &env, seed, c.environment);
}

}  // namespace irl::test
