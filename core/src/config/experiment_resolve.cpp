// Validating one point: the host's own sections against the host's specifications,
// and each plugin section against its plugin's.
#include <algorithm>
#include <cctype>

#include <fmt/format.h>

#include "config/experiment.h"
#include "config/feedback_settings.h"
#include "config/params_check.h"

namespace irl {

namespace {

const std::vector<ParamSpec>& top_level_specs() {
  static const std::vector<ParamSpec> specs = {
      text("name", "", "experiment name: results go to RESULTS/<name>/ (default: file stem)"),
      text("description", "", "free text"),
      integer("seed", 1, "experiment seed; agent seeds derive from (seed, point, agent)")
          .at_least(0),
  };
  return specs;
}

const std::vector<ParamSpec>& run_specs() {
  static const std::vector<ParamSpec> specs = {
      integer("agents", 100, "independent agents per point").at_least(1).at_most(1000000),
      integer("episodes", 500, "episodes per agent").at_least(1).at_most(100000000),
      integer("max_steps", 100, "steps before an episode is truncated").at_least(1).at_most(1e9),
      integer("threads", 0, "worker threads; 0 uses every core").at_least(0).at_most(1024),
      integer("replicates", 1,
              "runs of the whole pipeline per point, each with its own draw of the banks' "
              "train and test speakers, its own recognisers and its own agents")
          .at_least(1)
          .at_most(1000),
      boolean("save_q", false,
              "write each agent's Q table after its last episode to POINT/q/agent_N.csv "
              "(for the agent_trainer, docs/trainers.md)"),
      choice("returns_format", {"csv", "npy"}, "csv",
             "the per-agent returns as returns.csv (text) or returns.npy (float32, for numpy "
             "and pandas)"),
  };
  return specs;
}

const std::vector<ParamSpec>& affordance_specs() {
  static const std::vector<ParamSpec> specs = {
      real("eta", 1.0, "chance per decision that the contextual-affordance model is available")
          .probability(),
  };
  return specs;
}

const std::vector<ParamSpec>& live_specs() {
  static const std::vector<ParamSpec> specs = {
      choice("ask", {"probability", "always"}, "probability",
             "when the agent asks the person: with feedback.probability per decision, or always"),
      real("advice_window", 3.0, "seconds the agent waits for advice when it asks")
          .at_least(0)
          .at_most(600),
      real("fusion_window", 1.0,
           "seconds the fusion waits, after the first modality's advice, for a modality "
           "still in progress")
          .at_least(0)
          .at_most(60),
      real("pace", 2.0, "steps per second at start, 0.5 to 50; 0: as fast as possible")
          .at_least(0)
          .at_most(50),
      boolean("paused", false, "start paused"),
      real("vad_end", 0.7,
           "seconds of quiet that end an utterance in the page's voice-activity mode")
          .at_least(0.2)
          .at_most(3),
  };
  return specs;
}

// The name of no plugin, for an optional role that is switched off.
constexpr const char* kNone = "none";

struct Role {
  const char* key;
  Kind kind;
  const char* default_plugin;                          // nullptr: the section is required
  const std::vector<ParamSpec>* host_specs = nullptr;  // the host's keys in the section
};

const Role kRoles[] = {
    {"environment", Kind::environment, nullptr},
    {"learner", Kind::learner, nullptr},
    {"trainer", Kind::trainer, "oracle"},
    {"affordance", Kind::affordance, kNone, &affordance_specs()},
};

const char* const kStructuralKeys[] = {"conditions", "sweep", "include"};

}  // namespace

/// The host's own sections and their specifications, for `irl plugins` and docs.
std::vector<std::pair<std::string, const std::vector<ParamSpec>*>> host_sections() {
  return {{"(top level)", &top_level_specs()},
          {"run", &run_specs()},
          {"feedback", &feedback_specs()},
          {"live", &live_specs()}};
}

/// The resolved config without the parameters that only say where a plugin writes
/// (ParamSpec::names_output, the cache folders): moving a cache changes no result, so
/// it changes no point's identity (its config hash, which --resume and merge compare).
static std::string identity_yaml(const Point& point) {
  ConfigNode copy = point.resolved;
  const auto drop = [&copy](const PluginChoice& choice, const std::vector<std::string>& path) {
    if (choice.entry == nullptr) return;
    ConfigNode* node = &copy;
    for (const auto& key : path)
      if (node = node->find(key); node == nullptr || !node->is_mapping()) return;
    for (const auto& spec : choice.descriptor().params)
      if (spec.output) node->erase(spec.name);
  };
  drop(point.environment, {"environment"});
  drop(point.learner, {"learner"});
  drop(point.trainer, {"trainer"});
  drop(point.affordance, {"affordance"});
  drop(point.feedback.integration, {"feedback", "integration"});
  for (const auto& m : point.feedback.modalities)
    drop(m.recognizer, {"feedback", "modalities", m.name, "recognizer"});
  return copy.to_yaml();
}

static PluginChoice resolve_role(const ConfigNode& tree, const Role& role, const Registry& registry,
                                 std::vector<Diagnostic>& problems, ConfigNode& resolved) {
  PluginChoice choice;
  const ConfigNode* section = tree.find(role.key);
  ConfigNode empty = ConfigNode::mapping(tree.origin());
  if (section == nullptr || section->is_null()) {
    if (role.default_plugin == nullptr) {
      problems.push_back({tree.origin(), role.key,
                          fmt::format("missing; add '{}: {{plugin: NAME}}' (known: {})", role.key,
                                      fmt::join(registry.names(role.kind), ", "))});
      return choice;
    }
    empty.set("plugin", ConfigNode::scalar(role.default_plugin, {}), {});
    section = &empty;
  }
  if (!section->is_mapping()) {
    problems.push_back(
        {section->origin(), role.key,
         "expected a mapping with 'plugin' and its parameters, got " + section->type_name()});
    return choice;
  }
  const ConfigNode* plugin = section->find("plugin");
  std::string name = role.default_plugin != nullptr ? role.default_plugin : "";
  Origin origin = section->origin();
  if (plugin != nullptr) {
    if (!plugin->is_scalar()) {
      problems.push_back({plugin->origin(), std::string(role.key) + ".plugin",
                          "expected a plugin name, got " + plugin->type_name()});
      return choice;
    }
    name = plugin->text();
    origin = plugin->origin();
  } else if (name.empty()) {
    problems.push_back(
        {section->origin(), std::string(role.key) + ".plugin",
         fmt::format("missing; known: {}", fmt::join(registry.names(role.kind), ", "))});
    return choice;
  }
  std::vector<ParamSpec> specs;
  const bool optional =
      role.default_plugin != nullptr && std::string_view(role.default_plugin) == kNone;
  if (!optional || name != kNone) {  // an optional role switched off keeps the host's keys only
    choice.entry = registry.find(role.kind, name);
    if (choice.entry == nullptr) {
      std::string message = registry.unknown_message(role.kind, name);
      if (optional) message += "; 'none' switches it off";
      // Plugins are code: an experiment names one, and it is loaded from the search
      // path only, never from a file an experiment points at.
      if (name.find('/') != std::string::npos || name.ends_with(".so"))
        message +=
            "; a plugin is given by its name, not by a file: plugins load only from "
            "the search path (--plugin-path, IRL_PLUGIN_PATH, the build and install "
            "directories)";
      problems.push_back({origin, std::string(role.key) + ".plugin", message});
      return choice;
    }
    specs = choice.descriptor().params;
  }
  if (role.host_specs != nullptr)
    specs.insert(specs.end(), role.host_specs->begin(), role.host_specs->end());
  // Switched off, the plugin's own keys (from an include, say) configure nothing and
  // are left unchecked, so a condition can say `affordance: {plugin: none}` alone.
  std::set<std::string> unchecked{"plugin"};
  if (choice.entry == nullptr)
    for (const auto& e : section->entries()) unchecked.insert(e.key);
  for (const auto& spec : specs) unchecked.erase(spec.name);
  unchecked.insert("plugin");
  ConfigNode out = ConfigNode::mapping({});
  out.set("plugin", ConfigNode::scalar(name, origin), {});
  choice.params = check_params(*section, role.key, specs, unchecked, problems, out);

  resolved.set(role.key, std::move(out), {});
  return choice;
}

static Params check_section(const ConfigNode& tree, const std::string& key,
                            const std::vector<ParamSpec>& specs, std::vector<Diagnostic>& problems,
                            ConfigNode& resolved) {
  const ConfigNode* section = tree.find(key);
  ConfigNode empty = ConfigNode::mapping(tree.origin());
  if (section == nullptr || section->is_null()) section = &empty;
  if (!section->is_mapping()) {
    problems.push_back({section->origin(), key, "expected a mapping, got " + section->type_name()});
    section = &empty;
  }
  ConfigNode out = ConfigNode::mapping({});
  Params params = check_params(*section, key, specs, {}, problems, out);
  resolved.set(key, std::move(out), {});
  return params;
}

Point resolve_point(const RawPoint& raw, const std::string& default_name, const Registry& registry,
                    std::vector<Diagnostic>& problems) {
  const ConfigNode& tree = raw.tree;
  Point point;
  point.id = raw.id;
  point.condition = raw.condition;
  point.assignment = raw.assignment;

  std::set<std::string> sections{"run", "feedback", "live"};
  for (const auto& role : kRoles) sections.insert(role.key);
  for (const char* k : kStructuralKeys) sections.insert(k);
  ConfigNode resolved = ConfigNode::mapping({});
  Params top = check_params(tree, "", top_level_specs(), sections, problems, resolved);
  if (top.has("name") && top.get_text("name").empty())
    resolved.set("name", ConfigNode::scalar(default_name, {}), {});
  // The name becomes a folder under the results root: one plain path component. (A name
  // that is no text, a mapping say, is reported by check_params and left out.)
  const ConfigNode* resolved_name = resolved.find("name");
  const std::string name = resolved_name != nullptr ? resolved_name->text() : "";
  const bool plain =
      !name.empty() && name != "." && name != ".." &&
      std::all_of(name.begin(), name.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
      });
  if (resolved_name != nullptr && !plain) {
    const ConfigNode* node = tree.find("name");
    problems.push_back({node != nullptr ? node->origin() : tree.origin(), "name",
                        "'" + name +
                            "' cannot name a results folder: use letters, digits, '_', "
                            "'-' and '.'"});
  }

