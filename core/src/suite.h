// A suite: a YAML file that lists experiment files to run one after the other into
// the same results root (experiments/paper.yaml runs the paper's three experiments).
//
//   description: the experiments of Cruz, Parisi and Wermter (2018)
//   experiments: [thresholds.yaml, modalities.yaml, affordances.yaml]
#pragma once

#include <filesystem>
#include <vector>

namespace irl {

/// The experiment files of `file` if it is a suite (a top-level `experiments` key),
/// each looked up beside the suite, then in the current folder, then in the source
/// tree; otherwise `file` itself. Problems are a ConfigError at the key.
std::vector<std::filesystem::path> suite_experiments(const std::filesystem::path& file);

}  // namespace irl
