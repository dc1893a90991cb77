// The comparisons an experiment file states (config/comparison.h), computed: the
// returns of two conditions compared point by point, with the difference's 95% interval
// over replicates (paired: a replicate's conditions share its draw of the banks) and
// over agents. Written as results/<experiment>/comparisons.csv beside summary.csv
// (docs/statistics.md).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "config/comparison.h"

namespace irl {

struct PointSummary;  // results/results.h

/// One row of comparisons.csv: a comparison at one sweep assignment.
struct ComparisonRow {
  std::string name, a, b;
  std::vector<std::pair<std::string, std::string>> assignment;  ///< without "replicate"
  int replicates = 0;       ///< replicates where both conditions have a point
  double difference = 0;    ///< mean over replicates of return(a) - return(b)
  double replicate_low = 0, replicate_high = 0;  ///< paired 95% interval (replicates >= 2)
  double agents_half = 0;   ///< mean over replicates of the difference's half width over agents
  int a_better = 0;         ///< replicates in which a returned more than b
  /// "a", "b" (that condition's return is higher, the interval excludes 0) or "neither":
  /// over replicates when there are at least two, over agents otherwise.
  std::string verdict;
};

/// The rows of every comparison, in the order of `comparisons`, then of the points.
std::vector<ComparisonRow> compare_points(const std::vector<Comparison>& comparisons,
                                          const std::vector<PointSummary>& rows);

/// comparisons.csv's text for `rows` (its header names the sweep axes).
std::string comparisons_csv(const std::vector<ComparisonRow>& rows);

/// Writes comparisons.csv atomically, or removes a stale one when there are no comparisons.
void write_comparisons(const std::filesystem::path& experiment_dir,
                       const std::vector<Comparison>& comparisons,
                       const std::vector<PointSummary>& rows);

}  // namespace irl
