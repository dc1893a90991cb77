#include "suite.h"

#include "config_node.h"
#include "errors.h"

namespace irl {

namespace fs = std::filesystem;

std::vector<fs::path> suite_experiments(const fs::path& file) {
  const ConfigNode tree = load_yaml_file(file, file.string());
  const ConfigNode* list = tree.is_mapping() ? tree.find("experiments") : nullptr;
  if (list == nullptr) return {file};
  std::vector<Diagnostic> problems;
  for (const auto& e : tree.entries())
    if (e.key != "experiments" && e.key != "description")
      problems.push_back({e.key_origin, e.key,
                          "unknown key in a suite (a file with 'experiments'); known: "
                          "description, experiments"});
  std::vector<fs::path> files;
  if (!list->is_sequence() || list->items().empty()) {
    problems.push_back({list->origin(), "experiments",
                        "expected a list of experiment files, got " + list->type_name()});
  } else {
    for (const auto& item : list->items()) {
      if (!item.is_scalar() || item.text().empty()) {
        problems.push_back({item.origin(), "experiments", "expected a file name"});
        continue;
      }
      const fs::path name = item.text();
      std::vector<fs::path> tried{file.parent_path() / name, name, fs::path(IRL_SOURCE_DIR) / name};
      if (name.is_absolute()) tried = {name};
      const fs::path* found = nullptr;
      std::error_code error;  // a name the system refuses (too long, say) is not found either
      for (const auto& t : tried)
        if (fs::is_regular_file(t, error)) {
          found = &t;
          break;
        }
      if (found == nullptr) {
        std::string where;
        for (const auto& t : tried) where += (where.empty() ? "" : ", ") + t.string();
        problems.push_back({item.origin(), "experiments",
                            "no experiment file '" + name.string() + "'; tried: " + where});
        continue;
      }
      const ConfigNode inner = load_yaml_file(*found, found->string());
      if (inner.is_mapping() && inner.find("experiments") != nullptr) {
        problems.push_back({item.origin(), "experiments",
                            "'" + name.string() + "' is a suite itself; suites do not nest"});
        continue;
      }
      files.push_back(*found);
    }
  }
  if (!problems.empty()) throw ConfigError(problems);
  return files;
}

}  // namespace irl
