#include "config/params_check.h"

#include <charconv>
#include <cmath>

#include <fmt/format.h>

namespace irl {

static bool parse_bool(const std::string& s, bool& out) {
  if (s == "true" || s == "True" || s == "TRUE") return out = true, true;
  if (s == "false" || s == "False" || s == "FALSE") return out = false, true;
  return false;
}

template <class T>
static bool parse_number(const std::string& s, T& out) {
  const char* end = s.data() + s.size();
  auto [ptr, ec] = std::from_chars(s.data(), end, out);
  return ec == std::errc() && ptr == end;
}

static bool in_range(double v, const ParamSpec& spec) {
  if (spec.min && (spec.min_open ? v <= *spec.min : v < *spec.min)) return false;
  if (spec.max && (spec.max_open ? v >= *spec.max : v > *spec.max)) return false;
  return true;
}

std::optional<Value> parse_value(const ConfigNode& node, const ParamSpec& spec,
                                 std::string& problem) {
  const std::string got = node.is_scalar() ? "'" + node.text() + "'" : node.type_name();
  auto wrong = [&] {
    problem = fmt::format("expected {}, got {}", spec.expected(), got);
    return std::nullopt;
  };
  if (!node.is_scalar()) return wrong();
  const std::string& s = node.text();
  switch (spec.type) {
    case ParamType::boolean: {
      bool b = false;
      if (!parse_bool(s, b)) return wrong();
      return Value{b};
    }
    case ParamType::integer: {
      std::int64_t i = 0;
      if (!parse_number(s, i) || !in_range(static_cast<double>(i), spec)) return wrong();
      return Value{i};
    }
    case ParamType::real: {
      double d = 0;
      if (!parse_number(s, d) || !std::isfinite(d) || !in_range(d, spec)) return wrong();
      return Value{d};
    }
    case ParamType::text:
      return Value{s};
    case ParamType::choice: {
      for (const auto& c : spec.choices)
        if (c == s) return Value{s};
      wrong();
      if (auto hint = did_you_mean(s, spec.choices); !hint.empty()) problem += " (" + hint + ")";
      return std::nullopt;
    }
  }
  return wrong();
}

Params check_params(const ConfigNode& section, const std::string& prefix,
                    const std::vector<ParamSpec>& specs, const std::set<std::string>& reserved,
                    std::vector<Diagnostic>& problems, ConfigNode& resolved) {
  auto path = [&](const std::string& key) { return prefix.empty() ? key : prefix + "." + key; };
  std::vector<std::string> known;
  for (const auto& spec : specs) known.push_back(spec.name);
  known.insert(known.end(), reserved.begin(), reserved.end());

  for (const auto& e : section.entries()) {
    if (reserved.count(e.key) != 0) continue;
    bool declared = false;
    for (const auto& spec : specs) declared = declared || spec.name == e.key;
    if (!declared) {
      std::string message = "unknown key";
      if (auto hint = did_you_mean(e.key, known); !hint.empty())
        message += "; " + hint;
      else if (!known.empty())
        message += fmt::format("; known: {}", fmt::join(known, ", "));
      else
        message += "; this section takes no parameters";
      problems.push_back({e.key_origin, path(e.key), message});
    }
  }

  std::map<std::string, Value> values;
  for (const auto& spec : specs) {
    const ConfigNode* node = section.find(spec.name);
    if (node == nullptr || node->is_null()) {
      if (!spec.default_value) {
        problems.push_back({section.origin(), path(spec.name),
                            fmt::format("missing; expected {}", spec.expected())});
        continue;
      }
      values[spec.name] = *spec.default_value;
      resolved.set(spec.name, ConfigNode::scalar(to_text(*spec.default_value), {}), {});
      continue;
    }
    std::string problem;
    if (auto v = parse_value(*node, spec, problem)) {
      values[spec.name] = *v;
      resolved.set(spec.name, ConfigNode::scalar(to_text(*v), node->origin()), {});
    } else {
      problems.push_back({node->origin(), path(spec.name), problem});
    }
  }
  return Params(std::move(values));
}

}  // namespace irl
