// The DOCKS rule of docs/method.md section 3 (after Twiefel et al. 2014): every hypothesis h of
// the recogniser against every in-domain sentence s, L the Levenshtein distance of
// their phoneme sequences; the label is the class of the sentence of the pair with
// the smallest L, the confidence max(0, 1 - L / |s|), |s| the sentence's length in
// phonemes. (The paper's rule: the argmin of the raw distance; DOCKS' Java code
// maximises 1 - L/|s| instead, which can pick another sentence.)
#pragma once

#include <vector>

#include "phonemes.h"

namespace irl::speech {

struct Match {
  int hypothesis = -1;  ///< index into the hypotheses; -1 when there are none
  int sentence = -1;
  std::size_t distance = 0;
  double confidence = 0;
};

/// The pair with the smallest distance (the first such pair in hypothesis order, then
/// sentence order) and its confidence.
Match best_match(const std::vector<PhonemeSequence>& hypotheses,
                 const std::vector<PhonemeSequence>& sentences);

/// max(0, 1 - distance / sentence_length); 0 for an empty sentence.
double docks_confidence(std::size_t distance, std::size_t sentence_length);

}  // namespace irl::speech
