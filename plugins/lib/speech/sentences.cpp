#include "sentences.h"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "yaml_file.h"

namespace irl::speech {

std::filesystem::path find_config_file(const std::string& path) {
  const std::filesystem::path p(path);
  if (p.is_absolute() || std::filesystem::exists(p)) return p;
  const std::filesystem::path in_source = std::filesystem::path(IRL_SOURCE_DIR) / p;
  return std::filesystem::exists(in_source) ? in_source : p;
}

std::vector<Sentence> load_sentences(const std::filesystem::path& file,
                                     const std::vector<std::string>& classes) {
  const auto fail = [&](const YAML::Mark& m, const std::string& what) { fail_at(file, m, what); };
  const YAML::Node root = load_yaml_file(file, "sentence list");
  if (!root.IsMap())
    fail(root.Mark(), "the sentence list must map advice classes to lists of sentences");
  std::vector<Sentence> sentences;
  for (const auto& kv : root) {
    const std::string name = kv.first.as<std::string>();
    const auto it = std::find(classes.begin(), classes.end(), name);
    if (it == classes.end())
      fail(kv.first.Mark(), fmt::format("'{}' is no advice class; the classes are: {}", name,
                                        fmt::join(classes, ", ")));
    if (!kv.second.IsSequence() || kv.second.size() == 0)
      fail(kv.second.Mark(), fmt::format("'{}' needs a non-empty list of sentences", name));
    for (const auto& s : kv.second) {
      if (!s.IsScalar() || s.as<std::string>().empty())
        fail(s.Mark(), "a sentence must be a non-empty text");
      sentences.push_back({s.as<std::string>(), static_cast<int>(it - classes.begin())});
    }
  }
  if (sentences.empty())
    throw std::invalid_argument(file.string() + ": the sentence list is empty");
  return sentences;
}

}  // namespace irl::speech
