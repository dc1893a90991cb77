#include "live/session_log.h"

#include <charconv>
#include <cstring>
#include <fstream>
#include <system_error>

#include <fmt/format.h>

#include "util/errors.h"
#include "results/results.h"

namespace irl::live {

namespace fs = std::filesystem;
using nlohmann::json;

SessionLog::SessionLog(const fs::path& file) : path_(file) {
  file_ = std::fopen(file.c_str(), "ab");
  if (file_ == nullptr)
    throw InputError(fmt::format("{}: cannot open the session log for appending: {}",
                                 file.string(), std::strerror(errno)));
}

SessionLog::~SessionLog() {
  if (file_ != nullptr) std::fclose(file_);
}

void SessionLog::write(const json& line) {
  const std::string text = line.dump() + "\n";
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size() || std::fflush(file_) != 0)
    throw std::runtime_error(
        fmt::format("{}: cannot write the session log: {}", path_.string(), std::strerror(errno)));
}

json random_state_json(const LoopRandomState& s) {
  json out = json::array();
  for (const auto* words : {&s.decisions, &s.availability})
    for (std::uint64_t w : *words) out.push_back(fmt::format("{:016x}", w));
  return out;
}

namespace {

LoopRandomState random_state_from(const json& j, const std::string& where) {
  LoopRandomState s;
  if (!j.is_array() || j.size() != 8)
    throw InputError(where + ": 'random' must be 8 hex words");
  for (std::size_t i = 0; i < 8; ++i) {
    if (!j[i].is_string()) throw InputError(where + ": 'random' must be 8 hex words");
    const std::string text = j[i].get<std::string>();
    std::uint64_t v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v, 16);
    if (ec != std::errc() || end != text.data() + text.size())
      throw InputError(where + ": 'random' must be 8 hex words");
    (i < 4 ? s.decisions : s.availability)[i % 4] = v;
  }
  return s;
}

Experience experience_from(const json& step, const std::string& where) {
  try {
    Experience e;
    e.state = step.at("state").get<int>();
    e.action = step.at("action").get<int>();
    e.reward = step.at("reward").get<double>();
    e.terminal = step.at("terminal").get<bool>();
    if (!e.terminal) {
      e.next_state = step.at("next").get<int>();
      e.next_action = step.at("next_action").get<int>();
    }
    return e;
  } catch (const json::exception& x) {
    throw InputError(fmt::format("{}: a step line lacks a field or has a wrong type ({})", where,
                                 x.what()));
  }
}

}  // namespace

SessionHistory read_session_log(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": no session log here (log.jsonl)");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  SessionHistory history;
  LoggedEpisode current;
  std::size_t pos = 0;
  int line_number = 0;
  while (pos < text.size()) {
    const std::size_t end = text.find('\n', pos);
    ++line_number;
    if (end == std::string::npos) {  // a kill mid-write: the line never ended
      history.partial_line = true;
      break;
    }
    const std::string_view line(text.data() + pos, end - pos);
    pos = end + 1;
    history.complete_bytes = pos;
    const std::string where = fmt::format("{}:{}", file.string(), line_number);
    json j = json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("type") || !j["type"].is_string())
      throw InputError(where + ": not a session log line (a JSON object with a 'type')");
    const std::string type = j["type"].get<std::string>();
    if (type == "step") {
      current.experiences.push_back(experience_from(j, where));
      current.steps.push_back(std::move(j));
    } else if (type == "episode") {
      if (!j.contains("random")) throw InputError(where + ": an episode line lacks 'random'");
      current.random = random_state_from(j["random"], where);
      current.summary = std::move(j);
      history.episodes.push_back(std::move(current));
      current = {};
    } else if (type == "session") {
      history.learning_config = j.value("learning_config", "");
    } else if (type == "resume") {
      history.unfinished_steps += static_cast<int>(current.steps.size());
      current = {};
    }  // other lines (session, notes) carry no learning
  }
  history.unfinished_steps += static_cast<int>(current.steps.size());
  return history;
}

void write_checkpoint(const fs::path& dir, const Environment& env,
                      const std::string& environment_name, const Learner& learner, int episodes) {
  std::string q = "state,action,value\n";
  for (int s = 0; s < env.num_states(); ++s)
    for (int a = 0; a < env.num_actions(); ++a)
      q += fmt::format("{},{},{:.17g}\n", s, a, learner.value(s, a));
  write_file_atomically(dir / "q.csv", q);
  write_file_atomically(dir / "checkpoint.yaml",
                   fmt::format("# The learner after the session's last finished episode; q.csv "
                               "holds its Q table.\nenvironment: {}\nstates: {}\nactions: {}\n"
                               "episodes: {}\n",
                               environment_name, env.num_states(), env.num_actions(), episodes));
}

Checkpoint read_checkpoint(const fs::path& dir, const Environment& env) {
  Checkpoint c;
  const fs::path yaml = dir / "checkpoint.yaml", csv = dir / "q.csv";
  std::ifstream y(yaml);
  if (!y) throw InputError(yaml.string() + ": no checkpoint");
  std::string line;
  int states = -1, actions = -1;
  while (std::getline(y, line)) {
    if (std::sscanf(line.c_str(), "states: %d", &states) == 1) continue;
    if (std::sscanf(line.c_str(), "actions: %d", &actions) == 1) continue;
    std::sscanf(line.c_str(), "episodes: %d", &c.episodes);
  }
  if (states != env.num_states() || actions != env.num_actions())
    throw InputError(fmt::format("{}: a checkpoint of {} states x {} actions; the environment "
                                 "has {} x {}",
                                 yaml.string(), states, actions, env.num_states(),
                                 env.num_actions()));
  std::ifstream q(csv);
  if (!q || !std::getline(q, line) || line != "state,action,value")
    throw InputError(csv.string() + ": not a Q table (header state,action,value)");
  c.q.assign(static_cast<std::size_t>(states) * static_cast<std::size_t>(actions), 0.0);
  std::vector<bool> seen(c.q.size(), false);
  int number = 1;
  while (std::getline(q, line)) {
    ++number;
    int s = 0, a = 0;
    double v = 0;
    char tail = 0;
    if (std::sscanf(line.c_str(), "%d,%d,%lf%c", &s, &a, &v, &tail) != 3 || s < 0 ||
        s >= states || a < 0 || a >= actions)
      throw InputError(fmt::format("{}:{}: expected state,action,value", csv.string(), number));
    const auto i = static_cast<std::size_t>(s) * static_cast<std::size_t>(actions) +
                   static_cast<std::size_t>(a);
    c.q[i] = v;
    seen[i] = true;
  }
  for (bool b : seen)
    if (!b) throw InputError(csv.string() + ": the Q table lacks some (state, action) pairs");
  return c;
}

}  // namespace irl::live
