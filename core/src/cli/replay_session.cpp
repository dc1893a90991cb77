// irl replay --session DIR [--episode E]: an episode of a live session drawn from its
// log (docs/live.md), as irl replay draws an episode of a run. The session's
// config.yaml names the environment; the log's step lines are the episode.
#include <filesystem>

#include <fmt/format.h>

#include "util/errors.h"
#include "config/experiment.h"
#include "config/instantiate.h"
#include "live/session_log.h"
#include "cli/commands.h"
#include "cli/frames.h"
#include "cli/replay_media.h"

namespace irl::cli {

namespace fs = std::filesystem;

int replay_session(const Args& args) {
  if (!args.positional.empty() || !args.overrides.empty())
    throw InputError("usage: irl replay --session DIR [--episode E] [--out DIR] [--fps F]");
  const fs::path session = *args.flag("session");
  if (!fs::is_regular_file(session / "log.jsonl") || !fs::is_regular_file(session / "config.yaml"))
    throw InputError(fmt::format(
        "--session: {} is no live session (it needs log.jsonl and config.yaml)", session.string()));
  const Registry registry = load_registry(args);
  const Experiment experiment = load_experiment(session / "config.yaml", {}, registry);
  const Point& point = experiment.points.front();
  const auto env = instantiate<Environment>(point.environment, nullptr, point.seed);
  const std::unique_ptr<View> view = view_of(point.environment, *env, "irl replay");
  const live::SessionHistory history = live::read_session_log(session / "log.jsonl");
  const int episodes = static_cast<int>(history.episodes.size());
  if (episodes == 0)
    throw InputError(fmt::format("--session: {} has no finished episode yet", session.string()));
  const int episode = int_flag(args, "episode", 1, episodes, episodes,
                               "one of the session's finished episodes");
  const int fps = int_flag(args, "fps", 1, 120, 12, "frames per second");
  const live::LoggedEpisode& logged = history.episodes[static_cast<std::size_t>(episode - 1)];
  ReplayEpisode replay;
  replay.experiment = experiment.name;
  replay.point = "live " + session.filename().string();
  replay.episode = episode;
  replay.episodes = point.run.episodes;
  replay.max_steps = point.run.max_steps;
  replay.environment = env.get();
  replay.view = view.get();
  try {
    for (const auto& step : logged.steps) {
      const int next = step.at("next").get<int>();
      replay.steps.push_back({step.at("state").get<int>(), step.at("action").get<int>(),
                              next < 0 ? kFailedState : next, step.at("reward").get<double>(),
                              step.at("terminal").get<bool>(),
                              step.value("asked", false) || step.value("unprompted", false),
                              step.value("accepted", false), step.value("bypasses", 0)});
      if (replay.steps.back().state < 0 || replay.steps.back().state >= env->num_states() ||
          replay.steps.back().action < 0 || replay.steps.back().action >= env->num_actions() ||
          next >= env->num_states())
        throw InputError(fmt::format("{}: episode {} names a state or action the environment "
                                     "does not have",
                                     (session / "log.jsonl").string(), episode));
    }
    const auto& s = logged.summary;
    replay.record.ret = s.at("return").get<double>();
    replay.record.steps = s.at("steps").get<int>();
    replay.record.success = s.at("success").get<bool>();
    replay.record.failure = s.at("failure").get<bool>();
    replay.record.advice_offered = s.value("advice_offered", 0);
    replay.record.advice_accepted = s.value("advice_accepted", 0);
    replay.record.bypasses = s.value("bypasses", 0);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("{}: episode {}: {}", (session / "log.jsonl").string(), episode,
                                 e.what()));
  }
  fs::path dir = args.flag("out") ? fs::path(*args.flag("out"))
                                  : session / "replay" / fmt::format("episode{}", episode);
  dir = fs::absolute(dir).lexically_normal();
  if (dir.filename().empty()) dir = dir.parent_path();
  fs::create_directories(dir.parent_path());
  const fs::path tmp = dir.parent_path() / fmt::format(".tmp.{}", dir.filename().string());
  fs::remove_all(tmp);
  fs::create_directory(tmp);
  ReplayFiles files;
  try {
    files = write_replay(replay, tmp, fps);
    rename_into_place(tmp, dir);
  } catch (...) {
    fs::remove_all(tmp);
    throw;
  }
  fmt::print("{}: episode {} of {}: {} steps, return {:.6g}\n", session.string(), episode,
             episodes, replay.record.steps, replay.record.ret);
  fmt::print("replay: {}\n", dir.string());
  for (const auto& name : files.names) fmt::print("  {}\n", (dir / name).string());
  return kExitOk;
}

}  // namespace irl::cli
