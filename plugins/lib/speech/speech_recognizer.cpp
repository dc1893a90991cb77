#include "speech_recognizer.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

#include "denoise.h"
#include "irl/hash.h"
#include "wav.h"

namespace irl::speech {

// Measured in docs/speech.md: on the noisy speech bank, with and without.
constexpr bool kDenoiseByDefault = false;
std::vector<ParamSpec> speech_params(const DecoderSettings& defaults) {
  return {
      text("sentences", "configs/speech/sentences.yaml", "the in-domain sentence list"),
      text("model_dir", defaults.model_dir.string(),
           "pocketsphinx's en-us model: acoustic model, language model, CMU dictionary"),
      integer("nbest", 10, "hypotheses kept from the decoder").at_least(1).at_most(100),
      real("silence_rms", 30, "recordings quieter than this RMS get confidence 0").at_least(0),
      boolean("dither", false, "add 1/2-bit noise before decoding (pocketsphinx -dither)"),
      boolean("remove_noise", true, "pocketsphinx's noise tracking (-remove_noise)"),
      real("beam", defaults.beam, "pocketsphinx -beam: HMMs kept within this ratio of the best")
          .above(0)
          .at_most(1),
      real("wbeam", defaults.wbeam, "pocketsphinx -wbeam: word exits kept within this ratio")
          .above(0)
          .at_most(1),
      real("pbeam", defaults.pbeam, "pocketsphinx -pbeam: phone transitions kept within this ratio")
          .above(0)
          .at_most(1),
      integer("ds", defaults.ds, "pocketsphinx -ds: acoustic scores every ds-th frame")
          .at_least(1)
          .at_most(4),
      integer("topn", defaults.topn, "pocketsphinx -topn: Gaussians scored per codebook")
          .at_least(1)
          .at_most(64),
      integer("pl_window", defaults.pl_window,
              "pocketsphinx -pl_window: phone lookahead frames, 0 for none (language model only)")
          .at_least(0)
          .at_most(25),
      boolean("fwdflat", defaults.fwdflat,
              "pocketsphinx -fwdflat: the second, flat-lexicon search pass (language model only)"),
      integer("maxhmmpf", std::max(0, defaults.maxhmmpf),
              "pocketsphinx -maxhmmpf: at most this many active HMMs a frame, 0 for no cap")
          .at_least(0)
          .at_most(1000000),
      integer("maxwpf", std::max(0, defaults.maxwpf),
              "pocketsphinx -maxwpf: at most this many word exits a frame, 0 for no cap "
              "(language model only)")
          .at_least(0)
          .at_most(100000),
      real("lpbeam", defaults.lpbeam,
           "pocketsphinx -lpbeam: words' last phones kept within this ratio of the best "
           "(language model only)")
          .above(0)
          .at_most(1),
      boolean("denoise", kDenoiseByDefault,
              "speexdsp's noise suppression on the 16 kHz samples before decoding "
              "(docs/speech.md)"),
      real("denoise_attenuation_db", 15,
           "denoise: the most the noise is attenuated by, in dB (speexdsp's NOISE_SUPPRESS)")
          .at_least(1)
          .at_most(60),
      integer("denoise_warmup", 1,
              "denoise: passes over the recording to estimate the noise before the pass "
              "that is decoded")
          .at_least(0)
          .at_most(4),
      boolean("denoise_agc", false, "denoise: speexdsp's automatic gain control as well"),
  };
}

std::string jsgf_grammar(const std::vector<Sentence>& sentences) {
  std::string g = "#JSGF V1.0;\ngrammar advice;\npublic <advice> = ";
  for (std::size_t i = 0; i < sentences.size(); ++i) {
    if (i > 0) g += " | ";
    g += fmt::format("{}", fmt::join(split_words(sentences[i].text), " "));
  }
  return g + ";\n";
}

SpeechRecognizer::SpeechRecognizer(const CreateArgs& args, bool grammar)
    : grammar_(grammar),
      silence_rms_(args.params.get_real("silence_rms")),
      denoise_(args.params.get_bool("denoise")) {
  denoise_settings_.attenuation_db = args.params.get_real("denoise_attenuation_db");
  denoise_settings_.warmup = static_cast<int>(args.params.get_int("denoise_warmup"));
  denoise_settings_.agc = args.params.get_bool("denoise_agc");
  check(denoise_settings_);
  const Environment& env = *args.environment;
  std::vector<std::string> classes;
  for (int a = 0; a < env.num_actions(); ++a) classes.emplace_back(env.action_name(a));
  sentences_ = load_sentences(find_config_file(args.params.get_text("sentences")), classes);
  DecoderSettings settings;
  settings.model_dir = args.params.get_text("model_dir");
  settings.nbest = static_cast<int>(args.params.get_int("nbest"));
  settings.dither = args.params.get_bool("dither");
  settings.remove_noise = args.params.get_bool("remove_noise");
  settings.beam = args.params.get_real("beam");
  settings.wbeam = args.params.get_real("wbeam");
  settings.pbeam = args.params.get_real("pbeam");
  settings.ds = static_cast<int>(args.params.get_int("ds"));
  settings.topn = static_cast<int>(args.params.get_int("topn"));
  settings.pl_window = static_cast<int>(args.params.get_int("pl_window"));
  settings.fwdflat = args.params.get_bool("fwdflat");
  // 0 is "no cap" here, -1 to pocketsphinx (whose 0 would keep nothing).
  const auto cap = [&](const char* key) {
    const int n = static_cast<int>(args.params.get_int(key));
    return n == 0 ? -1 : n;
  };
  settings.maxhmmpf = cap("maxhmmpf");
  settings.maxwpf = cap("maxwpf");
  settings.lpbeam = args.params.get_real("lpbeam");

  phonemizer_ = std::make_unique<Phonemizer>(settings.model_dir / "cmudict-en-us.dict");
  for (const auto& s : sentences_) sentence_phonemes_.push_back(phonemizer_->sequence(s.text));
  if (grammar_) {
    for (const auto& s : sentences_)
      for (const auto& w : split_words(s.text))
        if (!phonemizer_->lookup(w))
          throw std::invalid_argument(fmt::format(
              "speech_grammar: the word '{}' of \"{}\" is not in the decoder's dictionary, so "
              "a grammar cannot contain it",
              w, s.text));
    const std::string g = jsgf_grammar(sentences_);
    // One file per instance: several threads create recognisers at once.
    static std::atomic<int> instances{0};
    grammar_file_ = std::filesystem::temp_directory_path() /
                    fmt::format("irl-grammar-{:016x}-{}-{}.jsgf", fnv1a(g), getpid(), instances++);

    std::ofstream(grammar_file_) << g;
    settings.grammar = grammar_file_;
  }
  decoder_ = std::make_unique<Decoder>(settings);
  if (grammar_) std::filesystem::remove(grammar_file_);
}

Recognition SpeechRecognizer::recognize(const std::filesystem::path& file) {
  const std::vector<std::int16_t> samples = read_wav(file);
  if (samples.empty()) return {{kNoLabel, 0.0}, "empty recording"};
  const double level = rms(samples);
  if (level < silence_rms_) return {{kNoLabel, 0.0}, fmt::format("silent (RMS {:.1f})", level)};
  const Hypotheses h = decoder_->decode(denoise_ ? denoise(samples, denoise_settings_) : samples);
  if (h.texts.empty()) return {{kNoLabel, 0.0}, "no hypothesis"};
  std::vector<PhonemeSequence> heard;
  for (const auto& t : h.texts) heard.push_back(phonemizer_->sequence(t));
  const Match m = best_match(heard, sentence_phonemes_);
  const Sentence& s = sentences_[static_cast<std::size_t>(m.sentence)];
  const std::string& said = h.texts[static_cast<std::size_t>(m.hypothesis)];
  if (grammar_) {
    return {{s.label, std::clamp(h.posterior, 0.0, 1.0)},
            fmt::format("\"{}\" (posterior {:.3f})", said, h.posterior)};
  }
  return {{s.label, m.confidence}, fmt::format("\"{}\" ~ \"{}\" (L={})", said, s.text, m.distance)};
}

}  // namespace irl::speech
