// A live session's record (docs/live.md, "The session folder"): log.jsonl, one JSON
// object per line, append-only and flushed line by line, so that a killed server
// leaves a readable session; and the per-episode checkpoint of the learner's Q table.
// The log alone is the truth: every transition the learner learned from (with the
// action it bootstrapped on) and, per finished episode, the loop's random state, so
// that --resume rebuilds the agent exactly by replaying the finished episodes.
#pragma once

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "run/interactive_loop.h"
#include "irl/environment.h"
#include "irl/learner.h"

namespace irl::live {

/// Appends lines to log.jsonl; each is flushed to the system before write() returns.
class SessionLog final {
 public:
  explicit SessionLog(const std::filesystem::path& file);
  ~SessionLog();
  SessionLog(const SessionLog&) = delete;
  SessionLog& operator=(const SessionLog&) = delete;
  void write(const nlohmann::json& line);

 private:
  std::FILE* file_ = nullptr;
  std::filesystem::path path_;
};

/// One finished episode of a session, as its log tells it.
struct LoggedEpisode {
  std::vector<Experience> experiences;  ///< what the learner learned from, in order
  std::vector<nlohmann::json> steps;    ///< the step lines themselves
  nlohmann::json summary;               ///< the episode line
  LoopRandomState random;               ///< the loop's random state after the episode
};

struct SessionHistory {
  std::string learning_config;          ///< from the session line: what the agent learned with
  std::vector<LoggedEpisode> episodes;  ///< finished episodes, in order
  std::size_t complete_bytes = 0;       ///< the log's length up to its last complete line
  int unfinished_steps = 0;             ///< steps of episodes that never finished (dropped)
  bool partial_line = false;            ///< the last line was cut off (dropped)
};

/// Reads a session log. A partial last line is dropped; a malformed line elsewhere is
/// an InputError naming the file and line.
SessionHistory read_session_log(const std::filesystem::path& file);

/// The loop's random state as JSON (hex strings: JSON numbers lose 64-bit integers).
nlohmann::json random_state_json(const LoopRandomState& s);

/// Writes q.csv (state,action,value; 17 significant digits) and checkpoint.yaml
/// (environment, sizes, episodes done), each through a temporary file renamed into
/// place, so a kill leaves the previous checkpoint or this one, never half of one.
void write_checkpoint(const std::filesystem::path& dir, const Environment& env,
                      const std::string& environment_name, const Learner& learner, int episodes);

/// The checkpoint's episode count and Q table (num_states x num_actions, row-major);
/// an InputError if it is missing, damaged or for other sizes.
struct Checkpoint {
  int episodes = 0;
  std::vector<double> q;
};
Checkpoint read_checkpoint(const std::filesystem::path& dir, const Environment& env);

}  // namespace irl::live
