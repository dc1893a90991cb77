#include "phonemes.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <fstream>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include <espeak-ng/espeak_ng.h>
#include <espeak-ng/speak_lib.h>
#include <fmt/format.h>

namespace irl::speech {

namespace {

// espeak-ng's en-us ASCII phoneme mnemonics and their ARPAbet equivalents, longest
// first so that the greedy match takes "aI@" before "aI" before "a".
const std::pair<const char*, const char*> kEspeakToArpabet[] = {
    {"aI@", "AY ER"}, {"aU@", "AW ER"}, {"i@3", "IH R"}, {"A@", "AA R"}, {"e@", "EH R"},
    {"i@", "IH R"},   {"O@", "AO R"},   {"o@", "AO R"},  {"U@", "UH R"}, {"aI", "AY"},
    {"aU", "AW"},     {"eI", "EY"},     {"oU", "OW"},    {"OI", "OY"},   {"tS", "CH"},
    {"dZ", "JH"},     {"aa", "AE"},     {"A:", "AA"},    {"O:", "AO"},   {"3:", "ER"},
    {"i:", "IY"},     {"u:", "UW"},     {"@L", "AH L"},  {"@5", "AH"},   {"@2", "AH"},
    {"I2", "IH"},     {"I#", "IH"},     {"a#", "AH"},    {"t#", "T"},    {"d#", "D"},
    {"0", "AA"},      {"3", "ER"},      {"@", "AH"},     {"A", "AA"},    {"E", "EH"},
    {"I", "IH"},      {"O", "AO"},      {"U", "UH"},     {"V", "AH"},    {"a", "AE"},
    {"e", "EH"},      {"i", "IY"},      {"o", "OW"},     {"u", "UW"},    {"T", "TH"},
    {"D", "DH"},      {"S", "SH"},      {"Z", "ZH"},     {"N", "NG"},    {"j", "Y"},
    {"w", "W"},       {"h", "HH"},      {"r", "R"},      {"l", "L"},     {"m", "M"},
    {"n", "N"},       {"p", "P"},       {"b", "B"},      {"t", "T"},     {"d", "D"},
    {"k", "K"},       {"g", "G"},       {"f", "F"},      {"v", "V"},     {"s", "S"},
    {"z", "Z"},       {"x", "K"},       {"*", "T"},      {"?", "T"},     {"C", "K"},
    {"R", "R"},
};

// The 39 ARPAbet phonemes, for interning.
const char* const kArpabet[] = {"AA", "AE", "AH", "AO", "AW", "AY", "B",  "CH", "D",  "DH",
                                "EH", "ER", "EY", "F",  "G",  "HH", "IH", "IY", "JH", "K",
                                "L",  "M",  "N",  "NG", "OW", "OY", "P",  "R",  "S",  "SH",
                                "T",  "TH", "UH", "UW", "V",  "W",  "Y",  "Z",  "ZH"};

unsigned char intern(const std::string& phoneme) {
  for (std::size_t i = 0; i < std::size(kArpabet); ++i)
    if (phoneme == kArpabet[i]) return static_cast<unsigned char>(i);
  throw std::logic_error("not an ARPAbet phoneme: " + phoneme);
}

std::mutex espeak_mutex;  // espeak-ng keeps global state

}  // namespace

std::string arpabet_text(const PhonemeSequence& sequence) {
  std::string out;
  for (unsigned char p : sequence) {
    if (p >= std::size(kArpabet)) throw std::logic_error("not an interned phoneme");
    if (!out.empty()) out += ' ';
    out += kArpabet[p];
  }
  return out;
}

std::optional<PhonemeSequence> parse_arpabet(const std::string& text) {
  PhonemeSequence out;
  std::istringstream symbols(text);
  std::string symbol;
  while (symbols >> symbol) {
    const auto* end = std::end(kArpabet);
    const auto* it =
        std::find_if(std::begin(kArpabet), end, [&](const char* a) { return symbol == a; });
    if (it == end) return std::nullopt;
    out.push_back(static_cast<unsigned char>(it - std::begin(kArpabet)));
  }
  return out;
}

std::vector<std::string> split_words(const std::string& text) {
  std::vector<std::string> words;
  std::string word;
  for (char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u) || c == '\'') {
      word += static_cast<char>(std::tolower(u));
    } else if (!word.empty()) {
      words.push_back(word);
      word.clear();
    }
  }
  if (!word.empty()) words.push_back(word);
  return words;
}

