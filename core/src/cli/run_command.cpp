// irl run and irl validate: load and validate an experiment, then run its points and
// write their results.
#include <filesystem>

#include <fmt/format.h>

#include "../experiment.h"
#include "../results.h"
#include "../runner.h"
#include "commands.h"
#include "progress.h"

namespace irl::cli {

namespace fs = std::filesystem;

Registry load_registry(const Args& args) {
  return Registry::load(plugin_search_path(args.flag("plugin-path").value_or("")));
}

static fs::path experiment_file(const Args& args, const char* command) {
  if (args.positional.size() != 1)
    throw InputError(fmt::format("usage: irl {} FILE [key.path=value ...]", command));
  const fs::path file = args.positional[0];
  if (!fs::is_regular_file(file))
    throw ConfigError(Diagnostic{Origin{file.string()}, "", "no such experiment file"});
  return file;
}

int validate_command(int argc, char** argv) {
  const Args args = parse_args(argc, argv, 2, {"plugin-path"}, {});
  const fs::path file = experiment_file(args, "validate");
  const Registry registry = load_registry(args);
  const Experiment experiment = load_experiment(file, args.overrides, registry);
  for (const auto& point : experiment.points) prepare_point(point, false);
  fmt::print("{}: valid; experiment '{}', {} point(s):\n", file.string(), experiment.name,
             experiment.points.size());
  for (const auto& p : experiment.points)
    fmt::print("  {}  ({} agents x {} episodes, config {})\n", p.id, p.run.agents, p.run.episodes,
               p.config_hash);
  return kExitOk;
}

int run_command(int argc, char** argv) {
  const Args args = parse_args(argc, argv, 2, {"plugin-path", "results", "threads"}, {"quiet"});
  const fs::path file = experiment_file(args, "run");
  const auto threads_flag = args.positive("threads");
  const Registry registry = load_registry(args);
  const Experiment experiment = load_experiment(file, args.overrides, registry);

  // Everything that can be checked is checked before the first folder is created.
  std::vector<PointSetup> setups;
  std::int64_t total_episodes = 0;
  for (const auto& point : experiment.points) {
    setups.push_back(prepare_point(point));
    total_episodes += static_cast<std::int64_t>(point.run.agents) * point.run.episodes;
  }

  const fs::path root = args.flag("results").value_or("results");
  const fs::path dir = root / experiment.name;
  std::vector<PointSummary> summaries;
  {
    Progress progress(static_cast<int>(experiment.points.size()), total_episodes,
                      args.has("quiet"));
    for (std::size_t i = 0; i < experiment.points.size(); ++i) {
      const Point& point = experiment.points[i];
      const int threads = threads_flag ? static_cast<int>(*threads_flag) : point.run.threads;
      const PointResult result = run_point(point, setups[i], threads, progress.episodes());
      write_point(dir, experiment, point, result);
      summaries.push_back(summarize(point, result));
      progress.point_done(point.id);
    }
  }
  write_summary(dir, summaries);
  fmt::print("results: {}\n", dir.string());
  for (const auto& s : summaries)
    fmt::print(
        "  {:<40} return over the last {} episodes {:.4f} [{:.4f}, {:.4f}], success {:.3f}\n", s.id,
        s.window, s.return_mean, s.return_low, s.return_high, s.success);
  return kExitOk;
}

}  // namespace irl::cli
