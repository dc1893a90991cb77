// The in-domain sentence list of the DOCKS matching (docs/method.md section 3): several natural
// phrasings per advice class, read from a YAML file such as
// configs/speech/sentences.yaml:
//   go_left: [go left, move to the left, left side, please go left]
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace irl::speech {

struct Sentence {
  std::string text;
  int label = 0;  ///< the advice class: the action of that name
};

/// Reads the sentence list; `classes` are the environment's action names. An unknown
/// class, an empty list or a malformed file is std::invalid_argument with file:line.
std::vector<Sentence> load_sentences(const std::filesystem::path& file,
                                     const std::vector<std::string>& classes);

/// A path as given, else relative to the project's source tree (for configs/...).
std::filesystem::path find_config_file(const std::string& path);

}  // namespace irl::speech
