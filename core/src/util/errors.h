// The host's errors. Bad input (a config, a plugin, a data file) is a ConfigError
// or PluginError and exits with status 2; each message names what a person needs.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace irl {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;   ///< something broke while running
inline constexpr int kExitBadInput = 2;  ///< the user's input is wrong; nothing was written

/// Where a value came from: a file position, or the command line.
struct Origin {
  std::string file;  ///< empty for values that come from no file
  int line = 0;      ///< 1-based; 0 when unknown
  int column = 0;    ///< 1-based
  /// "file:line:column", "file", or "command line".
  std::string where() const;
};

/// One problem with a config: where, which key, what was expected.
struct Diagnostic {
  Origin origin;
  std::string key;  ///< dotted path, e.g. "learner.alpha"
  std::string message;
  /// "experiments/x.yaml:4:10: learner.alpha: expected real in (0, 1], got 1.5"
  std::string format() const;
};

/// All the problems found in a config, reported together, each once (a problem that
/// recurs in every point of a sweep is one message).
class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(std::vector<Diagnostic> diagnostics);
  explicit ConfigError(Diagnostic diagnostic)
      : ConfigError(std::vector<Diagnostic>{std::move(diagnostic)}) {}
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  ConfigError(std::vector<Diagnostic> unique, int);
  std::vector<Diagnostic> diagnostics_;
};

/// A plugin that cannot be used: not found, not a plugin, wrong API, duplicate name.
class PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Bad input that is neither config nor plugin (a data file, a command-line flag).
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// "did you mean 'sarsa'?" for the closest of `known`, or "" when none is close.
std::string did_you_mean(const std::string& name, const std::vector<std::string>& known);

}  // namespace irl
