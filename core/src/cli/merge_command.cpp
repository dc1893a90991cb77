// irl merge RESULTS: checks every point of results/<experiment>/plan.yaml (present,
// complete, of this experiment, run with the planned config), writes summary.csv,
// and lists missing or stale points as a ready resubmit command.

#include <fmt/format.h>

#include "run/plan.h"
#include "results/comparisons.h"
#include "results/results.h"
#include "util/shell.h"
#include "cli/commands.h"

namespace irl::cli {

namespace fs = std::filesystem;

static std::string experiment_of(const fs::path& point_dir) {
  return metadata_value(point_dir, "experiment");
}

int merge_command(int argc, char** argv) {
  const Args args = parse_args(argc, argv, 2, {}, {});
  if (args.positional.size() != 1) throw InputError("usage: irl merge RESULTS/EXPERIMENT");
  const fs::path given = args.positional[0];
  if (!fs::is_directory(given)) throw InputError(given.string() + ": no such results folder");
  fs::path dir = fs::absolute(given).lexically_normal();
  if (dir.filename().empty()) dir = dir.parent_path();  // a trailing '/'
  const Plan plan = read_plan(dir);
  if (dir.filename() != plan.experiment)
    throw InputError(
        fmt::format("{}: its plan is experiment '{}', but the folder is named '{}'; "
                    "give results/{}",
                    given.string(), plan.experiment, dir.filename().string(), plan.experiment));

  std::vector<std::string> missing, stale;
  for (const auto& entry : plan.points) {
    const fs::path point_dir = dir / entry.id;
    if (!point_complete(point_dir)) {
      missing.push_back(entry.id);
      continue;
    }
    const std::string experiment = experiment_of(point_dir);
    if (experiment != plan.experiment)
      throw InputError(fmt::format("{}: point '{}' belongs to experiment '{}', not '{}'",
                                   dir.string(), entry.id, experiment, plan.experiment));
    if (stored_config_hash(point_dir) != entry.config_hash) stale.push_back(entry.id);
  }
  for (const auto& name : folders_outside(dir, plan)) {
    const std::string experiment = experiment_of(dir / name);
    if (!experiment.empty() && experiment != plan.experiment)
      throw InputError(fmt::format("{}: folder '{}' belongs to experiment '{}', not '{}'",
                                   dir.string(), name, experiment, plan.experiment));
    fmt::print(stderr, "irl merge: {} is not a point of the plan; ignored\n", name);
  }

  if (!missing.empty() || !stale.empty()) {
    std::vector<std::string> redo = missing;
    redo.insert(redo.end(), stale.begin(), stale.end());
    if (!missing.empty()) fmt::print("missing ({}): {}\n", missing.size(), fmt::join(missing, " "));
    if (!stale.empty())
      fmt::print("run with another config ({}): {}\n", stale.size(), fmt::join(stale, " "));
    std::string command = "irl run " + shell_quote(plan.file);
    for (const auto& o : plan.overrides) command += " " + shell_quote(o);
    command += fmt::format(" --results {} --points {}", shell_quote(dir.parent_path().string()),
                           shell_quote(fmt::format("{}", fmt::join(redo, ","))));
    if (!plan.cache.empty()) command += " --cache " + shell_quote(plan.cache);
    fmt::print("resubmit: {}{}\n", command, stale.empty() ? " --resume" : "");
    // An older summary would look current beside points it does not cover.
    for (const char* name : {"summary.csv", "comparisons.csv"}) {
      std::error_code ec;
      if (fs::remove(dir / name, ec))
        fmt::print(stderr, "irl merge: removed the older {}: it does not cover these points\n",
                   (dir / name).string());
    }
    return kExitFailure;
  }
  std::vector<PointSummary> summaries;
  for (const auto& entry : plan.points)
    summaries.push_back(summarize_point_dir(dir / entry.id, entry));
  write_summary(dir, summaries);
  write_comparisons(dir, plan.comparisons, summaries);
  fmt::print("merged {} points of '{}': {}\n", plan.points.size(), plan.experiment,
             (dir / "summary.csv").string());
  return kExitOk;
}

}  // namespace irl::cli
