// irl bench: the per-step cost of the loop (single thread, nanoseconds per
// agent-step) for every point of an experiment, and the wall time of the whole
// experiment on all cores, best and median of several repetitions.
#include <algorithm>
#include <chrono>

#include <fmt/format.h>

#include "config/experiment.h"
#include "run/runner.h"
#include "cli/commands.h"

namespace irl::cli {

namespace fs = std::filesystem;

static double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

int bench_command(int argc, char** argv) {
  const Args args = parse_args(argc, argv, 2, {"plugin-path", "repeat"}, {});
  if (args.positional.size() > 1) throw InputError("usage: irl bench [FILE] [--repeat N]");
  const fs::path file = args.positional.empty()
                            ? fs::path(IRL_SOURCE_DIR) / "experiments" / "rl_vs_irl.yaml"
                            : fs::path(args.positional[0]);
  const int repeat = static_cast<int>(args.positive("repeat").value_or(5));
  const Registry registry = load_registry(args);
  const Experiment experiment = load_experiment(file, args.overrides, registry);
  std::vector<PointSetup> setups;
  for (const auto& point : experiment.points) setups.push_back(prepare_point(point));

  std::atomic<std::int64_t> episodes{0};
  fmt::print("{} ({} repetitions; nothing is written)\n", file.string(), repeat);
  fmt::print("  {:<40} {:>12} {:>12} {:>14}\n", "point, 1 thread", "best ns/step", "median",
             "steps");
  for (std::size_t i = 0; i < experiment.points.size(); ++i) {
    std::vector<double> ns;
    std::int64_t steps = 0;
    for (int r = 0; r < repeat; ++r) {
      const PointResult result = run_point(experiment.points[i], setups[i], 1, episodes);
      ns.push_back(result.seconds * 1e9 / static_cast<double>(result.steps));
      steps = result.steps;
    }
    fmt::print("  {:<40} {:>12.1f} {:>12.1f} {:>14}\n", experiment.points[i].id,
               *std::min_element(ns.begin(), ns.end()), median(ns), steps);
  }
  std::vector<double> walls;
  int threads = 1;
  for (int r = 0; r < repeat; ++r) {
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < experiment.points.size(); ++i) {
      const Point& point = experiment.points[i];
      threads = run_point(point, setups[i], point.run.threads, episodes).threads;
    }
    walls.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  fmt::print("  whole experiment, {} threads: best {:.3f} s, median {:.3f} s\n", threads,
             *std::min_element(walls.begin(), walls.end()), median(walls));
  return kExitOk;
}

}  // namespace irl::cli
