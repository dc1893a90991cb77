#include "config/suite.h"

#include <optional>

#include "util/errors.h"

namespace irl {

namespace fs = std::filesystem;

std::vector<std::string> SuiteStage::overrides(const std::vector<std::string>& command_line) const {
  std::vector<std::string> out;
  for (const auto& e : settings.entries()) {
    std::string value = e.value.is_scalar() ? e.value.text() : e.value.to_yaml();
    while (!value.empty() && value.back() == '\n') value.pop_back();
    out.push_back(e.key + "=" + value);
  }
  out.insert(out.end(), command_line.begin(), command_line.end());
  return out;
}

namespace {

/// The experiment file `item` names, or nothing with the problem recorded.
std::optional<fs::path> find_stage_file(const fs::path& suite, const ConfigNode& item,
                                        std::vector<Diagnostic>& problems) {
  if (!item.is_scalar() || item.text().empty()) {
    problems.push_back({item.origin(), "experiments", "expected a file name"});
    return std::nullopt;
  }
  const fs::path name = item.text();
  std::vector<fs::path> tried{suite.parent_path() / name, name, fs::path(IRL_SOURCE_DIR) / name};
  if (name.is_absolute()) tried = {name};
  std::error_code error;  // a name the system refuses (too long, say) is not found either
  for (const auto& t : tried) {
    if (!fs::is_regular_file(t, error)) continue;
    const ConfigNode inner = load_yaml_file(t, t.string());
    if (inner.is_mapping() && inner.find("experiments") != nullptr) {
      problems.push_back({item.origin(), "experiments",
                          "'" + name.string() + "' is a suite itself; suites do not nest"});
      return std::nullopt;
    }
    return t;
  }
  std::string where;
  for (const auto& t : tried) where += (where.empty() ? "" : ", ") + t.string();
  problems.push_back({item.origin(), "experiments",
                      "no experiment file '" + name.string() + "'; tried: " + where});
  return std::nullopt;
}

/// An entry written as a mapping: `file` and optional `set`.
std::optional<SuiteStage> mapping_stage(const fs::path& suite, const ConfigNode& item,
                                        std::vector<Diagnostic>& problems) {
  for (const auto& e : item.entries())
    if (e.key != "file" && e.key != "set")
      problems.push_back({e.key_origin, "experiments." + e.key,
                          "unknown key in a suite entry; known: file, set"});
  const ConfigNode* file = item.find("file");
  if (file == nullptr) {
    problems.push_back({item.origin(), "experiments",
                        "an entry written as a mapping names its experiment with `file:`"});
    return std::nullopt;
  }
  std::optional<fs::path> found = find_stage_file(suite, *file, problems);
  const ConfigNode* set = item.find("set");
  if (set != nullptr && !set->is_mapping() && !set->is_null()) {
    problems.push_back({set->origin(), "experiments.set",
                        "expected a mapping of keys (run.save_q) to values, got " +
                            set->type_name()});
    return std::nullopt;
  }
  if (set != nullptr)
    for (const auto& e : set->entries())
      if (split_path(e.key).front() == "include")
        problems.push_back({e.key_origin, "experiments.set." + e.key,
                            "includes cannot be set from a suite; edit the experiment file"});
  if (!found) return std::nullopt;
  return SuiteStage{*found, set != nullptr ? *set : ConfigNode{}};
}

}  // namespace

std::vector<SuiteStage> suite_stages(const fs::path& file) {
  const ConfigNode tree = load_yaml_file(file, file.string());
  const ConfigNode* list = tree.is_mapping() ? tree.find("experiments") : nullptr;
  if (list == nullptr) return {SuiteStage{file, ConfigNode{}}};
  std::vector<Diagnostic> problems;
  for (const auto& e : tree.entries())
    if (e.key != "experiments" && e.key != "description")
      problems.push_back({e.key_origin, e.key,
                          "unknown key in a suite (a file with 'experiments'); known: "
                          "description, experiments"});
  std::vector<SuiteStage> stages;
  if (!list->is_sequence() || list->items().empty()) {
    problems.push_back({list->origin(), "experiments",
                        "expected a list of experiment files, got " + list->type_name()});
  } else {
    for (const auto& item : list->items()) {
      if (item.is_mapping()) {
        if (auto stage = mapping_stage(file, item, problems)) stages.push_back(std::move(*stage));
      } else if (auto found = find_stage_file(file, item, problems)) {
        stages.push_back(SuiteStage{*found, ConfigNode{}});
      }
    }
  }
  if (!problems.empty()) throw ConfigError(problems);
  return stages;
}

}  // namespace irl
