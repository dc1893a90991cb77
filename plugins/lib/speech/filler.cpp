#include "filler.h"

#include <algorithm>
#include <cctype>
#include <set>
#include <stdexcept>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "yaml_file.h"

#include "phonemes.h"

namespace irl::speech {

std::vector<std::string> load_filler_words(const std::filesystem::path& file,
                                           const std::vector<Sentence>& sentences) {
  const auto fail = [&](const YAML::Mark& m, const std::string& what) { fail_at(file, m, what); };
  const YAML::Node root = load_yaml_file(file, "filler word list");
  if (!root.IsMap() || !root["filler"] || !root["filler"].IsSequence())
    fail(root.Mark(), "expected 'filler:' with a list of words");
  std::set<std::string> advice;
  for (const auto& s : sentences)
    for (const auto& w : split_words(s.text)) advice.insert(w);
  std::vector<std::string> words;
  for (const auto& node : root["filler"]) {
    std::string w = node.IsScalar() ? node.as<std::string>() : "";
    std::transform(w.begin(), w.end(), w.begin(), [](unsigned char c) { return std::tolower(c); });
    if (w.empty() || !std::all_of(w.begin(), w.end(), [](unsigned char c) {
          return std::islower(c) || c == '\'';
        }))
      fail(node.Mark(), fmt::format("'{}' is no word (letters and apostrophes)", w));
    if (advice.count(w) || std::find(words.begin(), words.end(), w) != words.end()) continue;
    words.push_back(w);
  }
  if (words.empty()) fail(root["filler"].Mark(), "no filler word left outside the sentences");
  return words;
}

}  // namespace irl::speech
