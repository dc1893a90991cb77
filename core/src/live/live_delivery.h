// Live delivery (docs/live.md, "Advice, in time"): a person's advice reaches the agent
// through the same channel as perfect and recorded advice. Every live modality (keys,
// a microphone and its recogniser, later a camera) delivers (label, confidence,
// recording) to one fusion step, which applies the experiment's integration rule;
// the loop then applies theta_min as it does in `irl run`. The loop calls deliver()
// when it asks (and waits up to the advice window) and volunteered() on every other
// decision (advice the person gave unprompted). One agent only: unlike the other
// channels this one keeps state, behind a mutex shared with the server's threads.
#pragma once

#include <chrono>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "feedback/feedback_channel.h"
#include "irl/integration.h"

namespace irl::live {

/// One modality's part in a decision's advice.
struct ModalityAdvice {
  Prediction prediction;  ///< kNoLabel, 0: the modality gave nothing
  int recording = -1;     ///< the session's utterance number, or -1
  std::string detail;     ///< the recogniser's hypotheses
};

/// One decision's advice as the fusion step saw it (for the page and the log).
struct AdviceRecord {
  bool asked = false;  ///< the agent asked (else the advice came unprompted)
  std::vector<ModalityAdvice> modalities;
  Prediction fused;
  bool accepted = false;  ///< fused confidence above theta_min
  double waited = 0;      ///< seconds the agent waited for it
  double latency = 0;     ///< seconds from the last modality's delivery to the decision
};

struct LiveTiming {
  double advice_window = 3;  ///< seconds the agent waits when it asks
  double fusion_window = 1;  ///< seconds, after a first delivery, to wait for a modality in progress
};

class LiveDelivery final : public FeedbackChannel {
 public:
  using Clock = std::chrono::steady_clock;
  /// Told when the agent starts waiting (`window` seconds) and when advice was fused.
  struct Listener {
    std::function<void(double window)> asking;
    std::function<void(const AdviceRecord&)> fused;
  };

  LiveDelivery(std::vector<std::string> modalities, std::unique_ptr<Integration> integration,
               double theta_min, LiveTiming timing, Listener listener);

  /// Asked: waits for the person's advice (at most the advice window, plus the fusion
  /// window for a modality in progress); no advice gives (kNoLabel, 0).
  Prediction deliver(int advised, Rng& rng) const override;
  /// Unprompted advice pending now, fused (waits only for a modality in progress).
  bool volunteered(Prediction& advice) const override;

  /// The modality `m` has begun (speech started); the fusion waits for it.
  void begin(std::size_t m);
  /// The modality `m` will not deliver after all.
  void cancel(std::size_t m);
  /// The modality `m` delivers; newer advice of a modality replaces older.
  void deliver_modality(std::size_t m, ModalityAdvice advice);
  /// From now on the agent waits for nothing (finish episode, shutting down); undone
  /// by set_waiting(true).
  void set_waiting(bool wait);
  /// While paused the advice window does not run out: the agent keeps waiting.
  void set_paused(bool paused);
  /// At full pace (live.pace 0) the window shrinks while nobody answers: after
  /// kFullWindows unanswered asks in a row, each next window is half the one before,
  /// down to kShortestWindow seconds; any advice (asked for or not) restores the full
  /// window. At another pace every ask waits the whole window.
  void set_full_pace(bool full);
  /// The window the next ask waits, in seconds (the rule above).
  double window() const;
  static constexpr int kFullWindows = 3;
  static constexpr double kShortestWindow = 0.25;
  /// Ends the wait of an open question now (no advice): one step while paused.
  void release();
  /// The advice of the last decision that had any (deliver or volunteered).
  AdviceRecord last() const;
  std::size_t modalities() const { return names_.size(); }

 private:
  struct Slot {
    bool pending = false, in_progress = false;
    ModalityAdvice advice;
    Clock::time_point delivered{};
  };
  bool any_pending() const;
  bool any_in_progress() const;
  /// Waits (lock held) until the pending advice is complete or the deadlines pass;
  /// true if there is advice to fuse.
  bool wait_ready(std::unique_lock<std::mutex>& lock, Clock::time_point deadline) const;
  /// deliver() is waiting for advice (mutex_).
  mutable bool asking_ = false, released_ = false;
  bool paused_ = false;
  bool full_pace_ = false;
  mutable int unanswered_ = 0;  ///< asks in a row that got no advice
  double window_locked() const;
  /// Fuses and clears the pending advice (lock held).
  Prediction fuse(bool asked, Clock::time_point started) const;

  std::vector<std::string> names_;
  std::unique_ptr<Integration> integration_;
  double theta_min_;
  LiveTiming timing_;
  Listener listener_;
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  mutable std::vector<Slot> slots_;
  mutable AdviceRecord last_;
  mutable std::vector<Prediction> scratch_;
  bool waiting_ = true;
};

}  // namespace irl::live
