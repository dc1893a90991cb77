#include "results/results.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>

#include <algorithm>
#include <array>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "results/returns_file.h"
#include "util/shell.h"
#include "util/stats.h"
#include "util/yaml_quote.h"
#include "util/text_file.h"

namespace irl {

namespace fs = std::filesystem;

namespace {

/// curve.csv's per-episode rates over the agents, in its column order.
constexpr const char* kRateColumns[] = {"success",        "failure",         "steps",
                                        "advice_offered", "advice_accepted", "advice_correct",
                                        "bypasses"};
constexpr std::size_t kRates = std::size(kRateColumns);

std::array<double, kRates> curve_rates(const EpisodeTotals& t, double agents) {
  const std::int64_t counts[] = {t.success,         t.failure,        t.steps,   t.advice_offered,
                                 t.advice_accepted, t.advice_correct, t.bypasses};
  std::array<double, kRates> rates{};
  for (std::size_t c = 0; c < kRates; ++c) rates[c] = static_cast<double>(counts[c]) / agents;
  return rates;
}

std::array<double*, kRates> rate_fields(PointSummary& s) {
  return {&s.success,         &s.failure,        &s.steps,   &s.advice_offered,
          &s.advice_accepted, &s.advice_correct, &s.bypasses};
}

/// A summary's identity and its window: the last min(100, episodes) episodes.
PointSummary summary_of(const std::string& id, const std::string& condition,
                        const std::vector<std::pair<std::string, std::string>>& assignment,
                        int episodes) {
  PointSummary s;
  s.id = id;
  s.condition = condition;
  s.assignment = assignment;
  s.episodes = episodes;
  s.window = std::min(100, episodes);
  return s;
}

/// The return over the window: per agent its mean, then their mean and 95% interval.
void set_return(PointSummary& s, const std::vector<double>& per_agent) {
  s.agents = static_cast<int>(per_agent.size());
  const MeanCi m = mean_ci(per_agent);
  s.return_mean = m.mean;
  s.return_low = m.low;
  s.return_high = m.high;
}

}  // namespace

std::string curve_csv(const PointResult& result) {
  std::string csv = "episode,mean,std,ci95_low,ci95_high";
  for (const char* c : kRateColumns) csv += fmt::format(",{}", c);
  csv += '\n';
  const auto agents = static_cast<std::size_t>(result.agents);
  const auto episodes = static_cast<std::size_t>(result.episodes);
  // The returns are agent-major; a block of episodes at a time is gathered into columns
  // so that the matrix is read in order.
  constexpr std::size_t kBlock = 64;
  std::vector<double> columns(kBlock * agents);
  const double n = static_cast<double>(agents);
  for (std::size_t first = 0; first < episodes; first += kBlock) {
    const std::size_t block = std::min(kBlock, episodes - first);
    for (std::size_t a = 0; a < agents; ++a)
      for (std::size_t j = 0; j < block; ++j)
        columns[j * agents + a] = result.returns[a * episodes + first + j];
    for (std::size_t j = 0; j < block; ++j) {
      const std::size_t e = first + j;
      const MeanCi m = mean_ci(std::span<const double>(columns.data() + j * agents, agents));
      fmt::format_to(std::back_inserter(csv), "{},{},{},{},{},{}\n", e + 1, m.mean, m.std, m.low,
                     m.high, fmt::join(curve_rates(result.totals[e], n), ","));
    }
  }
  return csv;
}

namespace {

/// A CSV file as a header and rows of numbers.
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  std::size_t column(const fs::path& file, const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw InputError(file.string() + ": no column '" + name + "'");
    return static_cast<std::size_t>(it - header.begin());
  }
};

Table read_table(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": missing");
  Table t;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::vector<std::string> fields = split(line, ',');
    if (number == 1) {
      t.header = fields;
      continue;
    }
    if (fields.size() != t.header.size())
      throw InputError(fmt::format("{}:{}: {} fields, the header has {}", file.string(), number,
                                   fields.size(), t.header.size()));
    std::vector<double> row;
    for (const auto& f : fields) {
      const std::optional<double> v = parse_double(f);
      if (!v)
        throw InputError(
            fmt::format("{}:{}: '{}' is not a finite number", file.string(), number, f));
      row.push_back(*v);
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

}  // namespace

PointSummary summarize_point_dir(const fs::path& point_dir, const PlanEntry& entry) {
  const fs::path curve_file = point_dir / "curve.csv";
  const Table curve = read_table(curve_file);
  PointSummary s =
      summary_of(entry.id, entry.condition, entry.assignment, static_cast<int>(curve.rows.size()));
  if (s.episodes == 0) throw InputError(curve_file.string() + ": no episodes (damaged point)");
  const fs::path returns_file = find_returns_file(point_dir);
  if (returns_file.empty())
    throw InputError((point_dir / "returns.csv").string() + ": missing (nor returns.npy)");
  set_return(s, window_means(returns_file, s.episodes, s.window));
  const auto fields = rate_fields(s);
  for (std::size_t k = 0; k < kRates; ++k) {
    const std::size_t c = curve.column(curve_file, kRateColumns[k]);
    double sum = 0;
    for (int e = s.episodes - s.window; e < s.episodes; ++e)
      sum += curve.rows[static_cast<std::size_t>(e)][c];
    *fields[k] = sum / s.window;
  }
  return s;
}

PointSummary summarize_point(const PointResult& result, const Point& point) {
  PointSummary s = summary_of(point.id, point.condition, point.assignment, result.episodes);
  const bool as_float = point.run.returns_format == ReturnsFormat::npy;
  const auto episodes = static_cast<std::size_t>(result.episodes);
  std::vector<double> per_agent;
  for (std::size_t a = 0; a < static_cast<std::size_t>(result.agents); ++a) {
    double sum = 0;
    for (std::size_t e = episodes - static_cast<std::size_t>(s.window); e < episodes; ++e) {
      const double r = result.returns[a * episodes + e];
      sum += as_float ? static_cast<double>(static_cast<float>(r)) : r;
    }
    per_agent.push_back(sum / s.window);
  }
  set_return(s, per_agent);
  std::array<double, kRates> sums{};
  for (std::size_t e = episodes - static_cast<std::size_t>(s.window); e < episodes; ++e) {
    const auto rates = curve_rates(result.totals[e], static_cast<double>(result.agents));
    for (std::size_t k = 0; k < kRates; ++k) sums[k] += rates[k];
  }
  const auto fields = rate_fields(s);
  for (std::size_t k = 0; k < kRates; ++k) *fields[k] = sums[k] / s.window;
  return s;
}

bool point_complete(const fs::path& point_dir) {
  for (const char* f : {"curve.csv", "config.yaml", "metadata.yaml"})
    if (!fs::is_regular_file(point_dir / f)) return false;
  return !find_returns_file(point_dir).empty();
}

std::string metadata_value(const fs::path& point_dir, const std::string& key) {
  std::ifstream in(point_dir / "metadata.yaml");
  std::string line;
  const std::string prefix = key + ": ";
  while (std::getline(in, line)) {
    if (line.rfind(prefix, 0) != 0) continue;
    std::string v = line.substr(prefix.size());
    std::erase(v, '"');
    return v;
  }
  return "";
}

std::string stored_config_hash(const fs::path& point_dir) {
  return metadata_value(point_dir, "config_hash");
}

static void flatten(const ConfigNode& n, const std::string& prefix,
                    std::vector<std::pair<std::string, std::string>>& out) {
  if (n.is_mapping()) {
    for (const auto& e : n.entries())
      flatten(e.value, prefix.empty() ? e.key : prefix + "." + e.key, out);
  } else {
    std::string text = n.is_scalar() ? n.text() : n.to_yaml();
    while (!text.empty() && text.back() == '\n') text.pop_back();
    out.emplace_back(prefix, text);
  }
}

std::vector<std::string> config_differences(const ConfigNode& before, const ConfigNode& after) {
  std::vector<std::pair<std::string, std::string>> a, b;
  flatten(before, "", a);
  flatten(after, "", b);
  std::vector<std::string> lines;
  auto value_in = [](const auto& list, const std::string& key) -> std::optional<std::string> {
    for (const auto& [k, v] : list)
      if (k == key) return v;
    return std::nullopt;
  };
  for (const auto& [k, v] : b) {
    const auto old = value_in(a, k);
    if (!old)
      lines.push_back(fmt::format("{}: (absent) -> {}", k, v));
    else if (*old != v)
      lines.push_back(fmt::format("{}: {} -> {}", k, *old, v));
  }
  for (const auto& [k, v] : a)
    if (!value_in(b, k)) lines.push_back(fmt::format("{}: {} -> (absent)", k, v));
  return lines;
}

void remove_leftovers(const fs::path& experiment_dir, const std::string& id) {
  std::error_code ec;
  if (!fs::is_directory(experiment_dir, ec)) return;
  const std::string mine = temp_suffix();
  const std::string host = mine.substr(0, mine.rfind('.'));
  for (const auto& item : fs::directory_iterator(experiment_dir, ec)) {
    const std::string name = item.path().filename().string();
    for (const std::string kind : {".tmp.", ".old."}) {
      const std::string prefix = kind + id + ".";
      if (name.rfind(prefix, 0) != 0) continue;
      // <host>.<pid>: only this host's, and only of processes that are gone (other
      // shards may be writing theirs right now).
      const std::string rest = name.substr(prefix.size());
      const std::size_t dot = rest.rfind('.');
      if (dot == std::string::npos || rest.substr(0, dot) != host) continue;
      const std::string pid = rest.substr(dot + 1);
      if (pid.empty() || !std::all_of(pid.begin(), pid.end(), ::isdigit)) continue;
      if (kill(static_cast<pid_t>(std::stol(pid)), 0) == 0 || errno != ESRCH) continue;
      // A run killed between its two renames left the previous result aside: restore it.
      if (kind == ".old." && !fs::exists(experiment_dir / id, ec))
        fs::rename(item.path(), experiment_dir / id, ec);
      else
        fs::remove_all(item.path(), ec);
    }
  }
}

static std::string ask_git_for_commit() {
  const std::string command = fmt::format(
      "git -C {} describe --always --dirty --abbrev=40 2>/dev/null", shell_quote(IRL_SOURCE_DIR));
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return "unknown";
  char buffer[64] = {};
  if (std::fgets(buffer, sizeof buffer, pipe.get()) == nullptr) return "unknown";
  std::string commit(buffer);
  while (!commit.empty() && (commit.back() == '\n' || commit.back() == '\r')) commit.pop_back();
  return commit.empty() ? "unknown" : commit;
}

// Asked once per process: git takes tens of milliseconds, and every point's metadata
// names the commit.
std::string source_commit() {
  static const std::string commit = ask_git_for_commit();
  return commit;
}

std::string metadata_yaml(const Experiment& experiment, const Point& point,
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
  line("git_commit", yaml_quote(source_commit()));
  y += "plugins:\n";
  for (const auto* choice :
       {&point.environment, &point.learner, &point.trainer, &point.affordance}) {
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
  return y + result.feedback_metadata;
}

PointWriter::PointWriter(const fs::path& experiment_dir, const Point& point)
    : experiment_dir_(experiment_dir),
      tmp_(experiment_dir / fmt::format(".tmp.{}.{}", point.id, temp_suffix())) {
  fs::create_directories(experiment_dir);
  fs::remove_all(tmp_);
  fs::create_directory(tmp_);
  returns_ = std::make_unique<ReturnsWriter>(tmp_ / returns_file_name(point.run.returns_format),
                                             point.run.returns_format, point.run.agents,
                                             point.run.episodes);
}

PointWriter::~PointWriter() {
  if (finished_) return;
  returns_.reset();
  std::error_code ignored;
  fs::remove_all(tmp_, ignored);
}

void PointWriter::finish(const Experiment& experiment, const Point& point,
                         const PointResult& result) {
  returns_->close();
  write_text(tmp_ / "curve.csv", curve_csv(result));
  write_text(tmp_ / "config.yaml", point.resolved.to_yaml());
  write_text(tmp_ / "metadata.yaml", metadata_yaml(experiment, point, result));
  if (!result.q_tables.empty()) {
    fs::create_directory(tmp_ / "q");
    for (std::size_t a = 0; a < result.q_tables.size(); ++a)
      write_text(tmp_ / "q" / fmt::format("agent_{}.csv", a), result.q_tables[a]);
  }
  // Move an older result aside first, then rename the new one into place; a run killed
  // in between leaves the older one in .old.*, which the next run restores.
  const fs::path final_dir = experiment_dir_ / point.id;
  const fs::path old = experiment_dir_ / fmt::format(".old.{}.{}", point.id, temp_suffix());
  if (fs::exists(final_dir)) fs::rename(final_dir, old);
  fs::rename(tmp_, final_dir);
  finished_ = true;
  fs::remove_all(old);
}

void write_summary(const fs::path& experiment_dir, const std::vector<PointSummary>& rows) {
  std::string csv = "point,condition";
  std::vector<std::string> axes;
  if (!rows.empty())
    for (const auto& [k, v] : rows[0].assignment) axes.push_back(k);
  for (const auto& k : axes) csv += "," + k;  // sweep keys are plain dotted names
  csv +=
      ",agents,episodes,window,return_mean,return_ci95_low,return_ci95_high,success,failure,"
      "steps,advice_offered,advice_accepted,advice_correct,bypasses";
  // Replicates of a point (ids ending in +replicate=N): each row also gives the mean
  // over its point's replicates and the 95% interval over replicates.
  auto family = [](const std::string& id) {
    const auto at = id.rfind("+replicate=");
    return at == std::string::npos ? id : id.substr(0, at);
  };
  std::map<std::string, std::vector<double>> replicate_means;
  for (const auto& r : rows) replicate_means[family(r.id)].push_back(r.return_mean);
  const bool replicated = std::any_of(rows.begin(), rows.end(),
                                      [&](const PointSummary& r) { return family(r.id) != r.id; });
  if (replicated) csv += ",replicates,replicate_mean,replicate_ci95_low,replicate_ci95_high";
  csv += "\n";
  auto field = [](const std::string& v) {
    if (v.find_first_of(",\"\n") == std::string::npos) return v;
    std::string q = "\"";
    for (char c : v) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
  };
  for (const auto& r : rows) {
    csv += field(r.id) + "," + field(r.condition);
    for (const auto& [k, v] : r.assignment) csv += "," + field(v);
    fmt::format_to(std::back_inserter(csv), ",{},{},{},{},{},{},{},{},{},{},{},{},{}\n", r.agents,
                   r.episodes, r.window, r.return_mean, r.return_low, r.return_high, r.success,
                   r.failure, r.steps, r.advice_offered, r.advice_accepted, r.advice_correct,
                   r.bypasses);
    if (replicated) {
      const auto& means = replicate_means[family(r.id)];
      const MeanCi m = mean_ci(means);
      csv.pop_back();  // the newline
      fmt::format_to(std::back_inserter(csv), ",{},{},{},{}\n", means.size(), m.mean, m.low,
                     m.high);
    }
  }
  write_file_atomically(experiment_dir / "summary.csv", csv);
}

}  // namespace irl
