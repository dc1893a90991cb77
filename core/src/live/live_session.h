// One live session (docs/live.md): agent 0 of an experiment's point learning in real
// time while a person advises it through the page. The agent runs on the thread that
// calls run(); the server's thread hands it the page's messages (on_message), which
// are parsed and bounded before anything reaches the agent; a worker thread
// recognises utterances. The loop, learner, trainer, affordance model, integration
// rule and theta_min are those of `irl run` (same seeds: agent 0 of the point); only
// the channel (LiveDelivery) and an observer that paces and shows each step differ.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "config/experiment.h"
#include "run/interactive_loop.h"
#include "irl/affordance.h"
#include "irl/recognizer.h"
#include "live/live_delivery.h"
#include "live/live_gestures.h"
#include "live/page_message.h"
#include "live/session_bank.h"
#include "live/session_log.h"

namespace irl::live {

/// Where the session's messages go: to one page (client > 0) or all (client 0).
struct Outbox {
  std::function<void(int client, std::string json)> text;
};

/// What the pages are shown now: the step being decided or just executed.
struct ShownStep {
  int from = 0;  ///< the state
  int to = 0;    ///< the state after the step: `from` while deciding, kFailedState when failed
  int action = -1;
  bool executed = false, failed = false, final = false, advised = false, asked = false;
  std::string advice_note;  ///< what became of advice not taken (advice_note())
  int bypasses = 0, episode = 0, step = 0;
  double ret = 0;
  std::chrono::steady_clock::time_point since{};  ///< when this view began
  double seconds = 0;                             ///< how long a step takes now (0: full pace)
  std::uint64_t version = 0;                      ///< changes whenever the view does
};

struct SessionOptions {
  std::filesystem::path dir;  ///< the session folder (exists)
  std::string name;           ///< its name, also the speaker in its manifest
  bool resume = false;        ///< continue the session logged in `dir`
  bool wait_for_page = true;  ///< the agent starts when the first page connects
};

/// Takes of each class the page asks for when a person enrols (4, as in the paper).
inline constexpr int kEnrolTakes = 4;

class LiveSession final {
 public:
  using Clock = std::chrono::steady_clock;
  /// Creates the agent's parts (as `irl run` does for agent 0), the recognisers of the
  /// microphone modalities (trained on their banks' train splits) and the session's
  /// files; with `resume`, replays the logged episodes into the learner and checks the
  /// result against the checkpoint.
  LiveSession(const Experiment& experiment, const Point& point, SessionOptions options,
              Outbox outbox);
  ~LiveSession();

  /// Runs the remaining episodes on this thread; returns when they are done or stop()
  /// was called (an unfinished episode is not logged as finished).
  void run();
  /// Makes run() return soon (from any thread).
  void stop();
  /// What feeds the camera modality from the server's side (`irl live --sensor`, a depth
  /// camera): run on a thread of its own once the agent has started, with the session's
  /// gestures; it returns when `stop` is set (or when it has nothing more to play).
  using CameraSource = std::function<void(LiveGestures& gestures, const std::atomic<bool>& stop)>;
  /// Starts `source`; false if the experiment has no camera modality.
  bool play_sensor(CameraSource source);

  /// A page connected: it is sent `hello`.
  void on_open(int client);
  /// A page's socket closed: an utterance it was streaming in is dropped.
  void on_close(int client);
  /// A page's message; a refused one is answered with an `error` to that page.
  void on_message(int client, bool binary, std::string_view data);

  ShownStep view() const;
  const Environment& environment() const { return *environment_; }
  int episodes_done() const { return episodes_done_.load(); }

 private:
  class Observer;
  class LoggingLearner;
  /// A job of the speech worker, in the order the page sent it.
  struct SpeechJob {
    enum class Kind { file, begin, audio, end, cancel, retrain };
    Kind kind = Kind::file;
    int id = 0;                  ///< file: the utterance's number in the bank
    std::filesystem::path file;  ///< file: the saved WAV
    Chunk audio;                 ///< audio: one block (chunk_kind::audio)
    static SpeechJob of(Kind kind, int id = 0, std::filesystem::path file = {}) {
      SpeechJob job;
      job.kind = kind;
      job.id = id;
      job.file = std::move(file);
      return job;
    }
  };

