#include "run/plan.h"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "irl/file_io.h"


namespace irl {

namespace fs = std::filesystem;

const PlanEntry* Plan::find(const std::string& id) const {
  for (const auto& p : points)
    if (p.id == id) return &p;
  return nullptr;
}

Plan make_plan(const Experiment& experiment, const std::vector<std::string>& overrides) {
  Plan plan{experiment.name, experiment.file.string(), overrides, {}, {}, experiment.comparisons};
  for (std::size_t i = 0; i < experiment.points.size(); ++i) {
    const Point& p = experiment.points[i];
    plan.points.push_back({static_cast<int>(i), p.id, p.condition, p.config_hash, p.assignment});
  }
  return plan;
}

void write_plan(const fs::path& experiment_dir, const Plan& plan) {
  auto scalar = [](const std::string& s) { return ConfigNode::scalar(s, {}); };
  ConfigNode root = ConfigNode::mapping({});
  root.set("experiment", scalar(plan.experiment), {});
  root.set("file", scalar(plan.file), {});
  ConfigNode overrides = ConfigNode::sequence({});
  for (const auto& o : plan.overrides) overrides.items().push_back(scalar(o));
  root.set("overrides", overrides, {});
  if (!plan.cache.empty()) root.set("cache", scalar(plan.cache), {});
  ConfigNode points = ConfigNode::sequence({});
  for (const auto& p : plan.points) {
    ConfigNode entry = ConfigNode::mapping({});
    entry.set("index", scalar(std::to_string(p.index)), {});
    entry.set("id", scalar(p.id), {});
    entry.set("condition", scalar(p.condition), {});
    entry.set("config_hash", scalar(p.config_hash), {});
    ConfigNode sweep = ConfigNode::mapping({});
    for (const auto& [k, v] : p.assignment) sweep.set(k, scalar(v), {});
    entry.set("sweep", sweep, {});
    points.items().push_back(entry);
  }
  root.set("points", points, {});
  if (!plan.comparisons.empty()) {
    ConfigNode compare = ConfigNode::mapping({});
    for (const auto& c : plan.comparisons) {
      ConfigNode pair = ConfigNode::sequence({});
      pair.items().push_back(scalar(c.a));
      pair.items().push_back(scalar(c.b));
      compare.set(c.name, pair, {});
    }
    root.set("compare", compare, {});
  }
  fs::create_directories(experiment_dir);
  const std::string text = root.to_yaml();
  const fs::path target = experiment_dir / "plan.yaml";
  {
    // Every task of a job array writes the same plan: leave an identical one alone.
    std::ifstream in(target, std::ios::binary);
    std::ostringstream current;
    current << in.rdbuf();
    if (in && current.str() == text) return;
  }
  write_file_atomically(target, text);
}

std::vector<std::string> folders_outside(const fs::path& experiment_dir, const Plan& plan) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& item : fs::directory_iterator(experiment_dir, ec)) {
    const std::string name = item.path().filename().string();
    if (item.is_directory(ec) && name[0] != '.' && name != "slurm" && name != "replay" &&
        plan.find(name) == nullptr)
      out.push_back(name);
  }
  std::sort(out.begin(), out.end());
  return out;
}