  if (top.has("seed")) point.seed = static_cast<std::uint64_t>(top.get_int("seed"));

  const Params run = check_section(tree, "run", run_specs(), problems, resolved);
  if (run.has("agents") && run.has("episodes") && run.has("max_steps") && run.has("threads") &&
      run.has("replicates")) {
    point.run = RunSize{
        static_cast<int>(run.get_int("agents")), static_cast<int>(run.get_int("episodes")),
        static_cast<int>(run.get_int("max_steps")), static_cast<int>(run.get_int("threads")),
        static_cast<int>(run.get_int("replicates"))};
  }
  if (run.has("save_q")) point.run.save_q = run.get_bool("save_q");
  if (run.has("returns_format"))
    point.run.returns_format = returns_format(run.get_text("returns_format"));
  // save_q and returns_format are newer than older results: left out of the resolved
  // config unless given, so that their config hash stays.
  const ConfigNode* run_section = tree.find("run");
  if (ConfigNode* resolved_run = resolved.find("run"); resolved_run != nullptr)
    for (const char* key : {"save_q", "returns_format"})
      if (run_section == nullptr || run_section->find(key) == nullptr) resolved_run->erase(key);
  point.environment = resolve_role(tree, kRoles[0], registry, problems, resolved);
  point.learner = resolve_role(tree, kRoles[1], registry, problems, resolved);
  point.trainer = resolve_role(tree, kRoles[2], registry, problems, resolved);
  point.affordance = resolve_role(tree, kRoles[3], registry, problems, resolved);
  if (point.affordance.params.has("eta")) point.eta = point.affordance.params.get_real("eta");
  point.feedback = resolve_feedback(tree, registry, problems, resolved);
  // A trainer's latency (simulated_user) is in decisions: more than an episode has
  // would never deliver anything.
  if (point.trainer.params.has("latency") &&
      point.trainer.params.get_int("latency") > point.run.max_steps) {
    const ConfigNode* section = tree.find("trainer");
    const ConfigNode* node = section != nullptr ? section->find("latency") : nullptr;
    problems.push_back({node != nullptr ? node->origin() : tree.origin(), "trainer.latency",
                        fmt::format("{} decisions is beyond run.max_steps ({}): the advice "
                                    "would never arrive",
                                    point.trainer.params.get_int("latency"), point.run.max_steps)});
  }
  // Only live sessions read the live section, so other points' configs (and hashes)
  // stay as they were.
  if (point.feedback.delivery == "live" || tree.find("live") != nullptr) {
    const Params live = check_section(tree, "live", live_specs(), problems, resolved);
    if (live.has("ask") && live.has("advice_window") && live.has("fusion_window") &&
        live.has("pace") && live.has("paused") && live.has("vad_end")) {
      point.live = {live.get_text("ask") == "always", live.get_real("advice_window"),
                    live.get_real("fusion_window"), live.get_real("pace"), live.get_bool("paused"),
                    live.get_real("vad_end")};
      if (point.live.pace > 0 && point.live.pace < 0.5) {
        const ConfigNode* pace = tree.find("live") ? tree.find("live")->find("pace") : nullptr;
        problems.push_back({pace != nullptr ? pace->origin() : tree.origin(), "live.pace",
                            fmt::format("{} steps per second: expected 0 (as fast as possible) "
                                        "or 0.5 to 50",
                                        point.live.pace)});
      }
    }
  }
  point.resolved = std::move(resolved);
  point.config_hash = fmt::format("{:016x}", fnv1a(identity_yaml(point)));
  return point;
}

std::uint64_t Point::seed_key() const { return fnv1a(id); }

}  // namespace irl

namespace irl {

PluginChoice resolve_plugin_section(const ConfigNode& tree, const std::string& key, Kind kind,
                                    const char* default_plugin, const Registry& registry,
                                    std::vector<Diagnostic>& problems, ConfigNode& resolved) {
  const Role role{key.c_str(), kind, default_plugin};
  return resolve_role(tree, role, registry, problems, resolved);
}

}  // namespace irl
