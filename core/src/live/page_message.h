// The page's messages (docs/live.md, "The WebSocket protocol"), parsed and bounded at
// the edge: nothing the page sends reaches the session unless it is one of these, with
// every field checked. A refusal is a sentence for the page's error banner.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace irl::live {

/// Text messages longer than this are refused unparsed (every valid one is tiny).
inline constexpr std::size_t kMaxTextMessage = 4096;
/// The longest utterance accepted, in seconds.
inline constexpr double kMaxUtteranceSeconds = 30;

struct KeyAdvice {
  int label;
};
struct SpeechBegin {};
struct SpeechCancel {};
/// The end of an utterance whose audio came in blocks (binary `PCM ` frames).
struct SpeechEnd {};
/// Enrolment (docs/live.md, "Enrolment"): the next recording of the source
/// ("microphone" or "camera") is a take of class `label` (kNoLabel: enrolment stops).
struct Enrol {
  std::string source;
  int label;
};
/// Enrolment of the source is done: its recogniser learns the takes.
struct EnrolDone {
  std::string source;
};
/// What the person meant by one of the session's recordings: utterance N, or gesture N.
struct Correction {
  int recording;  ///< its number in its bank, from 1
  int label;
  bool gesture = false;  ///< a gesture (the camera's bank), else an utterance
};
/// The page's button held while gesturing: pressed (down) or released.
struct GestureHold {
  bool down;
};
struct SetPace {
  double steps_per_second;  ///< 0: as fast as possible, else 0.5 .. 50
};
/// One camera frame (docs/live.md, "Gestures"): the 15 joints of the skeleton format
/// in its joint order, each x, y, z (metres, sensor coordinates) and confidence.
struct SkeletonFrameMessage {
  double t;  ///< seconds on the page's clock, increasing
  std::array<std::array<double, 4>, 15> joints;
};
/// Coordinates further than this from the sensor (metres) are refused.
inline constexpr double kMaxJointDistance = 20;

enum class Control { pause, play, step, finish_episode };

using PageMessage = std::variant<KeyAdvice, SpeechBegin, SpeechCancel, SpeechEnd, Enrol, EnrolDone,
                                 Correction, SetPace, Control,
                                 SkeletonFrameMessage, GestureHold>;

/// The message in `text`, or the reason it is refused (`error` set, result unset).
/// `classes` are the advice classes by label.
std::variant<PageMessage, std::string> parse_page_message(std::string_view text,
                                                          const std::vector<std::string>& classes);

}  // namespace irl::live
