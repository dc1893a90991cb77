// Speech advice after DOCKS (Twiefel et al. 2014), as in Cruz, Parisi and Wermter
// (IJCNN 2018), docs/method.md section 3: pocketsphinx decodes the utterance with the generic
// en-us language model, its 10 best hypotheses and the in-domain sentences are turned
// into ARPAbet phonemes (CMU dictionary; espeak-ng for unknown words), and the
// sentence nearest to any hypothesis by phoneme Levenshtein distance L gives the
// label, with confidence max(0, 1 - L / |s|).
//
// Parameters: sentences (configs/speech/sentences.yaml), model_dir (Debian's en-us
// model), nbest (10), silence_rms (30: quieter recordings get confidence 0), dither,
// remove_noise, and the noise-suppression front end: denoise (speexdsp's preprocessor on
// the samples before decoding), denoise_attenuation_db (15, in [1, 60]),
// denoise_warmup (1 pass, in [0, 4]), denoise_agc (false); docs/speech.md; pocketsphinx's
// search settings, with narrower beams than pocketsphinx's own defaults; and adapt (none,
// templates, map, mllr, map+templates: what it learns from the training recordings) with
// adapt_dir (cache/speech, where that is kept; adaptation.h, docs/speech.md).
#include "speech_recognizer.h"

namespace irl::speech_docks {

/// From `tools/speech_speed` on the default bank (docs/speech.md, "Decoding speed"):
/// pocketsphinx's beams, without the second, flat-lexicon pass, and at most 500 active
/// HMMs a frame.
/// Capping the HMMs prunes by rank where the beams prune by score: it decodes at about
/// a fifteenth of real time per core, with more utterances right than pocketsphinx's
/// defaults (which decode at over half of real time).
speech::DecoderSettings decoder_defaults() {
  speech::DecoderSettings s;
  s.fwdflat = false;
  s.maxhmmpf = 500;
  return s;
}

static const Descriptor& describe_plugin() {
  static const Descriptor d{
      .api_version = kApiVersion,
      .kind = Kind::recognizer,
      .name = "speech_docks",
      .version = "1.0.0",
      .doc =
          "pocketsphinx 10-best with DOCKS phonetic matching to a sentence list (Twiefel et al. "
          "2014)",
      .params = speech::speech_params(decoder_defaults(), true),
      .create = [](const CreateArgs& args) -> std::unique_ptr<Plugin> {
        return std::make_unique<speech::SpeechRecognizer>(args, false);
      },
      .trains = false,
      .trains_with = &speech::adapts,  // adapt: none learns nothing
      .inputs = {".wav"}};             // a recording is one WAV file
  return d;
}

IRL_PLUGIN(describe_plugin)

}  // namespace irl::speech_docks
