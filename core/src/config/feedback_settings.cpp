#include "config/feedback_settings.h"

#include <fmt/format.h>

#include "config/params_check.h"

namespace irl {

namespace fs = std::filesystem;

const std::vector<ParamSpec>& feedback_specs() {
  static const std::vector<ParamSpec> specs = {
      real("probability", 0.3, "chance per decision that the trainer advises").probability(),
      real("theta_min", 0.0, "advice is accepted when its confidence exceeds theta_min")
          .probability(),
      choice("delivery", {"perfect", "recorded", "live"}, "perfect",
             "how advice reaches the agent; perfect: the advised class, confidence 1; "
             "recorded: a recording per modality, recognised and integrated; live: a "
             "person's keys and voice through irl live (docs/live.md)"),
      choice("type", {"advice", "evaluation", "persistent"}, "advice",
             "how the agent uses the trainer's advice (docs/trainers.md); advice: takes the "
             "advised action; evaluation: the trainer rates the last action, +1 or -1 "
             "times evaluation_weight added to the reward; persistent: advice is "
             "remembered for its state and reused when the state recurs"),
      real("evaluation_weight", 0.1,
           "evaluation: the weight of a rating in the reward the learner sees")
          .at_least(0)
          .at_most(1e6),
      real("retention", 1.0,
           "persistent: chance that a remembered advice is used when its state recurs")
          .probability(),
      choice("split", {"speaker", "teacher"}, "speaker",
             "recorded: how each replicate splits a bank (docs/feedback.md); speaker: into "
             "train and test speakers, the manifest's split or, with replicates, a redrawn "
             "one; teacher: one speaker per replicate, its first train_per_class takes of "
             "each class train the recogniser and its other takes are the advice, the "
             "paper's protocol"),
      integer("train_per_class", 4,
              "split teacher: the teacher's takes of each class that train the recognisers "
              "(its lowest take numbers); a bank needs at least one more take of every class")
          .at_least(1)
          .at_most(1000),
  };
  return specs;
}

namespace {

constexpr const char* kIntegrationDefault = "cruz2018";

Modality resolve_modality(const ConfigNode::Entry& entry, const std::string& delivery,
                          const Registry& registry, std::vector<Diagnostic>& problems,
                          ConfigNode& resolved) {
  const std::string key = "feedback.modalities." + entry.key;
  const bool live = delivery == "live";
  const bool recorded = delivery == "recorded";
  Modality m;
  m.name = entry.key;
  m.origin = entry.value.origin();
  if (!entry.value.is_mapping()) {
    problems.push_back({entry.value.origin(), key,
                        "expected a mapping with 'recognizer' and 'bank' (live: 'source'), got " +
                            entry.value.type_name()});
    return m;
  }
  ConfigNode out = ConfigNode::mapping({});
  for (const auto& e : entry.value.entries())
    if (e.key != "recognizer" && e.key != "bank" && e.key != "source")
      problems.push_back(
          {e.key_origin, key + "." + e.key, "unknown key; known: recognizer, bank, source"});
  // A live modality says where its advice comes from (docs/live.md): keys need no
  // recogniser and no bank; a microphone needs a recogniser, and a bank only to train it.
  const ConfigNode* source = entry.value.find("source");
  if (source != nullptr) {
    if (!source->is_scalar() || (source->text() != "keys" && source->text() != "microphone" &&
                                 source->text() != "camera")) {
      problems.push_back({source->origin(), key + ".source",
                          "expected one of: keys, microphone, camera, got '" +
                              (source->is_scalar() ? source->text() : source->type_name()) + "'"});
    } else {
      m.source = source->text();
      out.set("source", *source, {});
    }
  } else if (live) {
    problems.push_back({entry.value.origin(), key + ".source",
                        "missing; a live modality names its source: keys, microphone or camera"});
  }
  if (recorded && m.source == "keys")
    problems.push_back({source->origin(), key + ".source",
                        "source 'keys' is for live delivery only (irl live): recorded "
                        "delivery draws recordings from a bank"});
  if (m.source == "keys") {
    if (const ConfigNode* r = entry.value.find("recognizer"))
      problems.push_back({r->origin(), key + ".recognizer",
                          "keys give the class itself (confidence 1): no recognizer"});
  } else {
    std::vector<Diagnostic> mine;
    m.recognizer = resolve_plugin_section(entry.value, "recognizer", Kind::recognizer, nullptr,
                                          registry, mine, out);
    for (auto& d : mine) {
      d.key = key + "." + d.key;
      problems.push_back(std::move(d));
    }
  }
  const ConfigNode* bank = entry.value.find("bank");
  if (bank == nullptr && !recorded) {
    // Only recorded advice is drawn from a bank; a live recogniser that trains is
    // trained on its train split when one is given.
  } else if (bank == nullptr || !bank->is_scalar() || bank->text().empty()) {
    problems.push_back({bank != nullptr ? bank->origin() : entry.value.origin(), key + ".bank",
                        "expected the path of a bank manifest (manifest.csv)"});
  } else {
    m.origin = bank->origin();
    m.bank = find_bank(bank->text(), bank->origin());
    out.set("bank", *bank, {});
  }
  resolved.set(entry.key, std::move(out), {});
  return m;
}

}  // namespace

fs::path find_bank(const std::string& text, const Origin& origin, std::vector<fs::path>* tried) {
  const fs::path given = text;
  std::vector<fs::path> places{given};
  if (given.is_relative()) {
    if (!origin.file.empty()) places.push_back(fs::path(origin.file).parent_path() / given);
    places.push_back(fs::path(IRL_SOURCE_DIR) / given);
  }
  if (tried != nullptr) *tried = places;
  std::error_code ec;
  for (const auto& p : places)
    if (fs::exists(p, ec)) return p;
  return given;
}

std::string bank_hint(const fs::path& manifest) {
  const std::string name = manifest.string();
  // The virtual banks shaped like the default ones (experiments/claims_map/conditions.yaml).
  if (name.find("virtual_speech") != std::string::npos)
    return "tools/make_virtual_bank --out banks/virtual_speech --takes 15";
  if (name.find("virtual_gestures") != std::string::npos)
    return "tools/make_virtual_bank --out banks/virtual_gestures --takes 4";
  if (name.find("virtual") != std::string::npos) return "tools/make_virtual_bank";
  if (name.find("depth") != std::string::npos) return "tools/make_gesture_bank --depth";
  // experiments/paper_protocol.yaml's banks: more takes per class (docs/feedback.md).
  const std::string folder = manifest.parent_path().empty() ? "." : manifest.parent_path().string();
  if (name.find("speech_teacher") != std::string::npos)
    return "tools/make_speech_bank --takes 8 --out " + folder;
  if (name.find("gestures_teacher") != std::string::npos)
    return "tools/make_gesture_bank --takes 8 --out " + folder;
  if (name.find("speech_people") != std::string::npos) return "tools/make_speech_bank --people";
  if (name.find("gesture") != std::string::npos) return "tools/make_gesture_bank";
  if (name.find("speech") != std::string::npos) return "tools/make_speech_bank";
  return "tools/make_speech_bank or tools/make_gesture_bank";
}

FeedbackSettings resolve_feedback(const ConfigNode& tree, const Registry& registry,
                                  std::vector<Diagnostic>& problems, ConfigNode& resolved) {
  FeedbackSettings settings;
  const ConfigNode* section = tree.find("feedback");
  ConfigNode empty = ConfigNode::mapping(tree.origin());
  if (section == nullptr || section->is_null()) section = &empty;
  if (!section->is_mapping()) {
    problems.push_back(
        {section->origin(), "feedback", "expected a mapping, got " + section->type_name()});
    section = &empty;
  }
  ConfigNode out = ConfigNode::mapping({});
  const Params p = check_params(*section, "feedback", feedback_specs(),
                                {"integration", "modalities"}, problems, out);
  if (p.has("probability") && p.has("theta_min") && p.has("delivery")) {
    settings.probability = p.get_real("probability");
    settings.theta_min = p.get_real("theta_min");
    settings.delivery = p.get_text("delivery");
  }
  if (p.has("type") && p.has("evaluation_weight") && p.has("retention")) {
    settings.type = p.get_text("type");
    settings.evaluation_weight = p.get_real("evaluation_weight");
    settings.retention = p.get_real("retention");
  }
  if (p.has("split") && p.has("train_per_class")) {
    settings.split = p.get_text("split");
    settings.train_per_class = static_cast<int>(p.get_int("train_per_class"));
  }
  // Keys newer than the results they would describe are left out of the resolved
  // config unless the file names them, so that older points keep their config hash.
  for (const char* key : {"type", "evaluation_weight", "retention", "split", "train_per_class"})
    if (section->find(key) == nullptr) out.erase(key);
  if (const ConfigNode* n = section->find("train_per_class");
      n != nullptr && settings.split != "teacher")
    problems.push_back({n->origin(), "feedback.train_per_class",
                        "applies to feedback.split: teacher only; this point splits the banks "
                        "by speaker"});
  if (const ConfigNode* n = section->find("split");
      n != nullptr && settings.split == "teacher" && settings.delivery == "live")
    problems.push_back({n->origin(), "feedback.split",
                        "teacher splits the banks of recorded delivery; irl live trains on a "
                        "bank's manifest split"});
  if (settings.type != "advice" && settings.delivery == "live")
    problems.push_back({section->find("type")->origin(), "feedback.type",
                        "irl live takes advice only (feedback.type: advice)"});
  const ConfigNode* modalities = section->find("modalities");
  const bool recorded = settings.delivery == "recorded";
  const bool live = settings.delivery == "live";
  if (recorded || live || section->find("integration") != nullptr) {
    const ConfigNode* integration = section->find("integration");
    settings.integration_origin = integration != nullptr ? integration->origin() : section->origin();
    if (integration != nullptr && integration->is_mapping() && integration->find("modality"))
      settings.integration_origin = integration->find("modality")->origin();
    std::vector<Diagnostic> mine;
    settings.integration = resolve_plugin_section(*section, "integration", Kind::integration,
                                                  kIntegrationDefault, registry, mine, out);
    for (auto& d : mine) {
      d.key = "feedback." + d.key;
      problems.push_back(std::move(d));
    }
  }
  if (modalities != nullptr && !modalities->is_null()) {
    if (!modalities->is_mapping()) {
      problems.push_back({modalities->origin(), "feedback.modalities",
                          "expected a mapping of modality names to {recognizer, bank}, got " +
                              modalities->type_name()});
    } else {
      ConfigNode list = ConfigNode::mapping({});
      for (const auto& e : modalities->entries())
        settings.modalities.push_back(
            resolve_modality(e, settings.delivery, registry, problems, list));
      out.set("modalities", std::move(list), {});
    }
  }
  if (recorded && settings.modalities.empty())
    problems.push_back({section->origin(), "feedback.modalities",
                        "delivery 'recorded' needs at least one modality: feedback.modalities."
                        "NAME: {recognizer: {plugin: ...}, bank: MANIFEST}"});
  if (live && settings.modalities.empty())
    problems.push_back({section->origin(), "feedback.modalities",
                        "delivery 'live' needs at least one modality: feedback.modalities."
                        "NAME: {source: keys} or {source: microphone|camera, recognizer: {plugin: ...}}"});
  resolved.set("feedback", std::move(out), {});
  return settings;
}

}  // namespace irl
