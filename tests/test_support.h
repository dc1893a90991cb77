// Helpers for the tests: the registry of the built plugins, and running the irl
// executable as a user would, capturing its output and exit status.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "registry/registry.h"

namespace irl::test {

/// The registry of the plugins this build made (loaded once).
const Registry& built_plugins();

/// The built plugins of `kind`, as an unknown name's message lists them: "a, b, c".
std::string known(Kind kind);

/// A fresh, empty directory under the system's temporary directory, removed when the
/// test that made it ends, passed or failed (made in a suite's set-up: when the suite
/// ends; outside tests: when the program ends). With IRL_KEEP_TEST_DIRS set, a failed
/// test keeps its folders and prints where they are.
std::filesystem::path temp_dir(const std::string& name);

/// A fresh, empty directory that the tests of this program share (a bank made once and
/// kept in a static), removed when the program ends.
std::filesystem::path shared_temp_dir(const std::string& name);

struct Run {
  int status = -1;
  std::string out, err;
};

/// Runs `irl ARGS...` in `cwd` (default: a fresh temporary directory).
Run run_irl(const std::vector<std::string>& args, const std::filesystem::path& cwd = {});

/// Writes `text` to `path`, creating folders.
void write_file(const std::filesystem::path& path, const std::string& text);

/// The whole content of a file.
std::string read_file(const std::filesystem::path& path);

/// The source tree's path of `relative`.
std::filesystem::path source_path(const std::string& relative);

/// A CSV file as rows of fields, the header first.
std::vector<std::vector<std::string>> read_csv(const std::filesystem::path& file);

/// The values of the column `name` of a CSV file.
std::vector<double> csv_column(const std::filesystem::path& file, const std::string& name);

/// The value in column `name` of the row whose first field is `row` (summary.csv).
double csv_value(const std::filesystem::path& file, const std::string& row,
                 const std::string& name);

/// metadata.yaml without what may differ between runs of one experiment (host,
/// threads, timings).
std::string stable_metadata(const std::filesystem::path& file);

}  // namespace irl::test

#include "config/experiment.h"
#include "config/instantiate.h"
#include "config/params_check.h"

namespace irl::test {

/// A built plugin's instance with its defaults and `overrides` (key=value).
template <class T>
std::unique_ptr<T> make_plugin(Kind kind, const std::string& name,
                               const std::vector<std::string>& overrides = {},
                               const Environment* environment = nullptr, std::uint64_t seed = 1) {
  PluginChoice choice;
  choice.entry = built_plugins().find(kind, name);
  if (choice.entry == nullptr) throw std::runtime_error("plugin not built: " + name);
  ConfigNode section = ConfigNode::mapping({});
  apply_overrides(section, overrides);
  std::vector<Diagnostic> problems;
  ConfigNode resolved = ConfigNode::mapping({});
  choice.params = check_params(section, name, choice.descriptor().params, {}, problems, resolved);
  if (!problems.empty()) throw ConfigError(problems);
  return instantiate<T>(choice, environment, seed);
}

}  // namespace irl::test
