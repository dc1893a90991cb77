// What both speech plugins do around their decoder: read the WAV, refuse silence
// with a reason, decode, and turn hypotheses into a label and confidence; and, with
// `adapt` other than none, learn from the training recordings (adaptation.h).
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

  const std::vector<Sentence>& sentences() const { return sentences_; }
  /// The templates learned by `adapt: templates` (none before train()).
  const std::vector<Template>& templates() const { return templates_; }

 private:
  /// The samples the decoder hears, or why there are none ("silent (RMS 3.2)").
  std::vector<std::int16_t> samples_heard(const std::filesystem::path& file,
                                          std::string* reason) const;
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
  DecoderSettings settings_;
  std::unique_ptr<Phonemizer> phonemizer_;
  std::unique_ptr<Decoder> decoder_;
};

/// A JSGF grammar accepting exactly the sentences.
std::string jsgf_grammar(const std::vector<Sentence>& sentences);

}  // namespace irl::speech