Phonemizer::Phonemizer(const std::filesystem::path& dictionary) {
  std::ifstream in(dictionary);
  if (!in) throw std::invalid_argument(dictionary.string() + ": cannot open the dictionary");
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string word, phoneme;
    if (!(fields >> word) || word.find('(') != std::string::npos) continue;
    std::vector<std::string> phonemes;
    while (fields >> phoneme) {
      while (!phoneme.empty() && std::isdigit(static_cast<unsigned char>(phoneme.back())))
        phoneme.pop_back();
      phonemes.push_back(phoneme);
    }
    if (!phonemes.empty()) words_.emplace(word, std::move(phonemes));
  }
  if (words_.empty())
    throw std::invalid_argument(dictionary.string() + ": no pronunciations in the dictionary");
}

std::optional<std::vector<std::string>> Phonemizer::lookup(const std::string& word) const {
  auto it = words_.find(word);
  if (it == words_.end()) return std::nullopt;
  return it->second;
}

std::vector<std::string> Phonemizer::espeak_to_arpabet(const std::string& espeak) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < espeak.size()) {
    bool matched = false;
    for (const auto& [symbol, arpabet] : kEspeakToArpabet) {
      const std::size_t n = std::strlen(symbol);
      if (espeak.compare(i, n, symbol) != 0) continue;
      std::istringstream parts(arpabet);
      std::string p;
      while (parts >> p) out.push_back(p);
      i += n;
      matched = true;
      break;
    }
    if (!matched) ++i;  // stress (' ,), lengthening (:), syllable (%=) and other marks
  }
  return out;
}

std::vector<std::string> Phonemizer::espeak_phonemes(const std::string& word) {
  std::lock_guard lock(espeak_mutex);
  static const bool ready = [] {
    // espeak_Initialize ends the process when its data is missing: the espeak_ng_ calls
    // it makes report an error instead.
    espeak_ng_InitializePath(nullptr);
    espeak_ng_ERROR_CONTEXT context = nullptr;
    if (espeak_ng_Initialize(&context) != ENS_OK) {
      espeak_ng_ClearErrorContext(&context);
      return false;
    }
    if (espeak_ng_InitializeOutput(ENOUTPUT_MODE_SYNCHRONOUS, 0, nullptr) != ENS_OK) return false;
    return espeak_SetVoiceByName("en-us") == EE_OK;
  }();
  if (!ready)
    throw std::runtime_error("espeak-ng cannot be initialised (is espeak-ng-data installed?)");
  const void* text = word.c_str();
  std::string ascii;
  while (text != nullptr) {
    const char* chunk = espeak_TextToPhonemes(&text, espeakCHARS_UTF8, 0);
    if (chunk == nullptr) break;
    ascii += chunk;
  }
  return espeak_to_arpabet(ascii);
}

std::vector<std::string> Phonemizer::phonemes(const std::string& text) const {
  std::vector<std::string> out;
  for (const auto& word : split_words(text)) {
    auto known = lookup(word);
    const auto ph = known ? *known : espeak_phonemes(word);
    out.insert(out.end(), ph.begin(), ph.end());
  }
  return out;
}

PhonemeSequence Phonemizer::sequence(const std::string& text) const {
  PhonemeSequence seq;
  for (const auto& p : phonemes(text)) seq.push_back(intern(p));
  return seq;
}

}  // namespace irl::speech
