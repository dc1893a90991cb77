#include "filler.h"

#include <algorithm>
#include <cctype>
#include <set>
#include <stdexcept>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "phonemes.h"

namespace irl::speech {

std::vector<std::string> load_filler_words(const std::filesystem::path& file,
                                           const std::vector<Sentence>& sentences) {
  auto fail = [&](const YAML::Mark& m, const std::string& what) {
    throw std::invalid_argument(
        fmt::format("{}:{}:{}: {}", file.string(), m.line + 1, m.column + 1, what));
  };
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::BadFile&) {
    throw std::invalid_argument(file.string() + ": cannot open the filler word list");
  } catch (const YAML::ParserException& e) {
    fail(e.mark, "malformed YAML: " + e.msg);
  }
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
