// Unit-cost Levenshtein distance over any two sequences: used for "did you mean"
// suggestions and, by the speech recogniser, over phoneme sequences.
#pragma once

#include <algorithm>
#include <cstddef>
#include <numeric>
#include <vector>

namespace irl {

/// Insertions, deletions and substitutions, each of cost 1, turning a into b.
template <class SeqA, class SeqB>
std::size_t edit_distance(const SeqA& a, const SeqB& b) {
  const std::size_t n = std::size(b);
  std::vector<std::size_t> row(n + 1);
  std::iota(row.begin(), row.end(), std::size_t{0});
  std::size_t i = 0;
  for (const auto& x : a) {
    ++i;
    std::size_t diagonal = row[0];
    row[0] = i;
    std::size_t j = 0;
    for (const auto& y : b) {
      ++j;
      const std::size_t up = row[j];
      row[j] = std::min({up + 1, row[j - 1] + 1, diagonal + (x == y ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[n];
}

}  // namespace irl
