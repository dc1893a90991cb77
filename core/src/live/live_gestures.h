// The camera modality of a live session (docs/gestures.md): skeleton frames from the
// page (MediaPipe Pose in the browser, mapped to the skeleton format) or from a
// recorded skeleton played as the camera (`irl live --sensor FILE`) are rate-limited,
// segmented into gestures (gesture_segmenter.h), saved as skeleton CSVs in the
// session's gesture bank, and recognised on a worker thread by the modality's
// recogniser (gesture_gwr, trained as in `irl run`); each gesture is then delivered to
// the fusion step as the modality's (label, confidence).
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include "irl/recognizer.h"
#include "live/gesture_segmenter.h"
#include "live/live_delivery.h"
#include "live/session_bank.h"

namespace irl::live {

/// At most this many frames per second are taken from a source; the rest are dropped.
inline constexpr double kMaxFramesPerSecond = 40;

class LiveGestures final {
 public:
  using Clock = std::chrono::steady_clock;
  /// What the gestures tell the session.
  struct Hooks {
    std::function<void()> began, abandoned;
    /// A gesture recognised: its number in the bank, the prediction, the recogniser's
    /// detail and how long recognition took.
    std::function<void(int gesture, const ModalityAdvice& advice, double seconds)> recognised;
    /// A sentence for the pages (a refusal, a truncation); the session keeps running.
    std::function<void(const std::string& message)> notice;
  };

  /// `bank` holds the session's gestures; `recognizer` is used on the worker thread only.
  LiveGestures(SessionBank& bank, Recognizer& recognizer, Hooks hooks,
               double max_frames_per_second = kMaxFramesPerSecond);
  ~LiveGestures();  ///< stops and joins the worker

  /// One frame at source time `t` (seconds); thread-safe. Over the rate limit the frame
  /// is dropped (a notice at most once a second says so).
  void frame(double t, const gesture::SkeletonFrame& frame);
  /// The page's hold button pressed or released (GestureSegmenter::hold); thread-safe.
  void hold(bool down);
  /// Plays `recording` as the camera at 30 fps, standing still for `still` seconds
  /// before and after it, on the calling thread; returns early when `stop` is set.
  void play(const gesture::SkeletonRecording& recording, double still,
            const std::atomic<bool>& stop);
  /// Gestures waiting for or in recognition.
  bool busy() const;

 private:
  void recognise();  // the worker
  void handle(GestureSegmenter::Result r);  // a segmenter's event, outside frame_mutex_
  void deliver(gesture::SkeletonRecording recording);

  SessionBank& bank_;
  Recognizer& recognizer_;
  Hooks hooks_;
  std::mutex frame_mutex_;
  GestureSegmenter segmenter_;
  double max_fps_, tokens_;
  Clock::time_point refilled_ = Clock::now(), noticed_{};
  long dropped_ = 0;

  mutable std::mutex queue_mutex_;
  std::condition_variable queue_ready_;
  std::deque<std::pair<int, std::filesystem::path>> queue_;
  bool recognising_ = false, stopping_ = false;
  std::thread worker_;
};

}  // namespace irl::live
