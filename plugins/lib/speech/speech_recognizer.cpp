#include "speech_recognizer.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

#include "denoise.h"
#include "filler.h"
#include "heard_takes.h"
#include "irl/file_io.h"
#include "irl/hash.h"
#include "program.h"
#include "speech_stream.h"
#include "wav.h"

namespace irl::speech {

// Measured in docs/speech.md: on the noisy speech bank, with and without.
constexpr bool kDenoiseByDefault = false;
std::vector<ParamSpec> speech_params(const DecoderSettings& defaults, bool templates) {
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
      choice("adapt", adapt_choices(templates), "none",
             templates ? "learn from the training recordings: the decoder's hypotheses of them as "
                         "phonetic templates of their classes, the acoustic model adapted by "
                         "sphinxtrain (MAP or MLLR), or both (docs/speech.md)"
                       : "learn from the training recordings: the acoustic model adapted by "
                         "sphinxtrain (MAP or MLLR; docs/speech.md)"),
      text("adapt_dir", "cache/speech",
           "where what adapt learned is saved and reused (\"\": never saved)")
          .names_output(),
  };
}

std::string jsgf_grammar(const std::vector<Sentence>& sentences,
                         const std::vector<std::string>& filler) {
  std::string g = "#JSGF V1.0;\ngrammar advice;\n";
  g += filler.empty() ? "public <advice> = " : "public <utterance> = <advice> | <filler>;\n<advice> = ";
  for (std::size_t i = 0; i < sentences.size(); ++i) {
    if (i > 0) g += " | ";
    g += fmt::format("{}", fmt::join(split_words(sentences[i].text), " "));
  }
  g += ";\n";
  if (!filler.empty()) g += fmt::format("<filler> = ({})+;\n", fmt::join(filler, " | "));
  return g;
}

SpeechRecognizer::SpeechRecognizer(const CreateArgs& args, bool grammar)
    : name_(grammar ? "speech_grammar" : "speech_docks"),
      params_(args.params),
      grammar_(grammar),
      silence_rms_(args.params.get_real("silence_rms")),
      denoise_(args.params.get_bool("denoise")),
      adapt_(parse_adapt(args.params.get_text("adapt"))),
      adapt_dir_(args.params.get_text("adapt_dir")) {
  denoise_settings_.attenuation_db = args.params.get_real("denoise_attenuation_db");
  denoise_settings_.warmup = static_cast<int>(args.params.get_int("denoise_warmup"));
  denoise_settings_.agc = args.params.get_bool("denoise_agc");
  check(denoise_settings_);
  if (grammar_ && adapt_.templates)
    throw std::invalid_argument(
        "speech_grammar: adapt: templates is speech_docks' (docs/speech.md)");
  const Environment& env = *args.environment;
  for (int a = 0; a < env.num_actions(); ++a) classes_.emplace_back(env.action_name(a));
  sentences_ = load_sentences(find_config_file(args.params.get_text("sentences")), classes_);
  DecoderSettings& settings = settings_;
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
  if (grammar_ && !args.params.get_text("filler_words").empty())
    filler_ = load_filler_words(find_config_file(args.params.get_text("filler_words")), sentences_);
  for (const auto& w : filler_)
    if (!phonemizer_->lookup(w))
      throw std::invalid_argument(fmt::format(
          "{}: the filler word '{}' is not in the decoder's dictionary", name_, w));
  if (grammar_ || adapt_.acoustic) {
    // A grammar, and acoustic adaptation's transcripts, can only hold dictionary words.
    for (const auto& s : sentences_)
      for (const auto& w : split_words(s.text))
        if (!phonemizer_->lookup(w))
          throw std::invalid_argument(fmt::format(
              "{}: the word '{}' of \"{}\" is not in the decoder's dictionary, so {} cannot "
              "contain it",
              name_, w, s.text, grammar_ ? "a grammar" : "a transcript for acoustic adaptation"));
  }
  if (adapt_.acoustic)  // a missing program is said before anything runs
    for (const char* program : {"sphinx_fe", "pocketsphinx_mdef_convert", "bw", "mllr_solve",
                                "mllr_transform", "map_adapt"})
      adaptation_program(program);
  decoder_ = make_decoder(settings);
}

std::unique_ptr<Decoder> SpeechRecognizer::make_decoder(const DecoderSettings& base) const {
  if (!grammar_) return std::make_unique<Decoder>(base);
  DecoderSettings settings = base;
  const std::string g = jsgf_grammar(sentences_, filler_);
  // One file per decoder: several threads create recognisers at once.
  static std::atomic<int> instances{0};
  settings.grammar = std::filesystem::temp_directory_path() /
                     fmt::format("irl-grammar-{:016x}-{}-{}.jsgf", fnv1a(g), getpid(), instances++);
  std::ofstream(settings.grammar) << g;
  struct Remove {
    const std::filesystem::path& file;
    ~Remove() { std::filesystem::remove(file); }
  } remove{settings.grammar};
  return std::make_unique<Decoder>(settings);
}

