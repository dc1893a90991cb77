// Speech advice by a grammar: the same pocketsphinx decoder restricted to a JSGF
// grammar that accepts exactly the in-domain sentences; the label is the class of the
// sentence decoded, the confidence the decoder's posterior of that hypothesis. The
// alternative to DOCKS' open-vocabulary decoding with phonetic matching.
//
// Parameters: those of speech_docks (nbest is unused), the denoise front end included;
// adapt is none, map or mllr: the grammar's hypotheses are the sentences themselves, so the
// phonetic templates of speech_docks have nothing to add (docs/speech.md, "Adaptation");
// filler_words, a list of words the grammar may hear in any number instead of a sentence
// (then no label: speech outside the sentence list, docs/speech.md, "Saying no").
#include "speech_recognizer.h"

namespace irl::speech_grammar {

static const Descriptor& describe_plugin() {
  static const Descriptor d{
      .api_version = kApiVersion,
      .kind = Kind::recognizer,
      .name = "speech_grammar",
      .version = "1.0.0",
      .doc = "pocketsphinx restricted to a JSGF grammar of the sentence list, posterior confidence",
      .params =
          [] {
            auto p = speech::speech_params();
            p.push_back(text("filler_words", "",
                             "a YAML list of words (filler:) the grammar may hear instead of a "
                             "sentence, any number in a row; heard, no label (\"\": no filler; "
                             "configs/speech/filler_words.yaml)"));
            return p;
          }(),
      .create = [](const CreateArgs& args) -> std::unique_ptr<Plugin> {
        return std::make_unique<speech::SpeechRecognizer>(args, true);
      },
      .trains = false,
      .trains_with = &speech::adapts,  // adapt: none learns nothing
      .inputs = {".wav"}};             // a recording is one WAV file
  return d;
}

IRL_PLUGIN(describe_plugin)

}  // namespace irl::speech_grammar
