#include "results/comparisons.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "results/results.h"
#include "util/stats.h"

namespace irl {

namespace fs = std::filesystem;

namespace {

/// A point's sweep assignment without its replicate, and the replicate (0: none).
std::pair<std::vector<std::pair<std::string, std::string>>, std::string> split_replicate(
    const PointSummary& r) {
  std::vector<std::pair<std::string, std::string>> rest;
  std::string replicate;
  for (const auto& kv : r.assignment) {
    if (kv.first == "replicate")
      replicate = kv.second;
    else
      rest.push_back(kv);
  }
  return {rest, replicate};
}

}  // namespace

std::vector<ComparisonRow> compare_points(const std::vector<Comparison>& comparisons,
                                          const std::vector<PointSummary>& rows) {
  std::vector<ComparisonRow> out;
  for (const auto& c : comparisons) {
    // The points of condition a, in plan order, each paired with b's point of the same
    // sweep values and replicate.
    std::vector<std::vector<std::pair<std::string, std::string>>> groups;
    std::map<std::vector<std::pair<std::string, std::string>>,
             std::map<std::string, std::pair<const PointSummary*, const PointSummary*>>>
        pairs;
    for (const auto& r : rows) {
      if (r.condition != c.a && r.condition != c.b) continue;
      auto [rest, replicate] = split_replicate(r);
      if (r.condition == c.a && std::find(groups.begin(), groups.end(), rest) == groups.end())
        groups.push_back(rest);
      auto& slot = pairs[rest][replicate];
      (r.condition == c.a ? slot.first : slot.second) = &r;
    }
    for (const auto& group : groups) {
      ComparisonRow row;
      row.name = c.name;
      row.a = c.a;
      row.b = c.b;
      row.assignment = group;
      std::vector<double> differences;
      double halves = 0;
      for (const auto& [replicate, pair] : pairs[group]) {
        if (pair.first == nullptr || pair.second == nullptr) continue;
        const PointSummary& a = *pair.first;
        const PointSummary& b = *pair.second;
        const double d = a.return_mean - b.return_mean;
        differences.push_back(d);
        // Independent agents: the half widths add in quadrature.
        const double ha = (a.return_high - a.return_low) / 2;
        const double hb = (b.return_high - b.return_low) / 2;
        halves += std::sqrt(ha * ha + hb * hb);
        if (d > 0) ++row.a_better;
      }
      row.replicates = static_cast<int>(differences.size());
      if (row.replicates == 0) continue;
      const MeanCi m = mean_ci(differences);
      row.difference = m.mean;
      row.agents_half = halves / row.replicates;
      const bool over_replicates = row.replicates >= 2;
      row.replicate_low = over_replicates ? m.low : row.difference;
      row.replicate_high = over_replicates ? m.high : row.difference;
      const double low = over_replicates ? m.low : row.difference - row.agents_half;
      const double high = over_replicates ? m.high : row.difference + row.agents_half;
      row.verdict = low > 0 ? "a" : high < 0 ? "b" : "neither";
      out.push_back(std::move(row));
    }
  }
  return out;
}

std::string comparisons_csv(const std::vector<ComparisonRow>& rows) {
  std::string csv = "comparison,a,b";
  if (!rows.empty())
    for (const auto& kv : rows.front().assignment) csv += "," + kv.first;
  csv +=
      ",replicates,difference,replicate_ci95_low,replicate_ci95_high,agents_ci95_half,"
      "a_better_replicates,verdict\n";
  for (const auto& r : rows) {
    csv += r.name + "," + r.a + "," + r.b;
    for (const auto& kv : r.assignment) csv += "," + kv.second;
    fmt::format_to(std::back_inserter(csv), ",{},{},{},{},{},{},{}\n", r.replicates,
                   r.difference, r.replicate_low, r.replicate_high, r.agents_half, r.a_better,
                   r.verdict);
  }
  return csv;
}

void write_comparisons(const fs::path& experiment_dir, const std::vector<Comparison>& comparisons,
                       const std::vector<PointSummary>& rows) {
  const fs::path file = experiment_dir / "comparisons.csv";
  if (comparisons.empty()) {
    fs::remove(file);
    return;
  }
  write_file_atomically(file, comparisons_csv(compare_points(comparisons, rows)));
}

}  // namespace irl
