// speech_grammar's filler (docs/speech.md, "Saying no"): a list of words the grammar may
// hear any number of, in a row, instead of a sentence; what it hears as filler gets no
// label.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "sentences.h"

namespace irl::speech {

/// The words under `filler:` of a YAML file, lower case, without those that occur in
/// any of `sentences` and without repeats; std::invalid_argument naming the file, the
/// line and what is wrong (no list, an empty word, a word of more than letters and
/// apostrophes, no word left).
std::vector<std::string> load_filler_words(const std::filesystem::path& file,
                                           const std::vector<Sentence>& sentences);

}  // namespace irl::speech
