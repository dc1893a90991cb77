// irl plan FILE: an experiment's points, each with its index, stable id and config
// hash, printed and written as results/<experiment>/plan.yaml.
#include <fmt/format.h>

#include "run/plan.h"
#include "cli/commands.h"

namespace irl::cli {

namespace fs = std::filesystem;

int plan_command(int argc, char** argv) {
  const Args args = parse_args(argc, argv, 2, {"plugin-path", "results"}, {});
  const fs::path file = experiment_file(args, "plan");
  const Registry registry = load_registry(args);
  const Experiment experiment = load_experiment(file, args.overrides, registry);
  const fs::path dir = results_root(args) / experiment.name;
  const Plan plan = make_plan(experiment, args.overrides);
  write_plan(dir, plan);
  fmt::print("{:>6}  {:<16}  {}\n", "index", "config hash", "point");
  for (const auto& p : plan.points) fmt::print("{:>6}  {:<16}  {}\n", p.index, p.config_hash, p.id);
  fmt::print("plan: {}\n", (dir / "plan.yaml").string());
  return kExitOk;
}

}  // namespace irl::cli
