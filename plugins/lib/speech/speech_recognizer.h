// What both speech plugins do around their decoder: read the WAV, refuse silence
// with a reason, decode, and turn hypotheses into a label and confidence.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "decoder.h"
#include "denoise.h"
#include "docks.h"
#include "irl/environment.h"
#include "irl/recognizer.h"
#include "sentences.h"

namespace irl::speech {

/// The parameters both speech plugins take, the decoder's with `defaults` as defaults.
std::vector<ParamSpec> speech_params(const DecoderSettings& defaults = {});

class SpeechRecognizer : public Recognizer {
 public:
  /// `grammar`: decode with a JSGF grammar of the sentence list instead of the
  /// generic language model, the confidence then being the decoder's posterior.
  SpeechRecognizer(const CreateArgs& args, bool grammar);
  Recognition recognize(const std::filesystem::path& file) override;

  const std::vector<Sentence>& sentences() const { return sentences_; }

 private:
  bool grammar_;
  double silence_rms_;
  bool denoise_;
  DenoiseSettings denoise_settings_;
  std::vector<Sentence> sentences_;
  std::vector<PhonemeSequence> sentence_phonemes_;
  std::unique_ptr<Phonemizer> phonemizer_;
  std::unique_ptr<Decoder> decoder_;
  std::filesystem::path grammar_file_;
};

/// A JSGF grammar accepting exactly the sentences.
std::string jsgf_grammar(const std::vector<Sentence>& sentences);

}  // namespace irl::speech
