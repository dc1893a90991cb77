// A confusion matrix as `irl recognizer eval` writes it (confusion.csv): a header
// `true,CLASS,...,none`, then a row per true class of counts, one per class heard
// and the last for no label. A simulated recogniser reads it to make the mistakes of
// the recogniser measured (mistakes: confusion) or all of its answers (mistakes:
// imitate).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace irl::simulated {

struct Confusion {
  /// [true][heard] in the order of `classes`, the last column no label; a class the
  /// file has no row for has a row of zeros.
  std::vector<std::vector<double>> counts;
};

/// Reads `file` for the environment's `classes` (matched by name, in any order). A
/// file that cannot be read, a malformed line, a class that is not one of `classes` or
/// a negative count throws std::invalid_argument naming the file and the line.
Confusion read_confusion(const std::filesystem::path& file, const std::vector<std::string>& classes);

}  // namespace irl::simulated
