// What both speech plugins do around their decoder: read the WAV, refuse silence
// with a reason, decode, and turn hypotheses into a label and confidence; and, with
// `adapt` other than none, learn from the training recordings (adaptation.h). Live,
// an utterance is decoded while it is spoken (speech_stream.h).
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "adaptation.h"
#include "decoder.h"
#include "denoise.h"
#include "docks.h"
#include "irl/environment.h"
#include "irl/recognizer.h"
#include "sentences.h"
#include "teacher_templates.h"

namespace irl::speech {

/// The parameters both speech plugins take, the decoder's with `defaults` as defaults;
/// `templates`: whether `adapt` offers the phonetic templates (speech_docks).
std::vector<ParamSpec> speech_params(const DecoderSettings& defaults = {}, bool templates = false);

class SpeechRecognizer : public Recognizer {
 public:
  /// `grammar`: decode with a JSGF grammar of the sentence list instead of the
  /// generic language model, the confidence then being the decoder's posterior.
  SpeechRecognizer(const CreateArgs& args, bool grammar);
  /// With `adapt` none: nothing. Otherwise learns from the training recordings, or reads
  /// what it learned from them before (adaptation.h).
  void train(std::span<const Recording> recordings) override;
  Recognition recognize(const std::filesystem::path& file) override;
  /// Live: the page's audio decoded while the person speaks (speech_stream.h).
  std::unique_ptr<RecognizerStream> stream() override;
  /// A WAV as the page's microphone sends it: blocks of 20 ms.
  std::vector<Chunk> replay(const std::filesystem::path& file) override;

  /// An utterance heard as it is spoken (what the stream uses): begin_utterance(),
  /// hear() each block as it comes, end_utterance() with all its samples. The decoder
  /// searches each block at once, so only the last block's search and the N-best list
  /// are left for the end. With `denoise` on, nothing is decoded before the end (the
  /// suppressor estimates the noise over the whole utterance first), and the end decodes
  /// the utterance as recognize() does.
  void begin_utterance();
  void hear(std::span<const std::int16_t> block);
  Recognition end_utterance(const std::vector<std::int16_t>& utterance);

  const std::vector<Sentence>& sentences() const { return sentences_; }
  /// The templates learned by `adapt: templates` (none before train()).
  const std::vector<Template>& templates() const { return templates_; }

 private:
  /// The samples the decoder hears, or why there are none ("silent (RMS 3.2)").
  std::vector<std::int16_t> samples_heard(const std::filesystem::path& file,
                                          std::string* reason) const;
  std::vector<std::int16_t> samples_heard(const std::vector<std::int16_t>& samples,
                                          std::string* reason) const;
  /// The label and confidence of the decoder's hypotheses.
  Recognition answer(const Hypotheses& h) const;
  /// A decoder of `settings` (speech_grammar's grammar file written for it, then removed).
  std::unique_ptr<Decoder> make_decoder(const DecoderSettings& settings) const;
  /// Learns from the takes into the empty folder `model`, working in `work`; the list of
  /// files made, for seal_adaptation().
  std::vector<std::string> learn(std::span<const Recording> takes,
                                 const std::filesystem::path& model,
                                 const std::filesystem::path& work);
  /// Uses what a folder made by learn() holds; `load_model`: the adapted acoustic model
  /// too (learn() has loaded the one it made).
  void use(const std::filesystem::path& model, bool load_model);

  std::string name_;
  Params params_;
  bool grammar_;
  double silence_rms_;
  bool denoise_;
  DenoiseSettings denoise_settings_;
  AdaptMethod adapt_;
  std::filesystem::path adapt_dir_;
  std::vector<std::string> classes_;
  std::vector<Sentence> sentences_;
  std::vector<PhonemeSequence> sentence_phonemes_;
  std::vector<Template> templates_;
  std::vector<std::string> filler_;  ///< speech_grammar's filler words (none: off)
  DecoderSettings settings_;
  std::unique_ptr<Phonemizer> phonemizer_;
  std::unique_ptr<Decoder> decoder_;
};

/// A JSGF grammar accepting exactly the sentences, or with `filler` words also any
/// sequence of those (an utterance that is no sentence).
std::string jsgf_grammar(const std::vector<Sentence>& sentences,
                         const std::vector<std::string>& filler = {});

}  // namespace irl::speech
