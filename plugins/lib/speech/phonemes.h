// Words to phonemes, as DOCKS compares them (Twiefel et al. 2014): ARPAbet from the
// CMU pronouncing dictionary the en-us model ships, and for words it does not know,
// espeak-ng's phonemiser mapped to ARPAbet (the table in phonemes.cpp).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace irl::speech {

/// Phonemes as small integers (ARPAbet symbols interned), for fast edit distances.
using PhonemeSequence = std::vector<unsigned char>;

class Phonemizer final {
 public:
  /// Loads a CMU-format dictionary ("word PH PH ..."; the first pronunciation of a
  /// word is kept, variants written word(2) are skipped).
  explicit Phonemizer(const std::filesystem::path& dictionary);

  /// The ARPAbet phonemes of a text, word by word (lower-cased, punctuation dropped).
  std::vector<std::string> phonemes(const std::string& text) const;
  /// The same as interned integers.
  PhonemeSequence sequence(const std::string& text) const;
  /// The dictionary's pronunciation of one word, if it has one.
  std::optional<std::vector<std::string>> lookup(const std::string& word) const;
  /// espeak-ng's phonemes of one word (its ASCII mnemonics), mapped to ARPAbet.
  static std::vector<std::string> espeak_phonemes(const std::string& word);
  /// The mapping itself: espeak-ng's en-us ASCII phoneme string (e.g. "sp'VndZ")
  /// to ARPAbet (S P AH N JH); stress and syllable marks are dropped.
  static std::vector<std::string> espeak_to_arpabet(const std::string& espeak);

  std::size_t size() const { return words_.size(); }

 private:
  std::unordered_map<std::string, std::vector<std::string>> words_;
};

/// A sequence as ARPAbet symbols separated by spaces ("G OW L EH F T"; "" for none).
std::string arpabet_text(const PhonemeSequence& sequence);
/// The inverse of arpabet_text; std::nullopt if a symbol is no ARPAbet phoneme.
std::optional<PhonemeSequence> parse_arpabet(const std::string& text);

/// Lower-cases and splits a text into words (letters, digits and apostrophes).
std::vector<std::string> split_words(const std::string& text);

}  // namespace irl::speech
