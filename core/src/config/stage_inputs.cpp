#include "config/stage_inputs.h"

#include <algorithm>
#include <map>
#include <optional>
#include <variant>

#include <fmt/format.h>

#include "util/errors.h"

namespace irl {

namespace fs = std::filesystem;

namespace {

/// Calls f(key prefix, choice) for every plugin a point uses.
template <class P, class F>
void for_each_plugin(P& point, F&& f) {
  f("environment", point.environment);
  f("learner", point.learner);
  f("trainer", point.trainer);
  if (point.affordance.entry != nullptr) f("affordance", point.affordance);
  for (auto& m : point.feedback.modalities)
    if (m.recognizer.entry != nullptr) f("feedback.modalities." + m.name + ".recognizer", m.recognizer);
  if (point.feedback.integration.entry != nullptr) f("feedback.integration", point.feedback.integration);
}

/// The text after `{results}/`, or nothing when `text` does not start with it.
std::optional<std::string> below_results(const std::string& text) {
  if (text.size() <= kResultsPlaceholder.size() + 1 ||
      text.compare(0, kResultsPlaceholder.size(), kResultsPlaceholder) != 0 ||
      text[kResultsPlaceholder.size()] != '/')
    return std::nullopt;
  return fs::path(text.substr(kResultsPlaceholder.size() + 1)).lexically_normal().generic_string();
}

Origin origin_of(const Point& point, const std::string& key) {
  const ConfigNode* node = &point.resolved;
  for (const auto& part : split_path(key)) {
    node = node->is_mapping() ? node->find(part) : nullptr;
    if (node == nullptr) return Origin{};
  }
  return node->origin();
}

/// A file an earlier stage writes.
struct Output {
  std::size_t stage;
  const Experiment* experiment;
  const Point* point;
};

}  // namespace

std::vector<StageInput> stage_inputs(const Experiment& experiment) {
  std::vector<StageInput> inputs;
  for (const auto& point : experiment.points)
    for_each_plugin(point, [&](const std::string& prefix, const PluginChoice& choice) {
      for (const auto& [name, value] : choice.params.values()) {
        const auto* text = std::get_if<std::string>(&value);
        if (text == nullptr) continue;
        if (auto path = below_results(*text)) {
          const std::string key = prefix + "." + name;
          inputs.push_back({key, *path, origin_of(point, key), &point});
        }
      }
    });
  return inputs;
}

void bind_results_root(Experiment& experiment, const fs::path& root) {
  for (auto& point : experiment.points)
    for_each_plugin(point, [&](const std::string&, PluginChoice& choice) {
      std::map<std::string, Value> values = choice.params.values();
      bool changed = false;
      for (auto& [name, value] : values)
        if (auto* text = std::get_if<std::string>(&value))
          if (auto path = below_results(*text)) {
            *text = (root / *path).string();
            changed = true;
          }
      if (changed) choice.params = Params(std::move(values));
    });
}

std::vector<std::vector<std::size_t>> stage_dependencies(
    const std::vector<const Experiment*>& stages, const fs::path& root) {
  std::vector<std::vector<std::size_t>> depends(stages.size());
  std::map<std::string, Output> written;  // path below the root -> the stage writing it
  std::vector<Diagnostic> problems;
  for (std::size_t k = 0; k < stages.size(); ++k) {
    const Experiment& experiment = *stages[k];
    for (const auto& input : stage_inputs(experiment)) {
      const auto found = written.find(input.path);
      if (found == written.end()) {
        std::error_code error;
        if (fs::is_regular_file(root / input.path, error)) continue;
        std::string earlier;
        for (std::size_t j = 0; j < k; ++j)
          earlier += (earlier.empty() ? "" : ", ") + stages[j]->name;
        const std::string writers =
            stages.size() == 1 ? ""
            : k == 0           ? ", and it is the suite's first experiment"
                               : ", and no earlier experiment of the suite (" + earlier +
                                     ") writes it";
        problems.push_back({input.origin, input.key,
                            fmt::format("'{}/{}': {} does not exist{}; a Q table is written by "
                                        "a point with run.save_q: true, as "
                                        "EXPERIMENT/POINT/q/agent_N.csv",
                                        kResultsPlaceholder, input.path,
                                        (root / input.path).string(), writers)});
        continue;
      }
      const Output& from = found->second;
      const ConfigNode* mine = input.point->resolved.find("environment");
      const ConfigNode* theirs = from.point->resolved.find("environment");
      if (mine == nullptr || theirs == nullptr || mine->to_yaml() != theirs->to_yaml())
        problems.push_back({input.origin, input.key,
                            fmt::format("'{}/{}' is written by point '{}' of '{}', on another "
                                        "environment than point '{}' reads it with",
                                        kResultsPlaceholder, input.path, from.point->id,
                                        from.experiment->name, input.point->id)});
      if (std::find(depends[k].begin(), depends[k].end(), from.stage) == depends[k].end())
        depends[k].push_back(from.stage);
    }
    for (const auto& point : experiment.points)
      if (point.run.save_q)
        for (int a = 0; a < point.run.agents; ++a)
          written[fmt::format("{}/{}/q/agent_{}.csv", experiment.name, point.id, a)] =
              Output{k, &experiment, &point};
  }
  if (!problems.empty()) throw ConfigError(std::move(problems));
  return depends;
}

}  // namespace irl