std::vector<std::int16_t> SpeechRecognizer::samples_heard(const std::filesystem::path& file,
                                                          std::string* reason) const {
  return samples_heard(read_wav(file), reason);
}

std::vector<std::int16_t> SpeechRecognizer::samples_heard(const std::vector<std::int16_t>& samples,
                                                          std::string* reason) const {
  if (samples.empty()) {
    *reason = "empty recording";
    return {};
  }
  const double level = rms(samples);
  if (level < silence_rms_) {
    *reason = fmt::format("silent (RMS {:.1f})", level);
    return {};
  }
  return denoise_ ? denoise(samples, denoise_settings_) : samples;
}

void SpeechRecognizer::train(std::span<const Recording> recordings) {
  if (!adapt_.any()) return;
  namespace fs = std::filesystem;
  // Adaptation learns the sentences of the advice classes; utterances of none (no
  // advice) have no sentence to learn and are left out.
  std::vector<Recording> takes;
  for (const auto& r : recordings)
    if (!r.test && r.label >= 0) takes.push_back(r);
  if (takes.empty())
    throw std::invalid_argument(fmt::format(
        "{}: adapt: {} learns from the training recordings, and there are none (the bank's "
        "train split is empty)",
        name_, params_.get_text("adapt")));
  const std::string name = adaptation_name(name_, params_, takes, classes_);
  const fs::path folder = adapt_dir_.empty() ? fs::path() : adapt_dir_ / name;
  std::error_code ec;
  if (!folder.empty() && fs::exists(folder, ec)) {
    std::string problem;
    if (adaptation_intact(folder, &problem)) return use(folder, true);
    // A damaged folder is never used: learn again and replace it.
    fmt::print(stderr, "{}: unusable saved adaptation ({}); learning again\n", name_, problem);
    fs::remove_all(folder, ec);
  }
  // Learnt beside its final place and renamed into it, so that a reader sees all or none.
  const fs::path scratch = (adapt_dir_.empty() ? fs::temp_directory_path() : adapt_dir_) /
                           ("." + name + "." + temp_suffix());
  struct Remove {
    const fs::path& dir;
    ~Remove() {
      std::error_code ignored;
      fs::remove_all(dir, ignored);
    }
  } remove{scratch};
  fs::create_directories(scratch / "model");
  const std::vector<std::string> files = learn(takes, scratch / "model", scratch / "work");
  seal_adaptation(scratch / "model", files);
  if (folder.empty()) return use(scratch / "model", false);
  fs::rename(scratch / "model", folder, ec);
  // Another process may have saved the same adaptation meanwhile: it is the same.
  if (ec && !fs::exists(folder)) throw std::runtime_error(folder.string() + ": " + ec.message());
  use(folder, false);
}

std::vector<std::string> SpeechRecognizer::learn(std::span<const Recording> takes,
                                                 const std::filesystem::path& model,
                                                 const std::filesystem::path& work) {
  std::vector<std::string> files;
  std::vector<std::vector<std::int16_t>> heard(takes.size());
  std::vector<std::string> reasons(takes.size());
  for (std::size_t i = 0; i < takes.size(); ++i)
    heard[i] = samples_heard(takes[i].file, &reasons[i]);
  std::string transcripts;
  if (adapt_.acoustic) {
    // The transcript of a take: the sentence of its class that a decoder restricted to
    // that class's sentences hears (the bank says the class, not the words).
    DecoderSettings by_class = settings_;
    for (std::size_t c = 0; c < classes_.size(); ++c) {
      std::vector<Sentence> of_class;
      for (const auto& s : sentences_)
        if (s.label == static_cast<int>(c)) of_class.push_back(s);
      if (!of_class.empty()) by_class.grammars.emplace_back(classes_[c], jsgf_grammar(of_class));
    }
    Decoder transcriber(by_class);
    std::vector<AdaptationTake> adaptation;
    for (std::size_t i = 0; i < takes.size(); ++i) {
      const std::string& label = classes_[static_cast<std::size_t>(takes[i].label)];
      std::string said;
      if (!heard[i].empty()) {
        const Hypotheses h = transcriber.decode_with(label, heard[i]);
        if (!h.texts.empty()) said = fmt::format("{}", fmt::join(split_words(h.texts[0]), " "));
      }
      transcripts += fmt::format(
          "{} {} {}\n", label, file_hash(takes[i].file),
          said.empty() ? "(left out: " + (reasons[i].empty() ? "no hypothesis" : reasons[i]) + ")"
                       : said);
      if (!said.empty()) adaptation.push_back({heard[i], said});
    }
    write_file_atomically(model / "transcripts.txt", transcripts);
    files.push_back("transcripts.txt");
    AcousticAdaptation how;
    how.method = *adapt_.acoustic;
    how.model =
        settings_.acoustic_model.empty() ? settings_.model_dir / "en-us" : settings_.acoustic_model;
    how.dictionary = settings_.model_dir / "cmudict-en-us.dict";
    how.dither = settings_.dither;
    how.remove_noise = settings_.remove_noise;
    adapt_acoustic_model(how, adaptation, work, model / "en-us");
    for (const auto& f : adapted_files(how.method)) files.push_back("en-us/" + f);
    DecoderSettings adapted = settings_;
    adapted.acoustic_model = model / "en-us";
    decoder_ = make_decoder(adapted);
  }
  if (adapt_.templates) {
    // What the (adapted) decoder hears of each take.
    std::vector<HeardTake> heard_takes;
    for (std::size_t i = 0; i < takes.size(); ++i) {
      HeardTake t;
      t.label = takes[i].label;
      t.recording = file_hash(takes[i].file);
      if (!heard[i].empty()) t.texts = decoder_->decode(heard[i]).texts;
      for (const auto& text : t.texts) t.phonemes.push_back(phonemizer_->sequence(text));
      heard_takes.push_back(std::move(t));
    }
    write_file_atomically(model / "heard.txt", heard_takes_to_text(heard_takes, classes_));
    files.push_back("heard.txt");
  }
  return files;
}

