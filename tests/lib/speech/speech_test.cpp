// The speech recognisers' parts: phoneme edit distances, the CMU dictionary and the
// espeak-ng fallback, the DOCKS rule and its confidence, the WAV reader's refusals,
// the sentence list, the decoder's hypothesis cleaning and the denoise front end.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <optional>
#include <random>

#include "decoder.h"
#include "denoise.h"
#include "docks.h"
#include "filler.h"
#include "irl/edit_distance.h"
#include "phonemes.h"
#include "sentences.h"
#include "speech_recognizer.h"
#include "test_support.h"
#include "wav.h"

namespace irl::speech {
namespace {

namespace fs = std::filesystem;

// The pocketsphinx model where the recognisers look for it by default (the decoder's
// default model_dir, also the plugins' default): tests that need it skip without it.
const fs::path kModelDir = DecoderSettings{}.model_dir;
const fs::path kDictionary = kModelDir / "cmudict-en-us.dict";

#define SKIP_WITHOUT_MODEL()                                                       \
  if (!fs::is_regular_file(kDictionary) || !fs::is_directory(kModelDir / "en-us")) \
  GTEST_SKIP() << "no pocketsphinx en-us model in " << kModelDir                   \
               << " (install pocketsphinx-en-us, tools/install-deps.sh)"

const Phonemizer& dictionary() {
  static const Phonemizer p(kDictionary);
  return p;
}

/// Whether espeak-ng and its data can be used here, as the phonemiser uses them.
bool espeak_available() {
  try {
    Phonemizer::espeak_phonemes("left");
    return true;
  } catch (const std::runtime_error&) {
    return false;
  }
}

using Phonemes = std::vector<std::string>;

TEST(EditDistance, OnPhonemeSequences) {
  const Phonemes left{"L", "EH", "F", "T"}, lift{"L", "IH", "F", "T"}, right{"R", "AY", "T"};
  EXPECT_EQ(edit_distance(left, left), 0u);
  EXPECT_EQ(edit_distance(left, lift), 1u);         // one substitution
  EXPECT_EQ(edit_distance(left, right), 3u);        // R/L, AY/EH, delete F
  EXPECT_EQ(edit_distance(Phonemes{}, right), 3u);  // three insertions
  EXPECT_EQ(edit_distance(right, Phonemes{}), 3u);
  EXPECT_EQ(edit_distance(std::string("kitten"), std::string("sitting")), 3u);
}

TEST(Phonemizer, DictionaryWords) {
  SKIP_WITHOUT_MODEL();
  EXPECT_GT(dictionary().size(), 100000u);
  EXPECT_EQ(dictionary().phonemes("go left"), (Phonemes{"G", "OW", "L", "EH", "F", "T"}));
  EXPECT_EQ(dictionary().phonemes("Sponge!"), (Phonemes{"S", "P", "AH", "N", "JH"}));
  EXPECT_FALSE(dictionary().lookup("zorblaxian"));
}

TEST(Phonemizer, EspeakFallbackMapsToArpabet) {
  EXPECT_EQ(Phonemizer::espeak_to_arpabet("sp'VndZ"), (Phonemes{"S", "P", "AH", "N", "JH"}));
  EXPECT_EQ(Phonemizer::espeak_to_arpabet("w'aIp"), (Phonemes{"W", "AY", "P"}));
  EXPECT_EQ(Phonemizer::espeak_to_arpabet("h'oUm"), (Phonemes{"HH", "OW", "M"}));
  EXPECT_EQ(Phonemizer::espeak_to_arpabet("gr'aasp"), (Phonemes{"G", "R", "AE", "S", "P"}));
  SKIP_WITHOUT_MODEL();
  if (!espeak_available())
    GTEST_SKIP() << "espeak-ng cannot be initialised here (is espeak-ng-data installed?)";
  // A word the dictionary does not know goes through espeak-ng's phonemiser.
  const Phonemes made_up = dictionary().phonemes("zorblaxian");
  EXPECT_GE(made_up.size(), 6u);
  EXPECT_EQ(made_up.front(), "Z");
  // espeak-ng agrees with the dictionary on a plain word.
  EXPECT_EQ(Phonemizer::espeak_phonemes("left"), (Phonemes{"L", "EH", "F", "T"}));
}

TEST(Docks, ConfidenceFormula) {
  EXPECT_DOUBLE_EQ(docks_confidence(0, 6), 1.0);
  EXPECT_DOUBLE_EQ(docks_confidence(2, 8), 0.75);
  EXPECT_DOUBLE_EQ(docks_confidence(8, 8), 0.0);
  EXPECT_DOUBLE_EQ(docks_confidence(12, 8), 0.0);  // clipped at 0
  EXPECT_DOUBLE_EQ(docks_confidence(1, 0), 0.0);
}

TEST(Docks, SmallestDistanceOverAllPairsWins) {
  SKIP_WITHOUT_MODEL();
  const auto& d = dictionary();
  const std::vector<PhonemeSequence> sentences{d.sequence("go left"), d.sequence("go right"),
                                               d.sequence("please go home")};
  const std::vector<PhonemeSequence> heard{d.sequence("the only"), d.sequence("go lift")};
  const Match m = best_match(heard, sentences);
  EXPECT_EQ(m.hypothesis, 1);
  EXPECT_EQ(m.sentence, 0);
  EXPECT_EQ(m.distance, 1u);
  EXPECT_DOUBLE_EQ(m.confidence, 1.0 - 1.0 / 6.0);
  EXPECT_EQ(best_match({}, sentences).sentence, -1);
}

TEST(Docks, TiesGoToTheFirstPairAndConfidenceDividesBySentenceLength) {
  // Phonemes as plain numbers: s0 has 3, s1 has 5; h0 (4 long) is at distance 2 from
  // both, h1 (7 long) at distance 2 from s1. The paper's rule keeps the first pair of
  // smallest distance, (h0, s0), whose confidence is 1 - 2/|s0| = 1/3 (not 1 - 2/|h0|
  // = 1/2; DOCKS' Java rule, max 1 - L/|s|, would pick s1 with 0.6).
  const std::vector<PhonemeSequence> sentences{{1, 2, 9}, {1, 2, 9, 4, 5}};
  const std::vector<PhonemeSequence> heard{{1, 2, 7, 4}, {1, 2, 9, 4, 5, 6, 7}};
  ASSERT_EQ(edit_distance(heard[0], sentences[0]), 2u);
  ASSERT_EQ(edit_distance(heard[0], sentences[1]), 2u);
  ASSERT_EQ(edit_distance(heard[1], sentences[1]), 2u);
  const Match m = best_match(heard, sentences);
  EXPECT_EQ(m.hypothesis, 0);
  EXPECT_EQ(m.sentence, 0);
  EXPECT_EQ(m.distance, 2u);
  EXPECT_DOUBLE_EQ(m.confidence, 1.0 / 3.0);
  // h1 alone: s1 is nearest, confidence 1 - 2/5 (not 1 - 2/7).
  const Match later = best_match({heard[1]}, sentences);
  EXPECT_EQ(later.sentence, 1);
  EXPECT_DOUBLE_EQ(later.confidence, 0.6);
}

std::string wav_bytes(int rate, int channels, int bits, int format, std::size_t samples,
                      std::int64_t data_size_override = -1) {
  const std::uint32_t data = static_cast<std::uint32_t>(samples * channels * bits / 8);
  std::string b = "RIFF";
  auto u32 = [&](std::uint32_t v) {
    for (int i = 0; i < 4; ++i) b += static_cast<char>((v >> (8 * i)) & 0xff);
  };
  auto u16 = [&](std::uint16_t v) {
    b += static_cast<char>(v & 0xff);
    b += static_cast<char>(v >> 8);
  };
  u32(36 + data);
  b += "WAVEfmt ";
  u32(16);
  u16(static_cast<std::uint16_t>(format));
  u16(static_cast<std::uint16_t>(channels));
  u32(static_cast<std::uint32_t>(rate));
  u32(static_cast<std::uint32_t>(rate * channels * bits / 8));
  u16(static_cast<std::uint16_t>(channels * bits / 8));
  u16(static_cast<std::uint16_t>(bits));
  b += "data";
  u32(data_size_override >= 0 ? static_cast<std::uint32_t>(data_size_override) : data);
  for (std::size_t i = 0; i < samples * channels * bits / 8; ++i)
    b += static_cast<char>(i * 7 % 251);
  return b;
}

std::string wav_error(const std::string& bytes) {
  const auto dir = test::temp_dir("wav");
  test::write_file(dir / "x.wav", bytes);
  try {
    read_wav(dir / "x.wav");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Wav, ReadsSixteenKilohertzMonoPcm) {
  const auto dir = test::temp_dir("wav-good");
  test::write_file(dir / "ok.wav", wav_bytes(16000, 1, 16, 1, 1600));
  EXPECT_EQ(read_wav(dir / "ok.wav").size(), 1600u);
  test::write_file(dir / "empty.wav", wav_bytes(16000, 1, 16, 1, 0));
  EXPECT_TRUE(read_wav(dir / "empty.wav").empty());
}

TEST(Wav, RefusesEverythingElseSayingWhatItFound) {
  EXPECT_NE(wav_error(wav_bytes(8000, 1, 16, 1, 100)).find("8000 Hz, expected 16000 Hz"),
            std::string::npos);
  EXPECT_NE(wav_error(wav_bytes(16000, 2, 16, 1, 100)).find("2 channels, expected mono"),
            std::string::npos);
  EXPECT_NE(wav_error(wav_bytes(16000, 1, 8, 1, 100)).find("8-bit samples, expected 16-bit"),
            std::string::npos);
  EXPECT_NE(wav_error(wav_bytes(16000, 1, 32, 3, 100)).find("audio format 3, expected PCM"),
            std::string::npos);
  EXPECT_NE(wav_error(wav_bytes(16000, 1, 16, 1, 100, 100000)).find("truncated"),
            std::string::npos);
  EXPECT_NE(wav_error("ID3 this is an mp3").find("not a WAV file"), std::string::npos);
  EXPECT_NE(wav_error("").find("not a WAV file"), std::string::npos);
  EXPECT_NE(wav_error(wav_bytes(16000, 1, 16, 1, 100).substr(0, 30)).find("truncated format chunk"),
            std::string::npos);
  // An unknown chunk announcing nearly 4 GB: an error, not an endless loop.
  std::string huge = wav_bytes(16000, 1, 16, 1, 10);
  huge.insert(12, std::string("LIST\xf8\xff\xff\xff", 8));
  EXPECT_NE(wav_error(huge).find("truncated: a 'LIST' chunk announces 4294967288 bytes"),
            std::string::npos)
      << wav_error(huge);

  try {
    read_wav("/nonexistent/x.wav");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
}

TEST(Sentences, ReadsTheListAndRefusesBadOnes) {
  const std::vector<std::string> classes{"go_left", "go_right"};
  const auto dir = test::temp_dir("sentences");
  test::write_file(dir / "good.yaml", "go_left: [go left, to the left]\ngo_right: [go right]\n");
  const auto s = load_sentences(dir / "good.yaml", classes);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[2].text, "go right");
  EXPECT_EQ(s[2].label, 1);
  auto error = [&](const std::string& text) {
    test::write_file(dir / "bad.yaml", text);
    try {
      load_sentences(dir / "bad.yaml", classes);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("go_up: [go up]\n").find("bad.yaml:1:1: 'go_up' is no advice class"),
            std::string::npos);
  EXPECT_NE(error("go_left: []\n").find("'go_left' needs a non-empty list"), std::string::npos);
  EXPECT_NE(error("{}\n").find("the sentence list is empty"), std::string::npos);
  EXPECT_NE(error("go_left: [a\n").find("malformed YAML"), std::string::npos);
  EXPECT_NE(error("- a\n").find("must map advice classes"), std::string::npos);
}

// speech_grammar's filler: the words of the list that are no advice sentence's, once
// each, lower case; in the grammar an alternative to the sentences, any number in a row.
TEST(Filler, DropsTheSentencesWordsAndBecomesAGrammarAlternative) {
  const auto dir = test::temp_dir("filler");
  const std::vector<Sentence> sentences{{"go left", 0}, {"take it", 1}};
  test::write_file(dir / "f.yaml", "filler: [The, it, of, the, go, I]\n");
  const auto words = load_filler_words(dir / "f.yaml", sentences);
  EXPECT_EQ(words, (std::vector<std::string>{"the", "of", "i"}));
  EXPECT_EQ(jsgf_grammar(sentences, words),
            "#JSGF V1.0;\ngrammar advice;\npublic <utterance> = <advice> | <filler>;\n"
            "<advice> = go left | take it;\n<filler> = (the | of | i)+;\n");
  EXPECT_EQ(jsgf_grammar(sentences), "#JSGF V1.0;\ngrammar advice;\npublic <advice> = go left | take it;\n");
  auto error = [&](const std::string& text) {
    test::write_file(dir / "bad.yaml", text);
    try {
      load_filler_words(dir / "bad.yaml", sentences);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("words: [a]\n").find("bad.yaml:1:1: expected 'filler:'"), std::string::npos);
  EXPECT_NE(error("filler: [a, \"b c\"]\n").find("bad.yaml:1:13: 'b c' is no word"), std::string::npos);
  EXPECT_NE(error("filler: [go, left]\n").find("no filler word left"), std::string::npos);
  EXPECT_NE(load_filler_words(test::source_path("configs/speech/filler_words.yaml"), sentences).size(), 0u);
}

TEST(Decoder, HypothesesLoseFillersAndVariants) {
  EXPECT_EQ(clean_hypothesis("<s> go left(2) <sil> [noise] </s>"), "go left");
  EXPECT_EQ(clean_hypothesis("<sil>"), "");
}

/// An N-best list as merge_hypotheses reads it, counting the entries read.
struct NbestList {
  std::vector<std::string> entries;
  std::size_t read = 0;
  std::function<std::optional<std::string>()> next() {
    return [this]() -> std::optional<std::string> {
      if (read == entries.size()) return std::nullopt;
      return entries[read++];
    };
  }
};

TEST(Decoder, NbestMergedWithTheOneBestFirstWithoutDuplicates) {
  // pocketsphinx's list need not start with the 1-best and repeats hypotheses that
  // differ in fillers and pronunciation variants only: those are one hypothesis, kept
  // where it first appears; the 1-best leads even when the list has it later.
  NbestList list{{"<s> go right </s>", "go left(2) <sil>", "<sil>", "go right [noise]", "go home",
                  "go left", "go lift"}};
  EXPECT_EQ(merge_hypotheses("<s> go left </s>", 10, list.next()),
            (std::vector<std::string>{"go left", "go right", "go home", "go lift"}));
  EXPECT_EQ(list.read, list.entries.size());
  // Equal texts after cleaning tie: the first kept, the order of the others unchanged.
  NbestList ties{{"b", "a", "b(2)", "c", "a <sil>", "d"}};
  EXPECT_EQ(merge_hypotheses("", 10, ties.next()), (std::vector<std::string>{"b", "a", "c", "d"}));
  // At most n, the 1-best counted among them; reading stops as soon as n are found.
  NbestList more{{"a", "b", "c", "d", "e"}};
  EXPECT_EQ(merge_hypotheses("z", 3, more.next()), (std::vector<std::string>{"z", "a", "b"}));
  EXPECT_EQ(more.read, 2u);
  NbestList one{{"a"}};
  EXPECT_EQ(merge_hypotheses("z", 1, one.next()), (std::vector<std::string>{"z"}));
  EXPECT_EQ(one.read, 0u);
  // A list that only repeats itself is read at most 10 n entries.
  NbestList repeats{std::vector<std::string>(100, "go left <sil>")};
  EXPECT_EQ(merge_hypotheses("go left", 2, repeats.next()), (std::vector<std::string>{"go left"}));
  EXPECT_EQ(repeats.read, 20u);
  // Nothing heard: an empty list, not an empty hypothesis.
  NbestList silence{{"<sil>", ""}};
  EXPECT_TRUE(merge_hypotheses("<sil>", 10, silence.next()).empty());
}

TEST(Decoder, PassesTheSearchSettingsToPocketsphinx) {
  SKIP_WITHOUT_MODEL();
  DecoderSettings s;
  s.beam = 1e-30;
  s.wbeam = 1e-20;
  s.pbeam = 1e-25;
  s.ds = 2;
  s.topn = 2;
  s.pl_window = 10;
  s.fwdflat = false;
  s.maxhmmpf = 700;
  s.maxwpf = 10;
  s.lpbeam = 1e-30;
  const Decoder d(s);
  EXPECT_DOUBLE_EQ(d.option("-beam"), 1e-30);
  EXPECT_DOUBLE_EQ(d.option("-wbeam"), 1e-20);
  EXPECT_DOUBLE_EQ(d.option("-pbeam"), 1e-25);
  EXPECT_EQ(d.option("-ds"), 2);
  EXPECT_EQ(d.option("-topn"), 2);
  EXPECT_EQ(d.option("-pl_window"), 10);
  EXPECT_EQ(d.option("-fwdflat"), 0);
  EXPECT_EQ(d.option("-maxhmmpf"), 700);
  EXPECT_EQ(d.option("-maxwpf"), 10);
  EXPECT_DOUBLE_EQ(d.option("-lpbeam"), 1e-30);
  const Decoder defaults(DecoderSettings{});
  EXPECT_DOUBLE_EQ(defaults.option("-beam"), 1e-48);
  EXPECT_EQ(defaults.option("-ds"), 1);
  EXPECT_EQ(defaults.option("-fwdflat"), 1);
  EXPECT_EQ(defaults.option("-maxhmmpf"), 30000);
  EXPECT_EQ(defaults.option("-maxwpf"), -1);
}

std::vector<std::int16_t> white_noise(std::size_t n, double level, unsigned seed) {
  std::mt19937 gen(seed);
  std::normal_distribution<double> normal(0.0, level);
  std::vector<std::int16_t> x(n);
  for (auto& v : x)
    v = static_cast<std::int16_t>(std::clamp(std::lround(normal(gen)), -32768L, 32767L));
  return x;
}

TEST(Denoise, LowersTheLevelOfNoiseAlone) {
  const auto noise = white_noise(2 * kSampleRate + 123, 1000, 7);  // not a whole number of frames
  const auto out = denoise(noise, {});
  ASSERT_EQ(out.size(), noise.size());
  EXPECT_NEAR(rms(noise), 1000, 30);
  // 15 dB at most is a factor 5.6 in amplitude; the estimate needs a few frames.
  EXPECT_LT(rms(out), rms(noise) / 3) << rms(out);
  DenoiseSettings strong;
  strong.attenuation_db = 40;
  EXPECT_LT(rms(denoise(noise, strong)), rms(out));
  EXPECT_TRUE(denoise({}, {}).empty());
  // Deterministic: a fresh preprocessor per call.
  EXPECT_EQ(denoise(noise, {}), out);
}

TEST(Denoise, RefusesSettingsOutOfRange) {
  auto error = [](DenoiseSettings s) {
    try {
      check(s);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  DenoiseSettings s;
  EXPECT_EQ(error(s), "");
  s.attenuation_db = 0;
  EXPECT_NE(error(s).find(
                "denoise_attenuation_db: 0 is out of range, expected a number of dB in [1, 60]"),
            std::string::npos)
      << error(s);
  s.attenuation_db = NAN;
  EXPECT_NE(error(s).find("denoise_attenuation_db"), std::string::npos);
  s.attenuation_db = 61;
  EXPECT_NE(error(s).find("denoise_attenuation_db: 61"), std::string::npos);
  s = {};
  s.warmup = 5;
  EXPECT_NE(error(s).find("denoise_warmup: 5 is out of range"), std::string::npos) << error(s);
  EXPECT_THROW(denoise(white_noise(100, 10, 1), s), std::invalid_argument);
}

}  // namespace
}  // namespace irl::speech
