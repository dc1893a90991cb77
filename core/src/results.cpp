#include "results.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>

#include <fmt/format.h>

#include "stats.h"

namespace irl {

namespace fs = std::filesystem;

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

std::string curve_csv(const PointResult& result) {
  std::string csv =
      "episode,mean,std,ci95_low,ci95_high,success,failure,steps,advice_offered,"
      "advice_accepted,advice_correct,bypasses\n";
  const std::size_t agents = result.agents.size();
  const std::size_t episodes = agents == 0 ? 0 : result.agents[0].size();
  std::vector<double> returns(agents);
  for (std::size_t e = 0; e < episodes; ++e) {
    double success = 0, failure = 0, steps = 0, offered = 0, accepted = 0, correct = 0,
           bypasses = 0;
    for (std::size_t a = 0; a < agents; ++a) {
      const EpisodeRecord& r = result.agents[a][e];
      returns[a] = r.ret;
      success += r.success;
      failure += r.failure;
      steps += r.steps;
      offered += r.advice_offered;
      accepted += r.advice_accepted;
      correct += r.advice_correct;
      bypasses += r.bypasses;
    }
    const MeanCi m = mean_ci(returns);
    const double n = static_cast<double>(agents);
    fmt::format_to(std::back_inserter(csv), "{},{},{},{},{},{},{},{},{},{},{},{}\n", e + 1, m.mean,
                   m.std, m.low, m.high, success / n, failure / n, steps / n, offered / n,
                   accepted / n, correct / n, bypasses / n);
  }
  return csv;
}

std::string returns_csv(const PointResult& result) {
  std::string csv = "agent";
  const std::size_t episodes = result.agents.empty() ? 0 : result.agents[0].size();
  for (std::size_t e = 0; e < episodes; ++e) fmt::format_to(std::back_inserter(csv), ",{}", e + 1);
  csv += '\n';
  for (std::size_t a = 0; a < result.agents.size(); ++a) {
    fmt::format_to(std::back_inserter(csv), "{}", a);
    for (const auto& r : result.agents[a]) fmt::format_to(std::back_inserter(csv), ",{}", r.ret);
    csv += '\n';
  }
  return csv;
}

PointSummary summarize(const Point& point, const PointResult& result) {
  PointSummary s;
  s.id = point.id;
  s.condition = point.condition;
  s.assignment = point.assignment;
  s.agents = static_cast<int>(result.agents.size());
  s.episodes = s.agents == 0 ? 0 : static_cast<int>(result.agents[0].size());
  s.window = std::min(100, s.episodes);
  std::vector<double> per_agent;
  double n = 0;
  for (const auto& agent : result.agents) {
    double sum = 0;
    for (int e = s.episodes - s.window; e < s.episodes; ++e) {
      const EpisodeRecord& r = agent[static_cast<std::size_t>(e)];
      sum += r.ret;
      s.success += r.success;
      s.failure += r.failure;
      s.steps += r.steps;
      s.advice_offered += r.advice_offered;
      s.advice_accepted += r.advice_accepted;
      s.advice_correct += r.advice_correct;
      s.bypasses += r.bypasses;
      n += 1;
    }
    per_agent.push_back(sum / s.window);
  }
  const MeanCi m = mean_ci(per_agent);
  s.return_mean = m.mean;
  s.return_low = m.low;
  s.return_high = m.high;
  for (double* v : {&s.success, &s.failure, &s.steps, &s.advice_offered, &s.advice_accepted,
                    &s.advice_correct, &s.bypasses})
    *v /= n;
  return s;
}

static std::string yaml_quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

static std::string git_commit() {
  const std::string command =
      fmt::format("git -C {} describe --always --dirty --abbrev=40 2>/dev/null", IRL_SOURCE_DIR);
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return "unknown";
  char buffer[64] = {};
  if (std::fgets(buffer, sizeof buffer, pipe.get()) == nullptr) return "unknown";
  std::string commit(buffer);
  while (!commit.empty() && (commit.back() == '\n' || commit.back() == '\r')) commit.pop_back();
  return commit.empty() ? "unknown" : commit;
}

static std::string metadata_yaml(const Experiment& experiment, const Point& point,
                                 const PointResult& result) {
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  std::string y;
  auto line = [&](const std::string& key, const std::string& value) {
    y += key + ": " + value + "\n";
  };
  line("experiment", yaml_quote(experiment.name));
  line("file", yaml_quote(experiment.file.string()));
  line("point", yaml_quote(point.id));
  line("condition", yaml_quote(point.condition));
  y += point.assignment.empty() ? "sweep: {}\n" : "sweep:\n";
  for (const auto& [k, v] : point.assignment)
    y += "  " + yaml_quote(k) + ": " + yaml_quote(v) + "\n";
  line("seed", std::to_string(point.seed));
  line("config_hash", yaml_quote(point.config_hash));
  line("api_version", std::to_string(kApiVersion));
  line("git_commit", yaml_quote(git_commit()));
  y += "plugins:\n";
  for (const auto* choice : {&point.environment, &point.learner, &point.trainer, &point.affordance}) {
    if (choice->entry == nullptr) continue;
    const Descriptor& d = choice->descriptor();
    y += fmt::format("  {}: {{name: {}, version: {}, file: {}, hash: {}}}\n", kind_name(d.kind),
                     yaml_quote(d.name), yaml_quote(d.version),
                     yaml_quote(choice->entry->file.string()),
                     yaml_quote(file_hash(choice->entry->file)));
  }
  line("host", yaml_quote(host));
  line("threads", std::to_string(result.threads));
  line("seconds", fmt::format("{:.6f}", result.seconds));
  line("steps", std::to_string(result.steps));
  line("steps_per_second", fmt::format("{:.0f}", result.steps / std::max(result.seconds, 1e-9)));
  return y;
}

void write_point(const fs::path& experiment_dir, const Experiment& experiment, const Point& point,
                 const PointResult& result) {
  fs::create_directories(experiment_dir);
  const fs::path final_dir = experiment_dir / point.id;
  const fs::path tmp = experiment_dir / fmt::format(".tmp.{}.{}", point.id, getpid());
  fs::remove_all(tmp);
  fs::create_directory(tmp);
  write_text(tmp / "curve.csv", curve_csv(result));
  write_text(tmp / "returns.csv", returns_csv(result));
  write_text(tmp / "config.yaml", point.resolved.to_yaml());
  write_text(tmp / "metadata.yaml", metadata_yaml(experiment, point, result));
  // Move an older result aside first so that the rename is the only visible step.
  const fs::path old = experiment_dir / fmt::format(".old.{}.{}", point.id, getpid());
  if (fs::exists(final_dir)) fs::rename(final_dir, old);
  fs::rename(tmp, final_dir);
  fs::remove_all(old);
}

void write_summary(const fs::path& experiment_dir, const std::vector<PointSummary>& rows) {
  std::string csv = "point,condition";
  std::vector<std::string> axes;
  if (!rows.empty())
    for (const auto& [k, v] : rows[0].assignment) axes.push_back(k);
  for (const auto& k : axes) csv += "," + k;
  csv +=
      ",agents,episodes,window,return_mean,return_ci95_low,return_ci95_high,success,failure,"
      "steps,advice_offered,advice_accepted,advice_correct,bypasses\n";
  for (const auto& r : rows) {
    csv += r.id + "," + r.condition;
    for (const auto& [k, v] : r.assignment) csv += "," + v;
    fmt::format_to(std::back_inserter(csv), ",{},{},{},{},{},{},{},{},{},{},{},{},{}\n", r.agents,
                   r.episodes, r.window, r.return_mean, r.return_low, r.return_high, r.success,
                   r.failure, r.steps, r.advice_offered, r.advice_accepted, r.advice_correct,
                   r.bypasses);
  }
  fs::create_directories(experiment_dir);
  const fs::path tmp = experiment_dir / fmt::format(".summary.csv.{}", getpid());
  write_text(tmp, csv);
  fs::rename(tmp, experiment_dir / "summary.csv");
}

}  // namespace irl
