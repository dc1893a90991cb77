// What several commands share: the registry from the search path flags, the
// experiment file argument, --point and integer flags. Linked into the irl executable
// and into the drawing library (drawing_library.cpp) alike.
#include <charconv>
#include <filesystem>
#include <optional>

#include <fmt/format.h>

#include "util/errors.h"
#include "config/suite.h"
#include "cli/commands.h"

namespace irl::cli {

namespace fs = std::filesystem;

Registry load_registry(const Args& args) {
  return Registry::open(plugin_search_path(args.flag("plugin-path").value_or("")));
}

// The point named by --point (an id, or an index), or the first.
const Point& pick_point(const Experiment& experiment, const std::optional<std::string>& name) {
  if (!name) return experiment.points.front();
  std::vector<std::string> ids;
  for (const auto& p : experiment.points) {
    if (p.id == *name) return p;
    ids.push_back(p.id);
  }
  std::size_t index = 0;
  const auto [end, ec] = std::from_chars(name->data(), name->data() + name->size(), index);
  if (ec == std::errc() && end == name->data() + name->size() && index < ids.size())
    return experiment.points[index];
  const std::string hint = did_you_mean(*name, ids);
  throw InputError(fmt::format("--point: experiment '{}' has no point '{}'{}; its points: {}",
                               experiment.name, *name, hint.empty() ? "" : " (" + hint + ")",
                               fmt::join(ids, ", ")));
}

// An integer flag in [low, high], or `fallback` when absent.
int int_flag(const Args& args, const std::string& name, int low, int high, int fallback,
             const std::string& what) {
  const auto v = args.flag(name);
  if (!v) return fallback;
  int n = 0;
  const auto [end, ec] = std::from_chars(v->data(), v->data() + v->size(), n);
  if (ec != std::errc() || end != v->data() + v->size() || n < low || n > high)
    throw InputError(
        fmt::format("--{}: expected {} in [{}, {}], got '{}'", name, what, low, high, *v));
  return n;
}

fs::path experiment_file(const Args& args, const char* command, bool suites) {
  if (args.positional.size() > 1) {
    // `run.agents 10`: an override written with a space, the likeliest slip.
    const std::string& extra = args.positional[1];
    const bool key_like = extra.find('.') != std::string::npos && args.positional.size() > 2;
    throw InputError(fmt::format(
        "irl {}: unexpected argument '{}' after the experiment file{} (usage: irl {} FILE "
        "[key.path=value ...])",
        command, extra,
        key_like ? fmt::format("; an override is one argument, {}={}", extra, args.positional[2])
                 : "",
        command));
  }
  if (args.positional.empty())
    throw InputError(fmt::format("usage: irl {} FILE [key.path=value ...]", command));
  const fs::path file = args.positional[0];
  if (!fs::is_regular_file(file))
    throw ConfigError(Diagnostic{Origin{file.string()}, "", "no such experiment file"});
  if (!suites) {
    const std::vector<SuiteStage> stages = suite_stages(file);
    if (stages.size() != 1 || stages.front().file != file) {
      std::string names;
      for (const auto& stage : stages) names += (names.empty() ? "" : ", ") + stage.file.string();
      throw InputError(fmt::format("irl {}: {} is a suite; irl {} takes one of its experiment "
                                   "files ({}); irl run and irl validate take the suite",
                                   command, file.string(), command, names));
    }
  }
  return file;
}

fs::path results_root(const Args& args) {
  const fs::path root = args.flag("results").value_or("results");
  std::error_code ec;
  for (fs::path p = root; !p.empty(); p = p.parent_path()) {
    if (fs::exists(p, ec) && !fs::is_directory(p, ec))
      throw InputError(fmt::format("--results {}: {} is a file, not a folder{}", root.string(),
                                   p.string(), p == root ? "" : " (a folder above it)"));
    if (p == p.parent_path()) break;
  }
  return root;
}

}  // namespace irl::cli
