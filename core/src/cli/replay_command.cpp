// irl replay: trains one agent of one point exactly as irl run does (same seeds, so
// it is the agent of the results), records the requested episode while it is
// trained, and draws it (replay_media.h) so that a person can watch what the robot
// learned. Recording during training rather than re-running a finished agent keeps
// the replay true to the episode in returns.csv: a greedy re-run would show another
// episode than the one the agent actually ran.
#include <charconv>
#include <chrono>
#include <filesystem>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "config/experiment.h"
#include "config/instantiate.h"
#include "results/results.h"
#include "run/runner.h"
#include "cli/commands.h"
#include "cli/frames.h"
#include "cli/replay_media.h"

namespace irl::cli {

namespace fs = std::filesystem;

namespace {

/// Agent `agent` of `point`, trained for its episodes as run_point trains it, with
/// episode `episode` (1-based) recorded.
ReplayEpisode train_and_record(const Point& point, const PointSetup& setup, int agent,
                               int episode) {
  const Environment& env = *setup.environment;
  Agent trained(point, setup, agent);
  InteractiveLoop& loop = trained.loop();
  ReplayEpisode replay;
  replay.point = point.id;
  replay.agent = agent;
  replay.episode = episode;
  replay.episodes = point.run.episodes;
  replay.max_steps = point.run.max_steps;
  replay.environment = &env;
  // Later episodes cannot change the recorded one, so training stops there.
  for (int e = 1; e < episode; ++e) loop.run_episode();
  replay.record = loop.run_episode(replay.steps);
  return replay;
}

}  // namespace

int replay_command(int argc, char** argv) {
  const Args args = parse_args(argc, argv, 2,
                               {"plugin-path", "point", "agent", "episode", "out", "fps", "cache",
                                "session"},
                               {});
  if (args.has("session")) return replay_session(args);
  if (args.positional.size() != 1)
    throw InputError(
        "usage: irl replay FILE [key.path=value ...] [--point ID] [--agent N] [--episode E] "
        "[--out DIR] [--fps F] [--cache DIR]");
  const fs::path file = experiment_file(args, "replay");
  const Registry registry = load_registry(args);
  const Experiment experiment = load_experiment(file, args.overrides, registry);
  // The flag is named before the point is picked: the reference returned points into
  // `experiment`, not into the flag's temporary (GCC 14's -Wdangling-reference).
  const std::optional<std::string> point_flag = args.flag("point");
  const Point& point = pick_point(experiment, point_flag);
  const int agent = int_flag(args, "agent", 0, point.run.agents - 1, 0,
                             fmt::format("an agent of point '{}'", point.id));
  const int episode = int_flag(args, "episode", 1, point.run.episodes, point.run.episodes,
                               "an episode (1-based, as in returns.csv)");
  const int fps = int_flag(args, "fps", 1, 120, 12, "frames per second");
  fs::path dir = args.flag("out") ? fs::path(*args.flag("out"))
                                  : fs::path("results") / experiment.name / "replay" / point.id /
                                        fmt::format("agent{}_episode{}", agent, episode);
  dir = fs::absolute(dir).lexically_normal();
  if (dir.filename().empty()) dir = dir.parent_path();
  // An older replay is replaced; anything else is left alone, as --out may name a
  // folder that holds other things.
  if (fs::exists(dir) && (!fs::is_directory(dir) ||
                          (!fs::is_empty(dir) && !fs::is_regular_file(dir / "trajectory.csv"))))
    throw InputError(fmt::format(
        "--out: {} exists and is not a replay folder (one with trajectory.csv) nor an empty "
        "folder; name a new one",
        dir.string()));

  // Checked on an instance of its own before the point's models are made, as they
  // may take time and write caches.
  view_of(point.environment, *instantiate<Environment>(point.environment, nullptr, point.seed),
          "irl replay");
  const auto start = std::chrono::steady_clock::now();
  // As irl run prepares it: recorded feedback's predictions come from the same cache.
  PredictionOptions options;
  options.cache_dir = args.flag("cache").value_or("cache/predictions");
  const PointSetup setup = prepare_point(point, true, options);

  // The folder is made before training so that an unwritable one costs nothing.
  const fs::path parent = dir.parent_path();
  const fs::path tmp = parent / fmt::format(".tmp.{}.{}", dir.filename().string(), temp_suffix());
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (!ec) {
    fs::remove_all(tmp, ec);
    fs::create_directory(tmp, ec);
  }
  if (ec) throw InputError(fmt::format("--out: cannot create {}: {}", tmp.string(), ec.message()));

  ReplayFiles files;
  ReplayEpisode replay;
  double train_seconds = 0;
  const std::unique_ptr<View> view = view_of(point.environment, *setup.environment, "irl replay");
  try {
    replay = train_and_record(point, setup, agent, episode);
    replay.experiment = experiment.name;
    replay.view = view.get();
    train_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    files = write_replay(replay, tmp, fps);
    rename_into_place(tmp, dir);
  } catch (...) {
    fs::remove_all(tmp, ec);
    throw;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const EpisodeRecord& r = replay.record;
  fmt::print("{}: point '{}', agent {}, episode {} of {}: {} steps, return {:.6g}, {}\n",
             file.string(), point.id, agent, episode, point.run.episodes, r.steps, r.ret,
             r.failure   ? "failed"
             : r.success ? "task done"
                         : "cut off at max_steps");
  fmt::print("  advice offered {}, accepted {}, bypasses {}\n", r.advice_offered, r.advice_accepted,
             r.bypasses);
  fmt::print("  {} frames at {} fps ({:.1f} s); mp4 codec: {}; strip {} x {}\n", files.frames, fps,
             static_cast<double>(files.frames) / fps,
             files.mp4_codec.empty() ? "none opened" : files.mp4_codec, files.strip_width,
             files.strip_height);
  fmt::print("  trained in {:.3f} s, drawn in {:.3f} s\n", train_seconds, seconds - train_seconds);
  fmt::print("replay: {}\n", dir.string());
  for (const auto& name : files.names) fmt::print("  {}\n", (dir / name).string());
  return kExitOk;
}

}  // namespace irl::cli
