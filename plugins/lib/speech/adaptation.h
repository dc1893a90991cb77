// The speech recognisers' `adapt` parameter (docs/speech.md, "Adaptation"): what they
// learn from the training recordings, and where what they learned is kept.
//
//   none            nothing (train() ignores the recordings; the default)
//   templates       speech_docks only: the decoder's hypotheses of the training takes as
//                   phonetic templates of their classes (teacher_templates.h)
//   map, mllr       the acoustic model adapted to the takes (acoustic_adaptation.h)
//   map+templates   speech_docks only: both, the templates heard with the adapted model
//
// What was learned is saved in a folder of `adapt_dir` named by a hash of the training
// recordings (content and class), the parameters, the files they name (model, sentence
// list) and the speech library's own file, and read from there the next time; a folder
// whose files fail their checksums is made again.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "acoustic_adaptation.h"
#include "irl/params.h"
#include "irl/recognizer.h"

namespace irl::speech {

struct AdaptMethod {
  bool templates = false;
  std::optional<AcousticMethod> acoustic;
  bool any() const { return templates || acoustic.has_value(); }
};

/// The values of `adapt` a recogniser takes; speech_grammar's have no templates.
std::vector<std::string> adapt_choices(bool templates);

/// One of adapt_choices(true).
AdaptMethod parse_adapt(const std::string& value);

/// Descriptor::trains_with of both speech plugins: whether `adapt` is not none.
bool adapts(const Params& params);

/// The name of the folder of what `plugin` learns with these parameters from these
/// training recordings (the test ones are left out): "<plugin>-<adapt>-<16 hex digits>".
std::string adaptation_name(const std::string& plugin, const Params& params,
                            std::span<const Recording> recordings,
                            const std::vector<std::string>& classes);

/// Writes the folder's list of files with their content hashes and a checksum
/// (`adaptation.txt`), after its other files.
void seal_adaptation(const std::filesystem::path& folder, const std::vector<std::string>& files);

/// Whether the folder is complete and unchanged (its list and every file on it check);
/// `problem` says why not.
bool adaptation_intact(const std::filesystem::path& folder, std::string* problem);

}  // namespace irl::speech
