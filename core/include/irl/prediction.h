// What a recogniser, an integration rule or the feedback channel says about one
// piece of advice: a class label and a confidence in [0, 1].
#pragma once

#include <string>

namespace irl {

/// The label of a recogniser that gives no answer (silence, nothing heard); its
/// confidence is 0, so such advice is never accepted.
inline constexpr int kNoLabel = -1;

struct Prediction {
  int label = kNoLabel;   ///< an advice class (an action of the environment), or kNoLabel
  double confidence = 0;  ///< in [0, 1]
};

/// A recogniser's answer, with what it based it on.
struct Recognition {
  Prediction prediction;
  std::string detail;  ///< e.g. the hypothesis and the sentence matched, or why confidence is 0
};

}  // namespace irl