void SpeechRecognizer::use(const std::filesystem::path& model, bool load_model) {
  if (adapt_.acoustic && load_model) {
    DecoderSettings adapted = settings_;
    adapted.acoustic_model = model / "en-us";
    decoder_ = make_decoder(adapted);
  }
  if (adapt_.templates) {
    const std::filesystem::path file = model / "heard.txt";
    templates_ = make_templates(heard_takes_from_text(read_file(file), file.string(), classes_),
                                settings_.nbest);
  }
}

Recognition SpeechRecognizer::recognize(const std::filesystem::path& file) {
  std::string reason;
  const std::vector<std::int16_t> samples = samples_heard(file, &reason);
  if (samples.empty()) return {{kNoLabel, 0.0}, reason};
  return answer(decoder_->decode(samples));
}

std::unique_ptr<RecognizerStream> SpeechRecognizer::stream() {
  return std::make_unique<SpeechStream>(*this);
}

std::vector<Chunk> SpeechRecognizer::replay(const std::filesystem::path& file) {
  const std::vector<std::int16_t> samples = read_wav(file);
  constexpr std::size_t kBlock = kSampleRate / 50;  // 20 ms
  std::vector<Chunk> chunks;
  for (std::size_t i = 0; i < samples.size(); i += kBlock) {
    Chunk c{static_cast<double>(i) / kSampleRate, chunk_kind::audio, {}};
    c.values.assign(samples.begin() + static_cast<std::ptrdiff_t>(i),
                    samples.begin() + static_cast<std::ptrdiff_t>(std::min(samples.size(), i + kBlock)));
    chunks.push_back(std::move(c));
  }
  return chunks;
}

void SpeechRecognizer::begin_utterance() {
  if (!denoise_) decoder_->begin();
}

void SpeechRecognizer::hear(std::span<const std::int16_t> block) {
  if (!denoise_) decoder_->process(block);
}

Recognition SpeechRecognizer::end_utterance(const std::vector<std::int16_t>& utterance) {
  std::string reason;
  const std::vector<std::int16_t> samples = samples_heard(utterance, &reason);
  if (denoise_ || samples.empty()) {
    decoder_->end();  // what was searched on the way (nothing with denoise) is dropped
    if (samples.empty()) return {{kNoLabel, 0.0}, reason};
    return answer(decoder_->decode(samples));
  }
  return answer(decoder_->end());
}

Recognition SpeechRecognizer::answer(const Hypotheses& h) const {
  if (h.texts.empty()) return {{kNoLabel, 0.0}, "no hypothesis"};
  std::vector<PhonemeSequence> heard;
  for (const auto& t : h.texts) heard.push_back(phonemizer_->sequence(t));
  const Match m = best_match(heard, sentence_phonemes_);
  const Sentence& s = sentences_[static_cast<std::size_t>(m.sentence)];
  const std::string& said = h.texts[static_cast<std::size_t>(m.hypothesis)];
  if (!filler_.empty() && fmt::format("{}", fmt::join(split_words(said), " ")) !=
                              fmt::format("{}", fmt::join(split_words(s.text), " ")))
    return {{kNoLabel, 0.0}, fmt::format("\"{}\": filler, no sentence", said)};
  if (grammar_) {
    return {{s.label, std::clamp(h.posterior, 0.0, 1.0)},
            fmt::format("\"{}\" (posterior {:.3f})", said, h.posterior)};
  }
  if (const TemplateMatch t = exact_template(heard, templates_); template_wins(m, t)) {
    const Template& x = templates_[static_cast<std::size_t>(t.template_index)];
    return {{x.label, t.confidence},
            fmt::format("\"{}\" = template \"{}\" of {} (heard for it in {} of {} takes)",
                        h.texts[static_cast<std::size_t>(t.hypothesis)], x.text,
                        classes_[static_cast<std::size_t>(x.label)], x.takes, x.takes + x.others)};
  }
  return {{s.label, m.confidence}, fmt::format("\"{}\" ~ \"{}\" (L={})", said, s.text, m.distance)};
}

}  // namespace irl::speech
