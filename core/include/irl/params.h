// Parameter specifications (name, type, default, range, doc) and the validated
// values a plugin receives at creation. Plugins read their Params once; the hot path
// never looks a parameter up.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "irl/export.h"

namespace irl {

enum class ParamType { boolean, integer, real, text, choice };

/// A parameter's value: bool, integer, real or text (choices are text).
using Value = std::variant<bool, std::int64_t, double, std::string>;

/// What one parameter accepts; build with the helpers below and chain the bounds.
struct IRL_API ParamSpec {
  std::string name;
  ParamType type = ParamType::real;
  std::optional<Value> default_value;  ///< empty: the key is required
  std::optional<double> min, max;      ///< bounds for integer and real
  bool min_open = false, max_open = false;
  std::vector<std::string> choices;  ///< for ParamType::choice
  std::string doc;
  bool output = false;  ///< names where the plugin writes (a cache folder), not an input

  ParamSpec& at_least(double v) { return min = v, min_open = false, *this; }
  ParamSpec& above(double v) { return min = v, min_open = true, *this; }
  ParamSpec& at_most(double v) { return max = v, max_open = false, *this; }
  ParamSpec& below(double v) { return max = v, max_open = true, *this; }
  /// [0, 1]
  ParamSpec& probability() { return at_least(0).at_most(1); }
  /// The value names where the plugin writes (a cache folder): it takes no part in the
  /// keys of the prediction cache, whose answers do not depend on it.
  ParamSpec& names_output() { return output = true, *this; }

  /// "real in (0, 1]", "integer >= 1", "one of: left, right, random".
  std::string expected() const;
  /// The default as it would be written in YAML ("0.3", "left"), or "required".
  std::string default_text() const;
};

ParamSpec boolean(std::string name, bool def, std::string doc);
ParamSpec integer(std::string name, std::int64_t def, std::string doc);
ParamSpec real(std::string name, double def, std::string doc);
ParamSpec text(std::string name, std::string def, std::string doc);
ParamSpec choice(std::string name, std::vector<std::string> choices, std::string def,
                 std::string doc);

/// A value written as YAML would write it.
std::string to_text(const Value& v);

/// Validated parameter values, defaults filled in. Reading a key the specification
/// did not declare, or with the wrong type, is a programming error and throws.
class IRL_API Params final {
 public:
  Params() = default;
  explicit Params(std::map<std::string, Value> values) : values_(std::move(values)) {}

  bool get_bool(const std::string& key) const;
  std::int64_t get_int(const std::string& key) const;
  double get_real(const std::string& key) const;
  const std::string& get_text(const std::string& key) const;
  bool has(const std::string& key) const { return values_.count(key) != 0; }
  const std::map<std::string, Value>& values() const { return values_; }

 private:
  const Value& at(const std::string& key) const;
  std::map<std::string, Value> values_;
};

}  // namespace irl
