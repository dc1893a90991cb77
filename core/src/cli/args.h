// Command-line arguments of the irl tool: positionals, key.path=value overrides and
// --flags, parsed once and checked against what each command accepts.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace irl::cli {

struct Args {
  std::vector<std::string> positional;
  std::vector<std::string> overrides;        ///< key.path=value
  std::map<std::string, std::string> flags;  ///< --name value, or --name for switches

  /// The flag's value, if given.
  std::optional<std::string> flag(const std::string& name) const;
  bool has(const std::string& name) const { return flags.count(name) != 0; }
  /// The flag as an integer in [1, max]; an InputError names the flag otherwise.
  std::optional<long> positive(const std::string& name, long max = 1L << 30) const;
};

/// Parses argv[first..]; `valued` names the flags that take a value, `switches` the
/// ones that do not. Anything else is an InputError.
Args parse_args(int argc, char** argv, int first, const std::set<std::string>& valued,
                const std::set<std::string>& switches);

}  // namespace irl::cli
