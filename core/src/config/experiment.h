// An experiment file, loaded: includes merged, command-line overrides applied,
// conditions and sweep axes expanded into points, and every point validated against
// the host's and the plugins' parameter specifications before anything runs.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "config/comparison.h"
#include "config/config_node.h"
#include "config/returns_format.h"
#include "irl/hash.h"
#include "registry/registry.h"

namespace irl {

/// The run size.
struct RunSize {
  int agents = 100;
  int episodes = 500;
  int max_steps = 100;
  int threads = 0;  ///< 0: all cores
  int replicates = 1;  ///< runs of the whole pipeline per point (bank draw, recognisers, agents)
  bool save_q = false;  ///< write each agent's final Q table (POINT/q/agent_N.csv)
  ReturnsFormat returns_format = ReturnsFormat::csv;  ///< returns.csv or returns.npy
};

/// A plugin picked for one role, with its validated parameters.
struct PluginChoice {
  const PluginEntry* entry = nullptr;
  Params params;
  const Descriptor& descriptor() const { return *entry->descriptor; }
};

/// One modality of recorded feedback (docs/method.md section 3): a recogniser and the bank of
/// recordings the trainer's advice is drawn from.
struct Modality {
  std::string name;  ///< its key under feedback.modalities ("speech", "gestures")
  PluginChoice recognizer;  ///< entry nullptr: none (a live modality of source keys)
  std::string source;       ///< live delivery: "keys", "microphone" or "camera" (docs/live.md)
  std::filesystem::path bank;  ///< the manifest, as found (see feedback_settings.h)
  Origin origin;               ///< where the bank is named, for messages
};

/// How the trainer's advice reaches the agent (docs/method.md section 2, step 1).
struct FeedbackSettings {
  double probability = 0;  ///< chance per decision that the trainer advises
  double theta_min = 0;    ///< advice is accepted when its confidence exceeds this
  std::string delivery;    ///< "perfect" (the advised class, confidence 1), "recorded", "live"
  std::string type = "advice";   ///< "advice", "evaluation" or "persistent" (docs/trainers.md)
  double evaluation_weight = 0.1;  ///< evaluation: weight of a +1 / -1 rating in the reward
  double retention = 1;            ///< persistent: chance that a remembered advice is used
  /// recorded: how a replicate splits each bank; "speaker" (train and test speakers) or
  /// "teacher" (one speaker's takes; docs/feedback.md, "The teacher split")
  std::string split = "speaker";
  int train_per_class = 4;  ///< teacher: the teacher's takes per class that train
  std::vector<Modality> modalities;  ///< recorded: in the order the experiment lists them
  PluginChoice integration;          ///< recorded: fuses the modalities' predictions
  Origin integration_origin;         ///< where the integration is configured, for messages
};

/// How a live session paces and asks (docs/live.md); used by `irl live` only.
struct LiveSettings {
  bool ask_always = false;     ///< ask on every decision instead of with feedback.probability
  double advice_window = 3;    ///< seconds the agent waits for advice when it asks
  double fusion_window = 1;    ///< seconds the fusion waits for a modality in progress
  double pace = 2;             ///< steps per second at start; 0: as fast as possible
  bool paused = false;         ///< start paused
  double vad_end = 0.7;        ///< seconds of quiet that end an utterance (voice activity)
};

/// One point of the experiment: a condition and one value per sweep axis, resolved.
struct Point {
  std::string id;         ///< "irl", "rl+feedback.theta_min=0.25": also the folder name
  std::string condition;  ///< the condition's name, or "" when there are none
  std::vector<std::pair<std::string, std::string>> assignment;  ///< sweep key, value
  std::uint64_t seed = 1;                                       ///< the experiment seed
  RunSize run;
  FeedbackSettings feedback;
  LiveSettings live;
  PluginChoice environment, learner, trainer;
  PluginChoice affordance;  ///< entry nullptr: no contextual affordances
  double eta = 1;           ///< availability of the affordance model per decision
  /// 1..run.replicates when the point is one replicate of several (its id ends with
  /// "+replicate=N"): its banks are split anew and its agents seeded anew; 0 otherwise.
  int replicate = 0;
  ConfigNode resolved;      ///< every key with its value or default: written as config.yaml
  std::string config_hash;  ///< hash of the resolved config

  /// The key from which this point's agent seeds derive (a hash of its id).
  std::uint64_t seed_key() const;
};

struct Experiment {
  std::string name;
  std::filesystem::path file;
  std::vector<Point> points;
  std::vector<Comparison> comparisons;  ///< the file's `compare:` section
};

/// Loads and validates an experiment. Every problem in every point is collected and
/// thrown as one ConfigError; nothing is created on disk. `settings` (a suite entry's
/// `set:`, dotted keys to values) are applied before `overrides`.
Experiment load_experiment(const std::filesystem::path& file,
                           const std::vector<std::string>& overrides, const Registry& registry,
                           const ConfigNode& settings = ConfigNode{});

/// The raw tree of an experiment file with its includes merged (no validation).
ConfigNode load_with_includes(const std::filesystem::path& file);

/// Applies `key.path=value` overrides to a tree.
void apply_overrides(ConfigNode& tree, const std::vector<std::string>& overrides);
/// Applies a mapping of dotted keys to values (a suite entry's `set:`) to a tree, each
/// at its own origin.
void apply_settings(ConfigNode& tree, const ConfigNode& settings);

/// A point before validation: its id, condition, assignment and tree.
struct RawPoint {
  std::string id, condition;
  std::vector<std::pair<std::string, std::string>> assignment;
  ConfigNode tree;
};

/// Expands conditions x sweep axes (cartesian, first axis outermost).
std::vector<RawPoint> expand_points(const ConfigNode& tree);

/// Validates one raw point against the registry; problems are appended.
Point resolve_point(const RawPoint& raw, const std::string& default_name, const Registry& registry,
                    std::vector<Diagnostic>& problems);

/// Validates the plugin section `key` of `tree` (a mapping: `plugin` and the plugin's
/// parameters) for a plugin of `kind`; `default_plugin` (or nullptr: required).
PluginChoice resolve_plugin_section(const ConfigNode& tree, const std::string& key, Kind kind,
                                    const char* default_plugin, const Registry& registry,
                                    std::vector<Diagnostic>& problems, ConfigNode& resolved);

/// The host's own sections of an experiment file and their specifications.

std::vector<std::pair<std::string, const std::vector<ParamSpec>*>> host_sections();

}  // namespace irl