Plan read_plan(const fs::path& experiment_dir) {
  const fs::path file = experiment_dir / "plan.yaml";
  if (!fs::is_regular_file(file))
    throw InputError(
        fmt::format("{}: not an irl results folder (no plan.yaml); give "
                    "results/<experiment>",
                    experiment_dir.string()));
  const ConfigNode root = load_yaml_file(file, file.string());
  auto text = [&](const ConfigNode* n, const char* what) {
    if (n == nullptr || !n->is_scalar())
      throw InputError(fmt::format("{}: malformed plan: '{}' missing", file.string(), what));
    return n->text();
  };
  Plan plan;
  plan.experiment = text(root.find("experiment"), "experiment");
  plan.file = text(root.find("file"), "file");
  if (const ConfigNode* o = root.find("overrides"); o != nullptr && o->is_sequence())
    for (const auto& item : o->items()) plan.overrides.push_back(text(&item, "overrides"));
  if (const ConfigNode* c = root.find("cache")) plan.cache = text(c, "cache");
  const ConfigNode* points = root.find("points");
  if (points == nullptr || !points->is_sequence())
    throw InputError(fmt::format("{}: malformed plan: 'points' missing", file.string()));
  for (const auto& p : points->items()) {
    PlanEntry e;
    e.index = static_cast<int>(plan.points.size());
    e.id = text(p.find("id"), "id");
    e.condition = p.find("condition") != nullptr && p.find("condition")->is_scalar()
                      ? p.find("condition")->text()
                      : "";
    e.config_hash = text(p.find("config_hash"), "config_hash");
    if (const ConfigNode* s = p.find("sweep"); s != nullptr && s->is_mapping())
      for (const auto& kv : s->entries())
        e.assignment.emplace_back(kv.key, text(&kv.value, "sweep"));
    plan.points.push_back(std::move(e));
  }
  if (const ConfigNode* c = root.find("compare"); c != nullptr && c->is_mapping())
    for (const auto& kv : c->entries()) {
      if (!kv.value.is_sequence() || kv.value.items().size() != 2)
        throw InputError(fmt::format("{}: malformed plan: 'compare.{}'", file.string(), kv.key));
      plan.comparisons.push_back({kv.key, text(&kv.value.items()[0], "compare"),
                                  text(&kv.value.items()[1], "compare")});
    }
  return plan;
}

static bool parse_index(const std::string& s, std::size_t& out) {
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return !s.empty() && ec == std::errc() && p == s.data() + s.size();
}

std::vector<std::size_t> select_points(const Experiment& experiment, const std::string& shard,
                                       const std::string& points) {
  const std::size_t n = experiment.points.size();
  std::set<std::size_t> chosen;
  if (points.empty()) {
    for (std::size_t i = 0; i < n; ++i) chosen.insert(i);
  } else {
    std::size_t start = 0;
    while (start <= points.size()) {
      const std::size_t comma = points.find(',', start);
      const std::string item = points.substr(start, comma - start);
      start = comma == std::string::npos ? points.size() + 1 : comma + 1;
      if (item.empty()) continue;
      auto by_id = std::find_if(experiment.points.begin(), experiment.points.end(),
                                [&](const Point& p) { return p.id == item; });
      if (by_id != experiment.points.end()) {
        chosen.insert(static_cast<std::size_t>(by_id - experiment.points.begin()));
        continue;
      }
      std::size_t a = 0, b = 0;
      const std::size_t dash = item.find('-');
      const bool range = dash != std::string::npos && parse_index(item.substr(0, dash), a) &&
                         parse_index(item.substr(dash + 1), b);
      if (range || parse_index(item, a)) {
        if (!range) b = a;
        if (a > b || b >= n)
          throw InputError(
              fmt::format("--points: '{}' is out of range: the experiment has {} "
                          "points, indices 0 to {}",
                          item, n, n - 1));
        for (std::size_t i = a; i <= b; ++i) chosen.insert(i);
        continue;
      }
      std::vector<std::string> ids;
      for (const auto& p : experiment.points) ids.push_back(p.id);
      std::string hint = did_you_mean(item, ids);
      throw InputError(
          fmt::format("--points: no point '{}' in experiment '{}'{}; `irl plan` "
                      "lists them",
                      item, experiment.name, hint.empty() ? "" : " (" + hint + ")"));
    }
  }
  if (!points.empty() && chosen.empty())
    throw InputError("--points: no point named; give ids, indices or ranges A-B");
  if (!shard.empty()) {
    const std::size_t slash = shard.find('/');
    std::size_t i = 0, count = 0;
    if (slash == std::string::npos || !parse_index(shard.substr(0, slash), i) ||
        !parse_index(shard.substr(slash + 1), count) || count == 0)
      throw InputError(fmt::format("--shard: expected I/N with 0 <= I < N, got '{}'", shard));
    if (i >= count)
      throw InputError(
          fmt::format("--shard {}: the shard index must be below {} (shards are "
                      "numbered from 0)",
                      shard, count));
    std::erase_if(chosen, [&](std::size_t p) { return p % count != i; });
  }
  return {chosen.begin(), chosen.end()};
}

}  // namespace irl