  /// The class's name, or null for no label.
  nlohmann::json class_json(int label) const;
  void send(int client, const nlohmann::json& message) const;
  void error(int client, const std::string& message) const;
  void control(int client, const PageMessage& message);
  void recognise_utterances();  // the speech worker
  void run_speech_job(SpeechJob& job);  // on the worker
  /// A recognised utterance to the bank, the pages and the fusion step.
  void deliver_utterance(int id, const Recognition& r, double seconds);
  /// The page's audio: a whole utterance (a WAV) or a block of one (`PCM ` and samples).
  void on_audio(int client, std::string_view data);
  void queue_speech(SpeechJob job);
  /// The recogniser of `modality`, trained on its bank's train split as in `irl run`.
  std::unique_ptr<Recognizer> trained_recognizer(const Modality& modality) const;
  // Enrolment (live_session_enrol.cpp).
  void on_enrol(int client, const Enrol& enrol);
  void on_enrol_done(int client, const EnrolDone& done);
  /// The class of the take the person is asked for on modality `m` (kNoLabel: none),
  /// taken: it is asked for once. Called as a recording is recognised, before the pages
  /// hear of it (the page asks for the next take when it has heard).
  int enrolment_label(std::size_t m);
  /// Recording `id` of `bank` becomes a take of `label` (not advice: the fusion stops
  /// waiting for it), and the pages are told.
  void enrol_take(std::size_t m, SessionBank& bank, int id, const char* kind, int label);
  /// A new recogniser of modality `m` trained on the takes of `bank`, or nullptr with
  /// the reason sent to the pages; `seconds` the training took.
  std::unique_ptr<Recognizer> enrolled_recognizer(std::size_t m, const SessionBank& bank);
  /// The camera modality's gestures: recognised ones to the fusion step and the pages.
  void start_gestures();
  /// A skeleton frame from a page.
  void on_skeleton(int client, const SkeletonFrameMessage& frame);
  nlohmann::json hello() const;
  /// Waits before executing a decided step: pace, pause, single steps.
  void pace_step();
  /// True if the pages should be sent this step: always but at full pace, where steps
  /// are thinned to one in 33 ms unless `always` (a terminal step, or one that took
  /// advice: the person who gave it is waiting to see the decision).
  bool show_step(bool always);
  /// Sets the table view to a step being decided or just executed.
  void show(const StepRecord& step, bool executed, double ret, int episode, int n,
            const std::string& advice_note);
  void resume_from_log();
  void write_metadata(double seconds) const;

  const Experiment& experiment_;
  const Point& point_;
  SessionOptions options_;
  Outbox outbox_;
  std::vector<std::string> classes_;
  std::unique_ptr<Environment> environment_;
  std::unique_ptr<Affordance> affordance_;
  std::unique_ptr<Learner> learner_;
  std::unique_ptr<Trainer> trainer_;
  std::unique_ptr<LoggingLearner> logging_learner_;
  std::unique_ptr<LiveDelivery> channel_;
  std::unique_ptr<InteractiveLoop> loop_;
  std::unique_ptr<SessionLog> log_;
  std::unique_ptr<SessionBank> bank_;
  std::unique_ptr<Observer> observer_;

  std::optional<std::size_t> keys_, microphone_;  ///< modality indices by source
  std::unique_ptr<Recognizer> recognizer_;        ///< the microphone modality's
  /// recognizer_'s stream (nullptr: it decodes whole recordings), used on the worker only.
  std::unique_ptr<RecognizerStream> speech_stream_;
  bool speech_streams_ = false;
  long speech_samples_ = 0;  ///< of the utterance streaming in (the server's thread)
  int speech_client_ = 0;    ///< the page whose utterance is streaming in (0: none)
  std::thread speech_worker_;
  std::deque<SpeechJob> speech_jobs_;
  std::mutex speech_mutex_;
  std::condition_variable speech_ready_;

  std::mutex enrol_mutex_;
  std::vector<int> enrolling_;  ///< per modality: the class of its next take (kNoLabel: none)

  std::optional<std::size_t> camera_;           ///< the camera modality's index
  std::unique_ptr<Recognizer> gesture_recognizer_;
  std::unique_ptr<SessionBank> gesture_bank_;
  std::unique_ptr<LiveGestures> gestures_;
  std::thread sensor_;
  std::atomic<bool> sensor_stop_{false};

  // Pace and controls (guarded by control_mutex_).
  mutable std::mutex control_mutex_;
  std::condition_variable control_changed_;
  double pace_ = 2;
  bool paused_ = false, finishing_ = false, stopping_ = false, page_seen_ = false;
  /// The question the agent is asking now, for a page that connects meanwhile.
  std::optional<nlohmann::json> ask_;
  Clock::time_point ask_since_{};
  /// At full pace the pages are sent a decision and a step at most this often.
  Clock::time_point last_shown_{};
  int single_steps_ = 0;
  std::chrono::steady_clock::time_point last_step_{};

  mutable std::mutex view_mutex_;
  ShownStep view_;
  std::vector<double> curve_;  ///< returns of the finished episodes (view_mutex_)
  /// The last decision and step messages (view_mutex_), so that a page that connects
  /// or reloads shows the state, the action and the episode the agent is at.
  nlohmann::json last_decision_message_, last_step_message_;
  std::atomic<int> episodes_done_{0};
};

}  // namespace irl::live
