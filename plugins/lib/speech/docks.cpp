#include "docks.h"

#include <algorithm>

#include "irl/edit_distance.h"

namespace irl::speech {

double docks_confidence(std::size_t distance, std::size_t sentence_length) {
  if (sentence_length == 0) return 0;
  return std::max(0.0, 1.0 - static_cast<double>(distance) / static_cast<double>(sentence_length));
}

Match best_match(const std::vector<PhonemeSequence>& hypotheses,
                 const std::vector<PhonemeSequence>& sentences) {
  Match best;
  for (std::size_t h = 0; h < hypotheses.size(); ++h)
    for (std::size_t s = 0; s < sentences.size(); ++s) {
      const std::size_t d = edit_distance(hypotheses[h], sentences[s]);
      if (best.hypothesis < 0 || d < best.distance) {
        best.hypothesis = static_cast<int>(h);
        best.sentence = static_cast<int>(s);
        best.distance = d;
      }
    }
  if (best.sentence >= 0)
    best.confidence =
        docks_confidence(best.distance, sentences[static_cast<std::size_t>(best.sentence)].size());
  return best;
}

}  // namespace irl::speech
