// What an experiment reads from the results root. A plugin parameter whose text starts
// with `{results}/` names a file under the run's results root (irl run --results), such
// as a Q table that an earlier experiment saved with run.save_q (POINT/q/agent_N.csv).
// In a suite, every such file must be written by an earlier stage or exist already:
// checked for every stage before the first one runs (docs/suites.md).
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "config/experiment.h"

namespace irl {

inline constexpr std::string_view kResultsPlaceholder = "{results}";

/// One `{results}/...` parameter of a point.
struct StageInput {
  std::string key;    ///< the dotted key, as in config.yaml (trainer.q_table)
  std::string path;   ///< below the results root (rl_vs_irl/irl/q/agent_0.csv)
  Origin origin;      ///< where the value is written
  const Point* point; ///< the point that reads it
};

/// Every `{results}/...` parameter of every point of `experiment`.
std::vector<StageInput> stage_inputs(const Experiment& experiment);

/// Replaces the placeholder in every plugin parameter of every point by `root`. The
/// points' resolved configs and hashes keep the placeholder: the results do not
/// depend on where the results root is.
void bind_results_root(Experiment& experiment, const std::filesystem::path& root);

/// For each stage of a suite, the earlier stages whose outputs it reads. An input that
/// no earlier stage writes must exist under `root`; one that an earlier stage writes
/// must come from a point on the same environment. Problems are one ConfigError.
std::vector<std::vector<std::size_t>> stage_dependencies(
    const std::vector<const Experiment*>& stages, const std::filesystem::path& root);

}  // namespace irl
