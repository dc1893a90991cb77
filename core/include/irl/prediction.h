// What a recogniser, an integration rule or the feedback channel says about one
// piece of advice: a class label and a confidence in [0, 1].
#pragma once

namespace irl {

struct Prediction {
  int label = 0;          ///< an advice class (an action of the environment)
  double confidence = 0;  ///< in [0, 1]
};

}  // namespace irl
