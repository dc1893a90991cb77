// irl slurm FILE: an sbatch job array over the experiment's points (M points per
// task, at most K tasks at once, split into several arrays beyond the cluster's
// MaxArraySize), and a merge job; with --submit both are submitted, the merge job
// depending on the arrays (afterok). Each task runs `irl run --points A-B --resume`,
// so a resubmission skips what is done. Logs go to results/<experiment>/slurm/logs/.
#include <unistd.h>

#include <cstdio>
#include <memory>

#include <fmt/format.h>
#include <boost/dll/runtime_symbol_info.hpp>

#include "run/plan.h"
#include "results/results.h"
#include "run/runner.h"
#include "util/shell.h"
#include "config/stage_inputs.h"
#include "cli/commands.h"
#include "util/text_file.h"

namespace irl::cli {

namespace fs = std::filesystem;

/// Runs a command and returns its standard output; a failure is a runtime error.
static std::string capture(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) throw std::runtime_error("cannot run: " + command);
  std::string out;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe.get()) != nullptr) out += buffer;
  const int status = pclose(pipe.release());
  if (status != 0) throw std::runtime_error(fmt::format("'{}' failed: {}", command, out));
  return out;
}

/// The cluster's MaxArraySize (scontrol show config), or Slurm's default 1001.
static long max_array_size() {
  try {
    const std::string config = capture("scontrol show config 2>/dev/null");
    const auto at = config.find("MaxArraySize");
    if (at != std::string::npos) {
      const auto eq = config.find('=', at);
      return std::max(1L, std::stol(config.substr(eq + 1)));
    }
  } catch (const std::exception&) {
  }
  return 1001;
}

static std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

int slurm_command(int argc, char** argv) {
  const Args args = parse_args(
      argc, argv, 2,
      {"plugin-path", "results", "partition", "time", "cpus", "parallel", "chunk", "cache"},
      {"submit"});
  const fs::path file = experiment_file(args, "slurm");
  const long cpus = args.positive("cpus").value_or(1);
  const long chunk = args.positive("chunk").value_or(1);
  const auto parallel = args.positive("parallel");
  const Registry registry = load_registry(args);
  Experiment experiment = load_experiment(file, args.overrides, registry);
  const fs::path root = results_root(args);
  bind_results_root(experiment, root);
  for (const auto& point : experiment.points) prepare_point(point, false);

  const fs::path dir = root / experiment.name;
  const fs::path slurm_dir = fs::absolute(dir / "slurm");
  fs::create_directories(slurm_dir / "logs");
  Plan plan = make_plan(experiment, args.overrides);
  plan.cache = args.flag("cache").value_or("");
  write_plan(dir, plan);

  const long points = static_cast<long>(experiment.points.size());
  const long tasks = (points + chunk - 1) / chunk;
  const long per_array = args.has("submit") ? max_array_size() : 1001;
  const std::string irl = boost::dll::program_location().string();
  std::string run = shell_quote(irl) + " run " + shell_quote(file.string());
  for (const auto& o : args.overrides) run += " " + shell_quote(o);
  run +=
      fmt::format(" --results {} --resume --quiet --threads {}", shell_quote(root.string()), cpus);
  if (auto p = args.flag("plugin-path")) run += " --plugin-path " + shell_quote(*p);
  if (auto c = args.flag("cache")) run += " --cache " + shell_quote(*c);
  const std::string cwd = fs::current_path().string();

  std::string header =
      fmt::format("#!/bin/bash\n#SBATCH --job-name=irl-{}\n#SBATCH --cpus-per-task={}\n",
                  experiment.name, cpus);
  if (auto p = args.flag("partition")) header += fmt::format("#SBATCH --partition={}\n", *p);
  if (auto t = args.flag("time")) header += fmt::format("#SBATCH --time={}\n", *t);

  std::vector<fs::path> scripts;
  for (long offset = 0, k = 0; offset < tasks; offset += per_array, ++k) {
    const long count = std::min(per_array, tasks - offset);
    std::string s = header;
    s += fmt::format("#SBATCH --array=0-{}{}\n", count - 1,
                     parallel ? fmt::format("%{}", *parallel) : "");
    s += fmt::format("#SBATCH --output={}/logs/%A_%a.out\n", slurm_dir.string());
    s += "set -euo pipefail\n";
    s += fmt::format("cd {}\n", shell_quote(cwd));
    s += fmt::format("task=$(( SLURM_ARRAY_TASK_ID + {} ))\n", offset);
    s += fmt::format("first=$(( task * {} ))\nlast=$(( first + {} ))\n", chunk, chunk - 1);
    s += fmt::format("if (( last > {} )); then last={}; fi\n", points - 1, points - 1);
    s += "exec " + run + " --points \"$first-$last\"\n";
    const fs::path script = slurm_dir / fmt::format("array_{}.sbatch", k);
    write_text(script, s);
    scripts.push_back(script);
  }
  const fs::path merge = slurm_dir / "merge.sbatch";
  write_text(merge,
             header + fmt::format("#SBATCH --output={}/logs/merge_%j.out\nset -euo pipefail\n"
                                  "cd {}\nexec {} merge {}\n",
                                  slurm_dir.string(), shell_quote(cwd), shell_quote(irl),
                                  shell_quote(dir.string())));

  fmt::print("{} points in {} tasks of {} ({} array{}); scripts in {}\n", points, tasks, chunk,
             scripts.size(), scripts.size() == 1 ? "" : "s", slurm_dir.string());
  if (!args.has("submit")) {
    for (const auto& s : scripts) fmt::print("  sbatch {}\n", s.string());
    fmt::print("  sbatch --dependency=afterok:<array job ids> {}\n", merge.string());
    return kExitOk;
  }
  std::vector<std::string> ids;
  for (const auto& s : scripts)
    ids.push_back(trimmed(capture("sbatch --parsable " + shell_quote(s.string()))));
  const std::string merge_id =
      trimmed(capture(fmt::format("sbatch --parsable --dependency=afterok:{} {}",
                                  fmt::join(ids, ":"), shell_quote(merge.string()))));
  fmt::print("submitted array job{} {}; merge job {}\n", ids.size() == 1 ? "" : "s",
             fmt::join(ids, " "), merge_id);
  write_text(slurm_dir / "jobs.txt", fmt::format("{}\nmerge {}\n", fmt::join(ids, "\n"), merge_id));
  return kExitOk;
}

}  // namespace irl::cli
