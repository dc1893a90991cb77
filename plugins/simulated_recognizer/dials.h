// The dials of a simulated recogniser and the answer they give for one recording of
// a known class: right with probability `accuracy`, no label with probability
// `no_label`, otherwise a mistake drawn from the class's row of mistake weights; the
// confidence of a right answer drawn from `right`, of a wrong one from `wrong`, 0 for
// no label. Equal `right` and `wrong` make confidence say nothing about correctness.
#pragma once

#include <string>
#include <vector>

#include "beta.h"
#include "irl/prediction.h"
#include "irl/rng.h"

namespace irl::simulated {

struct Dials {
  /// Per true class: the probability of the right answer and of no label (the same for
  /// every class, or a measured recogniser's rows).
  std::vector<double> accuracy, no_label;
  /// [true][heard]: the relative weight of hearing `heard` when mistaken (0 on the
  /// diagonal); a row of zeros errs uniformly over the other classes.
  std::vector<std::vector<double>> mistakes;
  Beta right, wrong;
};

/// The answer for a recording of class `label`, drawn with `rng`.
Prediction answer(const Dials& dials, int label, Rng& rng);

/// Mistakes uniform over the other classes.
std::vector<std::vector<double>> uniform_mistakes(std::size_t classes);

/// Mistakes into the opposite direction: the class whose name has one word swapped
/// for its opposite (go_left and go_right; up, down; north, south; east, west; forward,
/// backward); a class without an opposite among `names` errs uniformly.
std::vector<std::vector<double>> opposite_mistakes(const std::vector<std::string>& names);

}  // namespace irl::simulated
