// Checks a config section against a parameter specification: unknown keys, wrong
// types and out-of-range values become diagnostics; defaults are filled in.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "config/config_node.h"
#include "irl/params.h"

namespace irl {

/// Converts one scalar to the spec's type, or returns a message saying what was expected.
std::optional<Value> parse_value(const ConfigNode& node, const ParamSpec& spec,
                                 std::string& problem);

/// Validates `section` (a mapping at dotted `prefix`) against `specs`; keys in
/// `reserved` (such as "plugin") are skipped. Problems are appended to `problems`;
/// `resolved` receives every parameter with its value or default.
Params check_params(const ConfigNode& section, const std::string& prefix,
                    const std::vector<ParamSpec>& specs, const std::set<std::string>& reserved,
                    std::vector<Diagnostic>& problems, ConfigNode& resolved);

}  // namespace irl
