// The camera modality of a live session (docs/gestures.md): chunks from the page
// (skeleton frames: MediaPipe Pose in the browser, mapped to the skeleton format), from
// a recording played as the camera (`irl live --sensor FILE`, Recognizer::replay) or
// from a depth camera are rate-limited and fed to the modality recogniser's stream
// (irl/stream.h), which cuts them into gestures; each gesture is saved in the
// session's gesture bank and recognised on a worker thread by the same recogniser
// (gesture_gwr, trained as in `irl run`), then delivered to the fusion step as the
// modality's (label, confidence). What a gesture is, and its file format, are the
// recogniser's.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "irl/recognizer.h"
#include "irl/stream.h"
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

  /// `bank` holds the session's gestures; `recognizer` makes the stream and is used on
  /// the worker thread only. std::invalid_argument if it has no stream.
  LiveGestures(SessionBank& bank, Recognizer& recognizer, Hooks hooks,
               double max_frames_per_second = kMaxFramesPerSecond);
  ~LiveGestures();  ///< stops and joins the worker

  /// One chunk (a frame); thread-safe. Over the rate limit the frame is dropped (a
  /// notice at most once a second says so). Returns whether it showed a person
  /// (StreamEvent::present; false when dropped).
  bool frame(const Chunk& chunk);
  /// The page's hold button pressed or released (RecognizerStream::hold); thread-safe.
  void hold(bool down);
  /// Plays `chunks` (Recognizer::replay) as the camera at their times on the calling
  /// thread; returns early when `stop` is set.
  void play(const std::vector<Chunk>& chunks, const std::atomic<bool>& stop);
  /// Gestures waiting for or in recognition.
  bool busy() const;
  /// Runs `job` on the worker after the gestures queued before it (enrolment: training
  /// a new recogniser while no gesture is recognised); thread-safe.
  void run_on_worker(std::function<void()> job);
  /// From the next gesture on, `recognizer` recognises, and its stream segments (the
  /// one begun is dropped). Call on the worker (from a job of run_on_worker).
  void use(Recognizer& recognizer);

 private:
  void recognise();  // the worker
  void handle(StreamEvent e);  // a stream's event, outside frame_mutex_
  void deliver(const StreamEvent& ended);

  SessionBank& bank_;
  Recognizer* recognizer_;
  Hooks hooks_;
  std::mutex frame_mutex_;
  std::unique_ptr<RecognizerStream> stream_;
  double max_fps_, tokens_;
  Clock::time_point refilled_ = Clock::now(), noticed_{};
  long dropped_ = 0;

  mutable std::mutex queue_mutex_;
  std::condition_variable queue_ready_;
  struct Item {
    int id = 0;
    std::filesystem::path file;
    std::function<void()> job;  ///< set: a job, not a gesture
  };
  std::deque<Item> queue_;
  bool recognising_ = false, stopping_ = false;
  std::thread worker_;
};

}  // namespace irl::live
