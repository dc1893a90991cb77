// Loading an experiment file: includes, overrides and the expansion into points.
#include <algorithm>
#include <cstdlib>

#include <fmt/format.h>

#include "config/experiment.h"

namespace irl {

namespace fs = std::filesystem;

// An include is looked up beside the including file, then in the current directory,
// then in the project's source tree (so experiments/x.yaml can include configs/y.yaml),
// then in the installed PREFIX/share/irl.
static fs::path find_include(const std::string& name, const fs::path& including,
                             const Origin& origin) {
  const fs::path p(name);
  std::vector<fs::path> tried;
  if (p.is_absolute()) {
    tried.push_back(p);
  } else {
    tried.push_back(including.parent_path() / p);
    tried.push_back(fs::current_path() / p);
    tried.push_back(fs::path(IRL_SOURCE_DIR) / p);
    tried.push_back(installed_data_dir() / p);
  }
  std::error_code error;  // a name the system refuses (too long, say) is not found either
  for (const auto& t : tried)
    if (fs::is_regular_file(t, error)) return t;
  std::vector<std::string> names;
  for (const auto& t : tried) names.push_back(t.lexically_normal().string());
  throw ConfigError(Diagnostic{
      origin, "include",
      fmt::format("include file '{}' not found; tried: {}", name, fmt::join(names, ", "))});
}

static ConfigNode load_recursive(const fs::path& file, const std::string& display,
                                 std::vector<fs::path>& stack) {
  ConfigNode tree = load_yaml_file(file, display);
  if (tree.is_null()) tree = ConfigNode::mapping(Origin{display, 1, 1});
  if (!tree.is_mapping())
    throw ConfigError(Diagnostic{tree.origin(), "", "an experiment file must be a mapping"});
  const ConfigNode* include = tree.find("include");
  if (include == nullptr) return tree;

  std::vector<ConfigNode> names;
  if (include->is_scalar())
    names.push_back(*include);
  else if (include->is_sequence())
    names = include->items();
  else if (!include->is_null())
    throw ConfigError(Diagnostic{include->origin(), "include", "expected a file name or a list"});

  ConfigNode merged = ConfigNode::mapping(tree.origin());
  for (const auto& n : names) {
    if (!n.is_scalar())
      throw ConfigError(Diagnostic{n.origin(), "include", "expected a file name"});
    const fs::path path = find_include(n.text(), file, n.origin());
    const fs::path canonical = fs::weakly_canonical(path);
    if (std::find(stack.begin(), stack.end(), canonical) != stack.end())
      throw ConfigError(Diagnostic{n.origin(), "include", "include cycle through " + n.text()});
    stack.push_back(canonical);
    merged.merge(load_recursive(path, path.lexically_normal().string(), stack));
    stack.pop_back();
  }
  tree.erase("include");
  merged.merge(tree);
  return merged;
}

ConfigNode load_with_includes(const fs::path& file) {
  std::vector<fs::path> stack{fs::weakly_canonical(file)};
  return load_recursive(file, file.string(), stack);
}

void apply_overrides(ConfigNode& tree, const std::vector<std::string>& overrides) {
  for (const auto& o : overrides) {
    const Origin origin{"", 0, 0};
    const std::size_t eq = o.find('=');
    if (eq == std::string::npos || eq == 0)
      throw ConfigError(Diagnostic{origin, o, "an override is written key.path=value"});
    const std::string key = o.substr(0, eq);
    if (split_path(key).front() == "include")
      throw ConfigError(Diagnostic{origin, key, "includes cannot be overridden; edit the file"});

    // A {results}/PATH parameter (stage_inputs.h) is text, not a YAML flow mapping.
    const std::string text = o.substr(eq + 1);
    ConfigNode value = text.rfind("{results}/", 0) == 0 ? ConfigNode::scalar(text, origin)
                                                         : parse_yaml(text, "");
    if (value.is_null()) value = ConfigNode::scalar("", origin);
    tree.set_path(key, std::move(value), origin);
  }
}

void apply_settings(ConfigNode& tree, const ConfigNode& settings) {
  for (const auto& e : settings.entries()) tree.set_path(e.key, e.value, e.key_origin);
}

// Every scalar, list and mapping of a tree.
static std::size_t values_in(const ConfigNode& n) {
  std::size_t count = 1;
  for (const auto& item : n.items()) count += values_in(item);
  for (const auto& e : n.entries()) count += values_in(e.value);
  return count;
}

/// The dotted paths an override sets, down to its scalars and lists (`a: {b: 1}` and
/// `a.b: 1` both set a.b), each with the origin of its key.
static void set_paths(const std::string& path, const ConfigNode& value, const Origin& origin,
                      std::vector<std::pair<std::string, Origin>>& out) {
  if (value.is_mapping() && !value.entries().empty()) {
    for (const auto& e : value.entries()) set_paths(path + "." + e.key, e.value, e.key_origin, out);
    return;
  }
  out.emplace_back(path, origin);
}

/// One path is the other or lies inside it (a.b and a.b.c).
static bool overlapping(const std::string& a, const std::string& b) {
  const auto inside = [](const std::string& x, const std::string& y) {
    return x.size() > y.size() && x.compare(0, y.size(), y) == 0 && x[y.size()] == '.';
  };
  return a == b || inside(a, b) || inside(b, a);
}

static bool valid_condition_name(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
}

std::vector<RawPoint> expand_points(const ConfigNode& tree) {
  ConfigNode base = tree;
  base.erase("conditions");
  base.erase("sweep");
  base.erase("compare");

  struct Condition {
    std::string name;
    const ConfigNode* overrides;
  };
  std::vector<Condition> conditions;
  if (const ConfigNode* c = tree.find("conditions"); c != nullptr && !c->is_null()) {
    if (!c->is_mapping())
      throw ConfigError(Diagnostic{c->origin(), "conditions",
                                   "expected a mapping of condition names to overrides"});
    for (const auto& e : c->entries()) {
      if (!valid_condition_name(e.key))
        throw ConfigError(Diagnostic{e.key_origin, "conditions." + e.key,
                                     "a condition name uses letters, digits, '_' and '-'"});
      if (!e.value.is_mapping() && !e.value.is_null())
        throw ConfigError(Diagnostic{e.value.origin(), "conditions." + e.key,
                                     "expected a mapping of keys to values"});
      conditions.push_back({e.key, &e.value});
    }
  }
  if (conditions.empty()) conditions.push_back({"", nullptr});

  // An axis sets one key (`key: [values]`) or several together, value by value (`name:
  // {key: [values], key: [values]}`, lists of one length): its points are named
  // `name=value of the first key`.
  struct Axis {
    std::string name;
    std::vector<std::string> keys;
    std::vector<Origin> key_origins;
    std::vector<std::vector<ConfigNode>> values;  ///< per key
  };
  std::vector<Axis> axes;
  auto check_key = [](const std::string& key, const Origin& origin) {
    const std::string head = split_path(key).front();
    if (head == "include" || head == "conditions" || head == "sweep" || head == "compare")
      throw ConfigError(Diagnostic{origin, "sweep." + key,
                                   "'" + head + "' cannot be swept; sweep the keys it would set"});
  };
  auto check_values = [](const ConfigNode& list, const std::string& where) {
    if (!list.is_sequence() || list.items().empty())
      throw ConfigError(Diagnostic{list.origin(), where, "expected a non-empty list of values"});
    for (const auto& v : list.items())
      if (!v.is_scalar()) throw ConfigError(Diagnostic{v.origin(), where, "expected a scalar value"});
  };
  if (const ConfigNode* s = tree.find("sweep"); s != nullptr && !s->is_null()) {
    if (!s->is_mapping())
      throw ConfigError(Diagnostic{s->origin(), "sweep", "expected a mapping of keys to lists"});
    for (const auto& e : s->entries()) {
      Axis axis{e.key, {}, {}, {}};
      if (!e.value.is_mapping()) {
        check_key(e.key, e.key_origin);
        check_values(e.value, "sweep." + e.key);
        axis.keys.push_back(e.key);
        axis.key_origins.push_back(e.key_origin);
        axis.values.push_back(e.value.items());
      } else {
        if (!valid_condition_name(e.key))
          throw ConfigError(Diagnostic{e.key_origin, "sweep." + e.key,
                                       "the name of an axis of keys swept together uses letters, "
                                       "digits, '_' and '-'"});
        if (e.value.entries().empty())
          throw ConfigError(Diagnostic{e.value.origin(), "sweep." + e.key,
                                       "expected the keys swept together, each with its list"});
        for (const auto& k : e.value.entries()) {
          const std::string where = "sweep." + e.key + "." + k.key;
          check_key(k.key, k.key_origin);
          check_values(k.value, where);
          if (!axis.values.empty() && k.value.items().size() != axis.values.front().size())
            throw ConfigError(Diagnostic{
                k.value.origin(), where,
                fmt::format("{} values; the keys swept together need lists of one length ({} "
                            "has {})",
                            k.value.items().size(), axis.keys.front(),
                            axis.values.front().size())});
          axis.keys.push_back(k.key);
          axis.key_origins.push_back(k.key_origin);
          axis.values.push_back(k.value.items());
        }
      }
      axes.push_back(std::move(axis));
    }
  }

  // A swept key that a condition also sets would replace the condition's value in
  // every point without a word (two conditions could become one configuration).
  for (const auto& condition : conditions) {
    if (condition.overrides == nullptr) continue;
    std::vector<std::pair<std::string, Origin>> set;
    for (const auto& e : condition.overrides->entries()) set_paths(e.key, e.value, e.key_origin, set);
    for (const auto& axis : axes)
      for (std::size_t k = 0; k < axis.keys.size(); ++k)
        for (const auto& [path, origin] : set)
          if (overlapping(axis.keys[k], path))
            throw ConfigError(Diagnostic{
                axis.key_origins[k], "sweep." + axis.keys[k],
                fmt::format("condition '{}' sets {} too ({}): the sweep would replace the "
                            "condition's value in every point; sweep it in a condition of its "
                            "own, or set it in one place",
                            condition.name, path, origin.where())});
  }

  // Each point is a copy of the tree, checked on its own: a few lines of sweep could
  // otherwise ask for more points than memory holds. (Counted in doubles: no overflow.)
  constexpr double kMaxExpandedValues = 1e6;
  double expanded = static_cast<double>(conditions.size());
  for (const auto& a : axes) expanded *= static_cast<double>(a.values.front().size());
  const std::size_t values = values_in(tree);  // a point holds at most the whole tree
  if (expanded * static_cast<double>(values) > kMaxExpandedValues) {
    const ConfigNode* sweep = tree.find("sweep");
    throw ConfigError(Diagnostic{
        sweep != nullptr ? sweep->origin() : tree.origin(), "sweep",
        fmt::format("{:.0f} points (conditions x sweep values) of up to {} values each are "
                    "more than {:.0f} values to check: split the experiment into several files",
                    expanded, values, kMaxExpandedValues)});
  }

  std::vector<RawPoint> points;
  std::vector<std::size_t> index(axes.size(), 0);
  while (true) {
    for (const auto& condition : conditions) {
      RawPoint p;
      p.condition = condition.name;
      p.tree = base;
      if (condition.overrides != nullptr) {
        for (const auto& e : condition.overrides->entries())
          p.tree.set_path(e.key, e.value, e.key_origin);
      }
      std::vector<std::string> parts;
      if (!condition.name.empty()) parts.push_back(condition.name);
      for (std::size_t a = 0; a < axes.size(); ++a) {
        for (std::size_t k = 0; k < axes[a].keys.size(); ++k) {
          const ConfigNode& v = axes[a].values[k][index[a]];
          p.tree.set_path(axes[a].keys[k], v, axes[a].key_origins[k]);
          p.assignment.emplace_back(axes[a].keys[k], v.text());
        }
        std::string value = axes[a].values.front()[index[a]].text();
        for (char& c : value)
          if (c == '/' || c == ',' || c == '+' || c == ' ') c = '_';
        parts.push_back(axes[a].name + "=" + value);
      }
      p.id = parts.empty() ? "default" : fmt::format("{}", fmt::join(parts, "+"));
      points.push_back(std::move(p));
    }
    std::size_t a = axes.size();
    while (a > 0) {
      --a;
      if (++index[a] < axes[a].values.front().size()) break;
      index[a] = 0;
      if (a == 0) return points;
    }
    if (axes.empty()) return points;
  }
}

Experiment load_experiment(const fs::path& file, const std::vector<std::string>& overrides,
                           const Registry& registry, const ConfigNode& settings) {
  ConfigNode tree = load_with_includes(file);
  apply_settings(tree, settings);
  apply_overrides(tree, overrides);
  Experiment experiment;
  experiment.file = file;
  std::vector<Diagnostic> problems;
  for (const auto& raw : expand_points(tree)) {
    experiment.points.push_back(resolve_point(raw, file.stem().string(), registry, problems));
  }
  std::vector<std::string> conditions;
  for (const auto& p : experiment.points)
    if (!p.condition.empty() &&
        std::find(conditions.begin(), conditions.end(), p.condition) == conditions.end())
      conditions.push_back(p.condition);
  experiment.comparisons = parse_comparisons(tree, conditions, problems);
  // ConfigError reports a problem that recurs in every point once.
  if (!problems.empty()) throw ConfigError(std::move(problems));
  // Replicates: the point again, as points of their own (so that plans, shards, resume
  // and merge treat them as any point), each with an id of its own and so its own seeds.
  std::vector<Point> replicated;
  for (const auto& p : experiment.points)
    if (p.run.replicates != experiment.points.front().run.replicates)
      throw ConfigError(Diagnostic{Origin{file.string()}, "run.replicates",
                                   fmt::format("point '{}' has {} replicates, point '{}' {}: every "
                                               "point of an experiment has the same number",
                                               p.id, p.run.replicates,
                                               experiment.points.front().id,
                                               experiment.points.front().run.replicates)});
  for (auto& p : experiment.points) {
    if (p.run.replicates <= 1) {
      replicated.push_back(std::move(p));
      continue;
    }
    for (int r = 1; r <= p.run.replicates; ++r) {
      Point q = p;
      q.id = fmt::format("{}+replicate={}", p.id, r);
      q.replicate = r;
      q.assignment.emplace_back("replicate", std::to_string(r));
      replicated.push_back(std::move(q));
    }
  }
  experiment.points = std::move(replicated);
  std::vector<std::string> ids;
  const std::string name = experiment.points.front().resolved.find("name")->text();
  for (const auto& p : experiment.points) {
    // A point id names a folder under results/<experiment>/: one path component.
    if (p.id.find('/') != std::string::npos || p.id.find('\0') != std::string::npos ||
        p.id == "." || p.id == ".." || p.id.size() > 200)
      throw ConfigError(Diagnostic{Origin{file.string()}, "sweep",
                                   "the point id '" + p.id + "' cannot name a folder"});
    if (p.resolved.find("name")->text() != name)
      throw ConfigError(Diagnostic{Origin{file.string()}, "name",
                                   "every point must have the experiment's name '" + name +
                                       "'; point '" + p.id + "' has '" +
                                       p.resolved.find("name")->text() + "'"});

    if (std::find(ids.begin(), ids.end(), p.id) != ids.end())
      throw ConfigError(
          Diagnostic{Origin{file.string()}, "sweep",
                     "two points share the id '" + p.id + "' (a value listed twice?)"});
    ids.push_back(p.id);
  }
  experiment.name = experiment.points.front().resolved.find("name")->text();
  return experiment;
}

}  // namespace irl
