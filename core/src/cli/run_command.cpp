// irl run and irl validate: load and validate an experiment, then run its points
// (all, a shard, or a list) and write their results; --resume skips finished points.
#include <filesystem>
#include <future>
#include <map>
#include <optional>

#include <fmt/format.h>

#include "results/comparisons.h"
#include "config/experiment.h"
#include "run/plan.h"
#include "results/results.h"
#include "run/runner.h"
#include "config/stage_inputs.h"
#include "config/suite.h"
#include "cli/commands.h"
#include "cli/progress.h"
#include "util/threads.h"

namespace irl::cli {

namespace fs = std::filesystem;

int validate_command(int argc, char** argv) {
  const Args args = parse_args(argc, argv, 2, {"plugin-path", "results"}, {});
  const fs::path file = experiment_file(args, "validate", true);
  const Registry registry = load_registry(args);
  const fs::path root = results_root(args);
  std::vector<Experiment> experiments;
  for (const auto& stage : suite_stages(file))
    experiments.push_back(load_experiment(stage.file, args.overrides, registry, stage.settings));
  std::vector<const Experiment*> stages;
  for (const auto& e : experiments) stages.push_back(&e);
  const auto depends = stage_dependencies(stages, root);
  // A stage that reads an earlier stage's outputs is prepared when they exist, in a run.
  for (std::size_t k = 0; k < experiments.size(); ++k) {
    bind_results_root(experiments[k], root);
    if (depends[k].empty())
      for (const auto& point : experiments[k].points) prepare_point(point, false);
  }
  for (std::size_t k = 0; k < experiments.size(); ++k) {
    const Experiment& experiment = experiments[k];
    fmt::print("{}: valid; experiment '{}', {} point(s):\n", experiment.file.string(),
               experiment.name, experiment.points.size());
    for (std::size_t d : depends[k])
      fmt::print("  reads what '{}' writes (its plugins are made when that has run)\n",
                 experiments[d].name);
    for (const auto& p : experiment.points)
      fmt::print("  {}  ({} agents x {} episodes, config {})\n", p.id, p.run.agents, p.run.episodes,
                 p.config_hash);
  }
  return kExitOk;
}

/// With --resume: which selected points are finished (skipped); a finished point
/// whose config changed is refused, saying what changed.
static std::vector<bool> finished_points(const fs::path& dir, const Experiment& experiment,
                                         const std::vector<std::size_t>& selected) {
  std::vector<bool> finished(experiment.points.size(), false);
  for (std::size_t i : selected) {
    const Point& point = experiment.points[i];
    const fs::path point_dir = dir / point.id;
    if (!point_complete(point_dir)) continue;
    const std::string stored = stored_config_hash(point_dir);
    if (stored.empty())
      throw InputError(
          fmt::format("--resume: {} has no config hash in its metadata.yaml (damaged?); "
                      "remove the folder, or run without --resume to replace it",
                      point_dir.string()));
    if (stored != point.config_hash) {
      std::string what;
      try {
        const ConfigNode before =
            load_yaml_file(point_dir / "config.yaml", (point_dir / "config.yaml").string());
        for (const auto& line : config_differences(before, point.resolved)) what += "\n  " + line;
        if (what.empty()) what = "\n  no key differs: the stored config.yaml was edited by hand?";

      } catch (const ConfigError&) {
        what = "\n  (its config.yaml cannot be read)";
      }
      throw InputError(fmt::format(
          "--resume: point '{}' in {} was run with another config (hash {}, now {}); "
          "changed:{}\nrun without --resume to replace it, or use another --results folder",
          point.id, dir.string(), stored, point.config_hash, what));
    }
    finished[i] = true;
  }
  return finished;
}

namespace {

/// One experiment of a run, checked; once prepared, its points' setups are made (and
/// the recognisers' predictions computed).
struct PreparedRun {
  Experiment experiment;
  std::vector<std::string> overrides;  ///< the suite entry's settings, then the command line's
  std::vector<std::size_t> selected, todo;
  std::vector<PointSetup> setups;
  fs::path dir;
  std::int64_t episodes = 0;
};

PreparedRun load_run(const SuiteStage& stage, const Args& args, const Registry& registry) {
  PreparedRun run;
  run.experiment = load_experiment(stage.file, args.overrides, registry, stage.settings);
  run.overrides = stage.overrides(args.overrides);
  const Experiment& experiment = run.experiment;
  run.selected =
      select_points(experiment, args.flag("shard").value_or(""), args.flag("points").value_or(""));
  const fs::path root = results_root(args);
  run.dir = root / experiment.name;
  if (fs::is_regular_file(run.dir / "plan.yaml") &&
      read_plan(run.dir).experiment != experiment.name)
    throw InputError(run.dir.string() + " holds another experiment's results");
  // A run killed between PointWriter::finish's two renames left a finished point's folder
  // aside (.old.): put it back before asking which points are finished.
  if (args.has("resume"))
    for (std::size_t i : run.selected) remove_leftovers(run.dir, experiment.points[i].id);
  const std::vector<bool> finished = args.has("resume")
                                         ? finished_points(run.dir, experiment, run.selected)
                                         : std::vector<bool>(experiment.points.size(), false);
  for (std::size_t i : run.selected)
    if (!finished[i]) run.todo.push_back(i);
  return run;
}

void prepare_run(PreparedRun& run, const Args& args) {
  PredictionOptions options;
  options.cache_dir = args.flag("cache").value_or("cache/predictions");
  options.progress = !args.has("quiet");
  for (std::size_t i : run.todo) {
    const Point& point = run.experiment.points[i];
    run.setups.push_back(prepare_point(point, true, options));
    run.episodes += static_cast<std::int64_t>(point.run.agents) * point.run.episodes;
  }
}

void execute_run(PreparedRun& run, const Args& args, int threads_flag) {
  const Experiment& experiment = run.experiment;
  const fs::path& dir = run.dir;
  Plan plan = make_plan(experiment, run.overrides);
  plan.cache = args.flag("cache").value_or("");
  write_plan(dir, plan);
  std::map<std::string, PointSummary> summaries;  // of the points run now, by id
  if (run.todo.size() < run.selected.size())
    fmt::print(stderr, "[irl] --resume: {} of {} points already finished\n",
               run.selected.size() - run.todo.size(), run.selected.size());
  {
    Progress progress(static_cast<int>(run.todo.size()), run.episodes, args.has("quiet"));
    // The returns reach the point's temporary folder as agents finish, formatted on
    // their threads; the point's other files are small and written here, and the
    // returns matrix is freed before the next point runs.
    for (std::size_t k = 0; k < run.todo.size(); ++k) {
      const Point& point = experiment.points[run.todo[k]];
      remove_leftovers(dir, point.id);
      const int threads = resolve_threads(threads_flag >= 0 ? threads_flag : point.run.threads);
      PointWriter folder(dir, point);
      const PointResult result =
          run_point(point, run.setups[k], threads, progress.episodes(),
                    [&](int agent, std::span<const double> r) { folder.returns().add(agent, r); });
      folder.finish(experiment, point, result);
      // The summary of what was just written, without reading it back.
      summaries.emplace(point.id, summarize_point(result, point));
      progress.point_done();
    }
  }

  const std::vector<std::string> outside = folders_outside(dir, plan);
  if (!outside.empty())
    fmt::print(stderr,
               "[irl] {}: {} folder(s) not of this plan, left alone and not in summary.csv or "
               "the figures (an earlier run's points?): {}\n",
               dir.string(), outside.size(), fmt::join(outside, " "));
  fmt::print("results: {}\n", dir.string());
  if (run.selected.size() != experiment.points.size()) {
    fmt::print("  ran {} of {} points; `irl merge {}` writes the summary once all are done\n",
               run.todo.size(), experiment.points.size(), dir.string());
    return;
  }
  std::vector<PointSummary> rows;
  for (const auto& entry : plan.points) {
    const auto ran = summaries.find(entry.id);
    rows.push_back(ran != summaries.end() ? ran->second : summarize_point_dir(dir / entry.id, entry));
  }
  write_summary(dir, rows);
  write_comparisons(dir, plan.comparisons, rows);
  for (const auto& s : rows)
    fmt::print(
        "  {:<40} return over the last {} episodes {:.4f} [{:.4f}, {:.4f}], success {:.3f}\n", s.id,
        s.window, s.return_mean, s.return_low, s.return_high, s.success);
}

}  // namespace

int run_command(int argc, char** argv) {
  const Args args =
      parse_args(argc, argv, 2, {"plugin-path", "results", "threads", "shard", "points", "cache"},
                 {"quiet", "resume"});
  const fs::path file = experiment_file(args, "run", true);
  // 0 means all cores, as run.threads: 0 does.
  // -1: none given.
  const int threads = int_flag(args, "threads", 0, 1024, -1, "a thread count (0: all cores)");
  // The metadata names the source commit; git takes tens of milliseconds (more than
  // the quick start's computation), so it is asked first, beside loading and the run.
  const auto commit = std::async(std::launch::async, source_commit);
  const Registry registry = load_registry(args);
  // A suite (paper.yaml) lists experiments; every one is checked and prepared before
  // the first is run, so bad input anywhere writes nothing. A stage that reads what an
  // earlier one writes (stage_inputs.h) is checked against it first, and prepared once
  // the files exist.
  const fs::path root = results_root(args);
  std::vector<PreparedRun> runs;
  for (const auto& stage : suite_stages(file)) runs.push_back(load_run(stage, args, registry));
  std::vector<const Experiment*> stages;
  for (const auto& run : runs) stages.push_back(&run.experiment);
  const auto depends = stage_dependencies(stages, root);
  for (std::size_t k = 0; k < runs.size(); ++k) {
    bind_results_root(runs[k].experiment, root);
    if (depends[k].empty()) prepare_run(runs[k], args);
  }
  for (std::size_t k = 0; k < runs.size(); ++k) {
    if (!depends[k].empty()) prepare_run(runs[k], args);
    execute_run(runs[k], args, threads);
  }
  return kExitOk;
}

}  // namespace irl::cli
