// Speech advice by a grammar: the same pocketsphinx decoder restricted to a JSGF
// grammar that accepts exactly the in-domain sentences; the label is the class of the
// sentence decoded, the confidence the decoder's posterior of that hypothesis. The
// alternative to DOCKS' open-vocabulary decoding with phonetic matching.
//
// Parameters: those of speech_docks (nbest is unused), the denoise front end included;
// adapt is none, map or mllr: the grammar's hypotheses are the sentences themselves, so the
// phonetic templates of speech_docks have nothing to add (docs/speech.md, "Adaptation").
#include "speech_recognizer.h"

namespace irl::speech_grammar {

static const Descriptor& describe_plugin() {
  static const Descriptor d{
      .api_version = kApiVersion,
      .kind = Kind::recognizer,
      .name = "speech_grammar",
      .version = "1.0.0",
      .doc = "pocketsphinx restricted to a JSGF grammar of the sentence list, posterior confidence",
      .params = speech::speech_params(),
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
