// What the decoder heard of each of the teacher's training takes: the take's class and
// its hypotheses (the 1-best first, then the N-best), as text and as ARPAbet phonemes.
// speech_docks' `adapt: templates` learns from them (teacher_templates.h); they are saved
// as a small text file so that a second recogniser trained on the same takes reads them
// instead of decoding the takes again, and so that what was heard can be read:
//
//   irl-speech-heard 1
//   classes go_left go_right grasp            (the environment's actions, in order)
//   takes 2
//   take go_left 3f2a9c0d11e4b7a8 2           (class, recording content hash, hypotheses)
//   hyp G OW L EH F T | go left               (phonemes | text, one line per hypothesis)
//   hyp DH AH OW N L IY | the only
//   take grasp 0b1c2d3e4f506172 0             (silent, or nothing heard)
//   checksum <FNV-1a 64 of every byte before this line, 16 hex digits>
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "phonemes.h"

namespace irl::speech {

struct HeardTake {
  int label = 0;                          ///< the take's class: an index into the classes
  std::string recording;                  ///< the recording's content hash (file_hash)
  std::vector<std::string> texts;         ///< the hypotheses, 1-best first
  std::vector<PhonemeSequence> phonemes;  ///< the same as phonemes, one per text
};

/// The file's text, checksum line included. `classes` name the labels.
std::string heard_takes_to_text(const std::vector<HeardTake>& takes,
                                const std::vector<std::string>& classes);

/// Parses and checks a text made by heard_takes_to_text() for these classes; any problem
/// (truncated, altered, malformed, other classes) throws std::invalid_argument
/// "<source>:<line>: what".
std::vector<HeardTake> heard_takes_from_text(std::string_view text, const std::string& source,
                                             const std::vector<std::string>& classes);

}  // namespace irl::speech
