// Result files: one folder per point (curve, per-agent returns, resolved config,
// metadata), written to a temporary folder and renamed into place when complete,
// and a summary over the points of a run.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "config/experiment.h"
#include "irl/file_io.h"
#include "run/plan.h"
#include "results/returns_file.h"
#include "run/runner.h"

namespace irl {

/// The source tree's commit (git describe --always --dirty), or "unknown".
std::string source_commit();

/// One row of summary.csv: a point's figures over the last episodes.
struct PointSummary {
  std::string id, condition;
  std::vector<std::pair<std::string, std::string>> assignment;
  int agents = 0, episodes = 0, window = 0;  ///< window: the last episodes averaged
  double return_mean = 0, return_low = 0, return_high = 0;
  double success = 0, failure = 0, steps = 0;
  double advice_offered = 0, advice_accepted = 0, advice_correct = 0, bypasses = 0;
};

/// Figures over the last min(100, episodes) episodes, 95% intervals over agents, read
/// from a point folder's curve.csv and returns file (returns.csv or returns.npy), so that a local
/// run and a merge of shards compute them alike. A damaged file is an InputError.
PointSummary summarize_point_dir(const std::filesystem::path& point_dir, const PlanEntry& entry);

/// The same figures from a point's result in memory, as summarize_point_dir computes them
/// from the files that PointWriter::finish writes of it (for returns.npy, from the
/// returns rounded to float32 as the file holds them).
PointSummary summarize_point(const PointResult& result, const Point& point);

/// True when a point folder holds every result file (folders appear only complete).
bool point_complete(const std::filesystem::path& point_dir);


/// A top-level value of a point folder's metadata.yaml ("" if none).
std::string metadata_value(const std::filesystem::path& point_dir, const std::string& key);

/// The config hash recorded in a point folder's metadata ("" if none).
std::string stored_config_hash(const std::filesystem::path& point_dir);

/// "learner.alpha: 0.3 -> 0.5" lines: what differs between two resolved configs.
std::vector<std::string> config_differences(const ConfigNode& before, const ConfigNode& after);

/// Removes the temporary folders a killed run left behind for point `id` (and only
/// for it: other shards may be writing theirs at the same time).
void remove_leftovers(const std::filesystem::path& experiment_dir, const std::string& id);

/// A point folder's metadata.yaml: experiment, point, seed, config hash, git commit,
/// plugins with their file hashes, host, timings, and the feedback channel's block.
std::string metadata_yaml(const Experiment& experiment, const Point& point,
                          const PointResult& result);

/// results/<experiment>/<point>/ while it is written: a temporary folder beside the
/// final one, whose returns file fills as agents finish (returns()); finish() writes
/// the other files and renames the folder into place, replacing an older one. Left
/// unfinished (a run that failed), it removes the temporary folder.
class PointWriter {
 public:
  PointWriter(const std::filesystem::path& experiment_dir, const Point& point);
  ~PointWriter();
  PointWriter(const PointWriter&) = delete;
  PointWriter& operator=(const PointWriter&) = delete;
  ReturnsWriter& returns() { return *returns_; }
  void finish(const Experiment& experiment, const Point& point, const PointResult& result);

 private:
  std::filesystem::path experiment_dir_, tmp_;
  std::unique_ptr<ReturnsWriter> returns_;
  bool finished_ = false;
};

/// Writes summary.csv for `rows` (atomically), in plan order.
void write_summary(const std::filesystem::path& experiment_dir,
                   const std::vector<PointSummary>& rows);

/// The per-episode curve of a point as CSV text (episode, mean, std, ci95 ...).
std::string curve_csv(const PointResult& result);


}  // namespace irl
