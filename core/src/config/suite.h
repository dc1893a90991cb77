// A suite: a YAML file that lists experiment files to run one after the other into
// the same results root (experiments/paper.yaml runs the paper's three experiments).
// An entry is a file name, or a mapping with the file and the settings it is run with;
// a later entry may read what an earlier one writes (stage_inputs.h):
//
//   description: a robot teaches a robot, in two stages
//   experiments:
//     - file: rl_vs_irl.yaml
//       set: {run.save_q: true}
//     - agent_trainer.yaml          # its trainer.q_table is {results}/rl_vs_irl/irl/q/...
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "config/config_node.h"

namespace irl {

/// One experiment of a suite.
struct SuiteStage {
  std::filesystem::path file;
  /// The entry's `set:` (dotted keys to values, with their origins in the suite), a
  /// mapping or null; applied before the command line's overrides.
  ConfigNode settings;

  /// The settings as key=value overrides (what a plan records, so that `irl merge`
  /// and Slurm run the stage as the suite did), then `command_line`.
  std::vector<std::string> overrides(const std::vector<std::string>& command_line) const;
};

/// The stages of `file` if it is a suite (a top-level `experiments` key), each file
/// looked up beside the suite, then in the current folder, then in the source tree;
/// otherwise `file` itself as the one stage. Problems are a ConfigError at the key.
std::vector<SuiteStage> suite_stages(const std::filesystem::path& file);

}  // namespace irl
