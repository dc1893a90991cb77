// What the plugin contract tests (*_contract_test.cpp) share: every built plugin of a
// kind paired with every environment it is for, each created at its defaults and with
// the parameters of its folder's contract.yaml, so that a new plugin is checked
// without a line added to any test (docs/plugins.md, "Contract tests").
//
// plugins/NAME/contract.yaml, all keys optional:
//
//   environments: [cleaning_table]   # the environments it is for (default: every one)
//   params: {q_table: "{q_table}"}   # parameters to create it with, beside its defaults
//   order_independent: true          # integration rules: the same answer in any order
//
// A parameter's text may hold a placeholder: "{temp}" a fresh empty folder, "{q_table}"
// a Q table of the environment under test as run.save_q writes one.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "irl/environment.h"
#include "irl/plugin.h"

namespace irl::test {

/// One plugin with one environment.
struct ContractCase {
  std::string plugin, environment;
};

/// For googletest's messages: "sarsa on cleaning_table".
inline void PrintTo(const ContractCase& c, std::ostream* os) {
  *os << c.plugin << " on " << c.environment;
}

/// Every built plugin of `kind` with every environment its contract.yaml admits, sorted;
/// throws if a contract.yaml is damaged.
std::vector<ContractCase> contract_cases(Kind kind);

/// "sarsa_on_cleaning_table": a test name.
std::string case_name(const ContractCase& c);

/// contract.yaml's `key` as a boolean (false when absent).
bool contract_flag(const std::string& plugin, const std::string& key);

/// The built environment `name` at its defaults.
std::unique_ptr<Environment> contract_environment(const std::string& name);

/// The plugin of `c` for `env`, at its defaults and its contract.yaml's parameters.
std::unique_ptr<Plugin> contract_plugin(Kind kind, const ContractCase& c, const Environment& env,
                                        std::uint64_t seed = 1);

template <class T>
std::unique_ptr<T> contract_plugin_as(Kind kind, const ContractCase& c, const Environment& env,
                                      std::uint64_t seed = 1) {
  auto p = contract_plugin(kind, c, env, seed);
  auto* typed = dynamic_cast<T*>(p.get());
  if (typed == nullptr) throw std::runtime_error(c.plugin + ": not of its declared kind");
  p.release();
  return std::unique_ptr<T>(typed);
}

}  // namespace irl::test

/// Runs the tests of `Suite` (a TestWithParam<ContractCase>) for each of `cases()`, and
/// adds one that fails when there are none: a registry that lost its plugins would
/// otherwise pass by checking nothing.
#define IRL_FOR_EVERY_PLUGIN(Suite, cases)                                                \
  INSTANTIATE_TEST_SUITE_P(EveryPlugin, Suite, ::testing::ValuesIn(cases()),              \
                           [](const auto& p) { return ::irl::test::case_name(p.param); }); \
  TEST(Suite##Coverage, TheBuildMakesAPluginOfTheKind) {                                  \
    EXPECT_FALSE(cases().empty()) << "no plugin of the kind was built";                   \
  }
