// irl affordance train|eval FILE: the contextual-affordance model of an experiment's
// first point that has one, trained (train) or trained-or-loaded (eval), then scored
// on the (state, action) pairs: the training error per epoch, the share of pairs
// whose outcome is predicted exactly, the fails / does-not-fail confusion table, and
// with --holdout F the same on the share F of pairs kept out of training.
#include <chrono>

#include <fmt/format.h>

#include "config/experiment.h"
#include "config/instantiate.h"
#include "cli/commands.h"
#include "irl/affordance.h"

namespace irl::cli {

namespace fs = std::filesystem;

static void print_accuracy(const char* what, const AffordanceAccuracy& a) {
  fmt::print("{}: {} pairs, {} exactly right ({:.2f}%), mean squared error {:.4g}\n", what, a.pairs,
             a.exact, 100.0 * a.share(), a.mean_squared_error);
  fmt::print("  {:<16} {:>16} {:>16}\n", "", "predicted fails", "predicted ok");
  fmt::print("  {:<16} {:>16} {:>16}\n", "fails", a.fails_predicted_fails, a.fails_predicted_ok);
  fmt::print("  {:<16} {:>16} {:>16}\n", "does not fail", a.ok_predicted_fails, a.ok_predicted_ok);
}

int affordance_command(int argc, char** argv) {
  const Args args = parse_args(argc, argv, 2, {"plugin-path", "holdout", "every"}, {});
  if (args.positional.size() != 2 ||
      (args.positional[0] != "train" && args.positional[0] != "eval"))
    throw InputError(
        "usage: irl affordance train|eval FILE [key=value ...] [--holdout F] [--every N]");
  const bool train = args.positional[0] == "train";
  std::vector<std::string> overrides = args.overrides;
  if (auto h = args.flag("holdout")) overrides.push_back("affordance.holdout=" + *h);
  if (train) overrides.push_back("affordance.retrain=true");
  const int every = static_cast<int>(args.positive("every").value_or(10));

  const fs::path file = args.positional[1];
  if (!fs::is_regular_file(file))
    throw ConfigError(Diagnostic{Origin{file.string()}, "", "no such experiment file"});
  const Registry registry = load_registry(args);
  const ConfigNode tree = [&] {
    ConfigNode t = load_with_includes(file);
    apply_overrides(t, overrides);
    return t;
  }();
  std::vector<Diagnostic> problems;
  const Point* chosen = nullptr;
  std::vector<Point> points;
  for (const auto& raw : expand_points(tree))
    points.push_back(resolve_point(raw, file.stem().string(), registry, problems));
  if (!problems.empty()) throw ConfigError(problems);
  for (const auto& p : points)
    if (p.affordance.entry != nullptr && chosen == nullptr) chosen = &p;
  if (chosen == nullptr)
    throw InputError(file.string() + ": no point uses an affordance model (affordance.plugin)");

  const auto env = instantiate<Environment>(chosen->environment, nullptr, chosen->seed);
  const auto start = std::chrono::steady_clock::now();
  const auto model = instantiate<Affordance>(chosen->affordance, env.get(), chosen->seed);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double holdout =
      chosen->affordance.params.has("holdout") ? chosen->affordance.params.get_real("holdout") : 0;
  const auto pairs = affordance_pairs(*env, holdout, chosen->seed);

  fmt::print("{} on {} (point {}): {} pairs\n", chosen->affordance.descriptor().name,
             chosen->environment.descriptor().name, chosen->id, pairs.size());
  const auto errors = model->training_errors();
  if (!errors.empty()) {
    fmt::print("{:>6}  {}\n", "epoch", "mean squared error");
    for (std::size_t e = 0; e < errors.size(); ++e)
      if (e % static_cast<std::size_t>(every) == 0 || e + 1 == errors.size())
        fmt::print("{:>6}  {:.6g}\n", e, errors[e]);
    fmt::print("trained in {:.2f} s; final mean squared error {:.6g}\n", seconds, errors.back());
  } else {
    fmt::print("not trained in this run (loaded or exact model), {:.3f} s\n", seconds);
  }
  print_accuracy(holdout > 0 ? "trained pairs" : "all pairs",
                 evaluate_affordance(*model, *env, pairs, false));
  if (holdout > 0) print_accuracy("held-out pairs", evaluate_affordance(*model, *env, pairs, true));

  // The cost of one prediction (a forward pass), over every pair many times.
  std::vector<float> effect(static_cast<std::size_t>(env->encoding_size()));
  const int repeats = 2000;
  float sink = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int r = 0; r < repeats; ++r)
    for (const auto& p : pairs) {
      model->predict(p.state, p.action, effect);
      sink += effect[0];
    }
  const double ns =
      std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() /
      (static_cast<double>(repeats) * static_cast<double>(pairs.size()));
  fmt::print("prediction: {:.1f} ns per call ({} calls){}\n", ns, repeats * pairs.size(),
             sink == -1.0f ? " " : "");
  return kExitOk;
}

}  // namespace irl::cli
