#include "live/page_message.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace irl::live {

using nlohmann::json;

namespace {

using Result = std::variant<PageMessage, std::string>;

/// The class named by `field`, or -1.
int class_of(const json& j, const char* field, const std::vector<std::string>& classes) {
  if (!j.contains(field) || !j[field].is_string()) return -1;
  const std::string name = j[field].get<std::string>();
  const auto it = std::find(classes.begin(), classes.end(), name);
  return it == classes.end() ? -1 : static_cast<int>(it - classes.begin());
}

std::string known_classes(const std::vector<std::string>& classes) {
  return fmt::format("{}", fmt::join(classes, ", "));
}

/// A `skeleton` message: `t` and `joints`, 60 finite numbers.
Result skeleton_frame(const json& j) {
  if (!j.contains("t") || !j["t"].is_number() || !std::isfinite(j["t"].get<double>()) ||
      j["t"].get<double>() < 0)
    return std::string("refused a skeleton frame without a time 't' (seconds, at least 0)");
  if (!j.contains("joints") || !j["joints"].is_array() || j["joints"].size() != 60)
    return std::string(
        "refused a skeleton frame: 'joints' must be 60 numbers (x, y, z, confidence for each "
        "of the 15 joints)");
  SkeletonFrameMessage f{j["t"].get<double>(), {}};
  const json& a = j["joints"];
  for (std::size_t i = 0; i < 60; ++i) {
    if (!a[i].is_number())
      return fmt::format("refused a skeleton frame: joint value {} is not a number", i);
    const double v = a[i].get<double>();
    const bool confidence = i % 4 == 3;
    if (!std::isfinite(v) || (confidence && (v < 0 || v > 1)) ||
        (!confidence && std::abs(v) > kMaxJointDistance))
      return fmt::format(
          "refused a skeleton frame: joint {} {} is {} (coordinates finite, within {} m; "
          "confidence 0 to 1)",
          i / 4, confidence ? "confidence" : std::string(1, "xyz"[i % 4]), a[i].dump(),
          kMaxJointDistance);
    f.joints[i / 4][i % 4] = v;
  }
  return PageMessage{f};
}

}  // namespace

Result parse_page_message(std::string_view text, const std::vector<std::string>& classes) {
  if (text.size() > kMaxTextMessage)
    return fmt::format("refused a text message of {} bytes (at most {})", text.size(),
                       kMaxTextMessage);
  const json j = json::parse(text, nullptr, false);
  if (j.is_discarded()) return std::string("refused a message that is not JSON");
  if (!j.is_object() || !j.contains("type") || !j["type"].is_string())
    return std::string("refused a message that is not a JSON object with a 'type'");
  const std::string type = j["type"].get<std::string>();
  if (type == "advice") {
    const int label = class_of(j, "label", classes);
    if (label < 0)
      return fmt::format("refused advice '{}': not a class; the classes are {}",
                         j.contains("label") ? j["label"].dump() : "(none)",
                         known_classes(classes));
    return PageMessage{KeyAdvice{label}};
  }
  if (type == "speech_begin") return PageMessage{SpeechBegin{}};
  if (type == "speech_cancel") return PageMessage{SpeechCancel{}};
  if (type == "speech_end") return PageMessage{SpeechEnd{}};
  if (type == "enrol" || type == "enrol_done") {
    const std::string source = j.contains("source") && j["source"].is_string() ? j["source"].get<std::string>() : "";
    if (source != "microphone" && source != "camera")
      return fmt::format("refused {} without a 'source' that enrols: microphone or camera", type);
    if (type == "enrol_done") return PageMessage{EnrolDone{source}};
    if (j.contains("label") && j["label"].is_null()) return PageMessage{Enrol{source, -1}};
    const int label = class_of(j, "label", classes);
    if (label < 0)
      return fmt::format("refused enrol for '{}': not a class (or null to stop); the classes are {}",
                         j.contains("label") ? j["label"].dump() : "(none)", known_classes(classes));
    return PageMessage{Enrol{source, label}};
  }
  if (type == "correct") {
    const int label = class_of(j, "label", classes);
    if (label < 0)
      return fmt::format("refused a correction to '{}': not a class; the classes are {}",
                         j.contains("label") ? j["label"].dump() : "(none)",
                         known_classes(classes));
    const bool gesture = j.contains("gesture");
    const char* key = gesture ? "gesture" : "utterance";
    if (!j.contains(key) || !j[key].is_number_integer() || j[key].get<long long>() < 1 ||
        j[key].get<long long>() > 1000000 || (gesture && j.contains("utterance")))
      return std::string(
          "refused a correction without a valid 'utterance' or 'gesture' number (one of them)");
    return PageMessage{Correction{j[key].get<int>(), label, gesture}};
  }
  if (type == "gesture_hold") {
    if (!j.contains("down") || !j["down"].is_boolean())
      return std::string("refused a gesture_hold without a boolean 'down'");
    return PageMessage{GestureHold{j["down"].get<bool>()}};
  }
  if (type == "pace") {
    if (!j.contains("steps_per_second") || !j["steps_per_second"].is_number())
      return std::string("refused a pace without 'steps_per_second'");
    const double v = j["steps_per_second"].get<double>();
    if (!std::isfinite(v) || (v != 0 && (v < 0.5 || v > 50)))
      return fmt::format("refused pace {}: 0.5 to 50 steps per second, or 0 for full pace", v);
    return PageMessage{SetPace{v}};
  }
  if (type == "skeleton") return skeleton_frame(j);
  if (type == "pause") return PageMessage{Control::pause};
  if (type == "play") return PageMessage{Control::play};
  if (type == "step") return PageMessage{Control::step};
  if (type == "finish_episode") return PageMessage{Control::finish_episode};
  return fmt::format(
      "refused a message of unknown type '{}'; known: advice, speech_begin, speech_cancel, "
      "speech_end, enrol, enrol_done, correct, pace, pause, play, step, finish_episode, "
      "skeleton, gesture_hold",
      type.substr(0, 40));
}

}  // namespace irl::live
