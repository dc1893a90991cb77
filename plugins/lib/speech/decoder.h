// The offline speech recogniser: pocketsphinx 0.8+5prealpha (the old API) with the
// en-us acoustic model, decoding 16 kHz audio either against the generic trigram
// language model (keeping the N best hypotheses) or against a JSGF grammar (with the
// posterior of the best hypothesis). The model is loaded once, when the decoder is
// created; one decoder serves one thread.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

struct ps_decoder_s;
struct cmd_ln_s;

namespace irl::speech {

struct DecoderSettings {
  std::filesystem::path model_dir = "/usr/share/pocketsphinx/model/en-us";
  std::filesystem::path grammar;  ///< a JSGF file; empty: the generic language model
  /// The acoustic model folder (-hmm); empty: model_dir/en-us. An adapted model
  /// (acoustic_adaptation.h) is a folder of its own beside the dictionary's.
  std::filesystem::path acoustic_model;
  /// Named JSGF grammars (name, text) in place of the language model and `grammar`,
  /// each searched by Decoder::decode_with (acoustic adaptation's transcripts).
  std::vector<std::pair<std::string, std::string>> grammars;
  int nbest = 10;
  bool dither =
      false;  ///< add 1/2-bit noise (pocketsphinx -dither): digital silence has no spectrum
  bool remove_noise = true;  ///< pocketsphinx's noise tracking (-remove_noise)
  // The search's pruning and the acoustic model's cost (docs/speech.md, "Decoding speed"):
  double beam = 1e-48;   ///< -beam: HMMs kept within this ratio of the best
  double wbeam = 7e-29;  ///< -wbeam: word exits kept within this ratio
  double pbeam = 1e-48;  ///< -pbeam: phone transitions kept within this ratio
  int ds = 1;            ///< -ds: acoustic scores computed every ds-th frame
  int topn = 4;          ///< -topn: Gaussians scored per codebook
  int pl_window = 5;     ///< -pl_window: phone lookahead frames (0: off)
  bool fwdflat = true;   ///< -fwdflat: the second, flat-lexicon pass (language model only)
  int maxhmmpf = 30000;  ///< -maxhmmpf: at most this many active HMMs a frame (-1: no cap)
  /// -maxwpf: at most this many word exits a frame (-1: no cap; language model only)
  int maxwpf = -1;
  /// -lpbeam: words' last phones kept within this ratio (language model only)
  double lpbeam = 1e-40;
};

struct Hypotheses {
  std::vector<std::string> texts;  ///< the 1-best first, then the N-best, without duplicates
  double posterior = 0;            ///< of the best hypothesis (grammar mode)
};

class Decoder final {
 public:
  explicit Decoder(const DecoderSettings& settings);
  ~Decoder();
  Decoder(const Decoder&) = delete;
  Decoder& operator=(const Decoder&) = delete;

  /// One recording decoded whole (its own cepstral mean).
  Hypotheses decode(const std::vector<std::int16_t>& samples);

  /// An utterance decoded as it is spoken: begin(), process() for each block as it
  /// comes (searched at once, with a running cepstral mean), end() for the hypotheses:
  /// only the last block's search and the N-best list are left to do at the end.
  /// begin() during an utterance drops it; end() outside one gives no hypotheses.
  void begin();
  void process(std::span<const std::int16_t> samples);
  Hypotheses end();

  /// decode() with the grammar `name` of DecoderSettings::grammars.
  Hypotheses decode_with(const std::string& name, const std::vector<std::int16_t>& samples);

  /// A numeric option as the decoder holds it ("-ds", "-beam"), to check the settings.
  double option(const char* name) const;

 private:
  DecoderSettings settings_;
  cmd_ln_s* config_ = nullptr;
  ps_decoder_s* decoder_ = nullptr;
  bool in_utterance_ = false;
};

/// A hypothesis without fillers (<sil>, [noise]) and pronunciation variants (word(2)).
std::string clean_hypothesis(const std::string& text);

/// The decoder's hypotheses as Hypotheses::texts holds them: cleaned (clean_hypothesis),
/// the empty and the repeated ones dropped, in the order given, the 1-best `best` (may be
/// empty) first, at most `n`. `next` gives the N-best list's entries one by one
/// (std::nullopt at its end); the list repeats hypotheses that differ only in fillers and
/// timing, so it is read until n distinct ones or at most 10 n entries.
std::vector<std::string> merge_hypotheses(const std::string& best, int n,
                                          const std::function<std::optional<std::string>()>& next);

}  // namespace irl::speech
