// speech_docks' `adapt: templates` (docs/speech.md, "Adaptation"): the decoder's
// hypotheses of the teacher's training takes become phonetic templates of the takes'
// classes, matched beside the sentence list, so that what the decoder makes of this
// teacher's "please go left" ("the only") counts for go_left the next time it hears it.
//
// A template is a distinct phoneme string heard among the N-best of training takes. It
// belongs to every class of which some take gave it; its weight for a class is the
// fraction of the takes that gave it that are of that class (1 for a string heard only
// for one class, 1/2 for one heard as often for two).
//
// Recognition: the DOCKS rule over the sentences (docks.h) gives the nearest sentence
// pair, at distance L_s. A template counts only when one of the hypotheses is exactly
// that phoneme string (distance 0: this teacher's take of the class was heard so
// before) and no hypothesis is exactly a sentence (L_s > 0): then the template gives the
// label, whatever the class of the nearest sentence, with confidence its weight. Among
// several templates heard exactly, the heaviest, then the first (in hypothesis order,
// then template order). Otherwise the sentence gives label and confidence as in DOCKS.
// (Measured on the default bank, docs/speech.md: letting the nearest template win
// whenever it is nearer than every sentence gains 3 points more on unseen speakers, but
// loses 7 points on sentences the teacher had not said in training, and the confidence
// of its wrong answers rises from 0.50 to 0.75.)
#pragma once

#include <string>
#include <vector>

#include "docks.h"
#include "heard_takes.h"
#include "phonemes.h"

namespace irl::speech {

struct Template {
  PhonemeSequence phonemes;  ///< never empty
  int label = 0;
  std::string text;  ///< the first hypothesis that gave it, for the recognition's detail
  int takes = 0;     ///< training takes of this class whose hypotheses gave it
  int others = 0;    ///< training takes of other classes whose hypotheses gave it
  double weight() const { return static_cast<double>(takes) / (takes + others); }
};

/// The templates of the heard takes: every distinct non-empty phoneme string among the
/// first `per_take` hypotheses of each take, once per class that gave it, in the order
/// first heard.
std::vector<Template> make_templates(const std::vector<HeardTake>& takes, int per_take);

struct TemplateMatch {
  int hypothesis = -1;  ///< -1: no hypothesis is a template
  int template_index = -1;
  double confidence = 0;  ///< the template's weight
};

/// The template a hypothesis is exactly, as above.
TemplateMatch exact_template(const std::vector<PhonemeSequence>& hypotheses,
                             const std::vector<Template>& templates);

/// Whether the template gives the label rather than the sentence: one was heard, and no
/// sentence was heard exactly.
inline bool template_wins(const Match& sentence, const TemplateMatch& t) {
  return t.template_index >= 0 && (sentence.sentence < 0 || sentence.distance > 0);
}

}  // namespace irl::speech
