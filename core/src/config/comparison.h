// The comparisons an experiment file states (`compare:`): named pairs of conditions
// whose returns are to be compared (results/comparisons.h computes them).
#pragma once

#include <string>
#include <vector>

#include "config/config_node.h"
#include "util/errors.h"

namespace irl {

/// One `compare:` entry: the claim that condition `a` returns more than condition `b`.
struct Comparison {
  std::string name, a, b;
};

/// Reads the `compare:` section of an experiment's tree (absent: none). Each entry is
/// `name: [a, b]` naming two different conditions of `conditions`; every problem is
/// collected into `problems` with its file, line and key.
std::vector<Comparison> parse_comparisons(const ConfigNode& tree,
                                          const std::vector<std::string>& conditions,
                                          std::vector<Diagnostic>& problems);

}  // namespace irl
