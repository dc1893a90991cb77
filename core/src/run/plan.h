// The plan of an experiment: its points, each with a stable index and id and the
// hash of its resolved config, written as results/<experiment>/plan.yaml. Shards,
// Slurm array tasks, --resume and merge all work from it.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "config/experiment.h"

namespace irl {

struct PlanEntry {
  int index = 0;
  std::string id, condition, config_hash;
  std::vector<std::pair<std::string, std::string>> assignment;
};

struct Plan {
  std::string experiment;
  std::string file;                    ///< the experiment file, as given
  std::vector<std::string> overrides;  ///< command-line overrides the plan was made with
  std::string cache;                   ///< --cache of the run, when given ("": the default)
  std::vector<PlanEntry> points;
  std::vector<Comparison> comparisons;  ///< the experiment's `compare:` section

  /// The entry with this id, or nullptr.
  const PlanEntry* find(const std::string& id) const;
};

Plan make_plan(const Experiment& experiment, const std::vector<std::string>& overrides);

/// Writes <experiment_dir>/plan.yaml atomically.
void write_plan(const std::filesystem::path& experiment_dir, const Plan& plan);

/// The folders of <experiment_dir> that are no point of `plan` (an earlier run's points,
/// say), sorted; slurm/, replay/ and hidden folders are not counted. Summaries and
/// figures cover the plan's points only.
std::vector<std::string> folders_outside(const std::filesystem::path& experiment_dir,
                                         const Plan& plan);

/// Reads <experiment_dir>/plan.yaml; a missing or malformed plan is an InputError.
Plan read_plan(const std::filesystem::path& experiment_dir);

/// The indices of the points selected by --shard I/N (index % N == I) and --points
/// (ids, indices and index ranges A-B, comma-separated); both empty: every point.
/// A shard out of range or an unknown point is an InputError.
std::vector<std::size_t> select_points(const Experiment& experiment, const std::string& shard,
                                       const std::string& points);

}  // namespace irl
