#include "live/live_session.h"

#include <algorithm>

#include <fmt/format.h>

#include "util/errors.h"
#include "config/instantiate.h"
#include "live/page_message.h"
#include "feedback/recorded_feedback.h"
#include "feedback/recording_bank.h"
#include "results/results.h"
#include "run/runner.h"
#include "util/yaml_quote.h"

namespace irl::live {

namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace {

/// Thrown from the observer to end an episode early when the session stops.
struct Stopped {};

/// The parts of a resolved config that decide what the agent learns (not the live
/// section's pace and windows), to refuse resuming a session with another config.
std::string learning_config(const Point& point) {
  std::string text;
  for (const char* key : {"seed", "run", "environment", "learner", "trainer", "affordance",
                          "feedback"})
    if (const ConfigNode* n = point.resolved.find(key)) text += std::string(key) + n->to_yaml();
  return fmt::format("{:016x}", fnv1a(text));
}

/// What became of the advice of a decision whose action was not the advised one, for
/// the page and the table's caption: "" when none was asked for or it was taken.
std::string advice_note(const StepRecord& decided, const AdviceRecord& advice,
                        const std::vector<std::string>& classes) {
  if (!decided.advice_offered || decided.advised) return "";
  const bool answered = std::any_of(advice.modalities.begin(), advice.modalities.end(),
                                    [](const ModalityAdvice& m) { return m.prediction.label >= 0; });
  if (!answered) return "nobody answered";
  if (advice.accepted && advice.fused.label >= 0 && decided.bypasses > 0)
    return "your advice " + classes[static_cast<std::size_t>(advice.fused.label)] +
           " predicted to fail";
  if (!advice.accepted) return "advice below theta_min";
  return "advice not taken";
}

}  // namespace

/// Paces and shows every step, and remembers it for the learner's log line.
class LiveSession::Observer final : public StepObserver {
 public:
  explicit Observer(LiveSession& s) : s_(s) {}

  void before_step(const StepRecord& decided) override {
    advice_ = decided.advice_offered ? s_.channel_->last() : AdviceRecord{};
    ++step_;
    {
      std::lock_guard lock(s_.control_mutex_);
      s_.ask_.reset();
    }
    note_ = advice_note(decided, advice_, s_.classes_);
    json m = {{"type", "decision"},
              {"episode", episode_},
              {"step", step_},
              {"state", s_.environment_->describe(decided.state)},
              {"action", s_.classes_[static_cast<std::size_t>(decided.action)]},
              {"advised", decided.advised},
              {"asked", decided.advice_offered && advice_.asked},
              {"advice_note", note_},
              {"bypasses", decided.bypasses}};
    if (s_.show_step(decided.advice_offered)) s_.send(0, m);
    {
      std::lock_guard lock(s_.view_mutex_);
      s_.last_decision_message_ = std::move(m);
    }
    s_.show(decided, false, ret_, episode_, step_, note_);
    s_.pace_step();
  }

  void after_step(const StepRecord& step) override {
    ret_ += step.reward;
    executed_ = step;
    json m = {{"type", "step"},         {"episode", episode_},     {"step", step_},
              {"action", s_.classes_[static_cast<std::size_t>(step.action)]},
              {"reward", step.reward},  {"return", ret_},          {"terminal", step.terminal},
              {"failed", step.next == kFailedState}};
    if (step.next != kFailedState) m["state"] = s_.environment_->describe(step.next);
    if (s_.show_step(step.terminal || step.advice_offered)) s_.send(0, m);
    {
      std::lock_guard lock(s_.view_mutex_);
      s_.last_step_message_ = std::move(m);
    }
    s_.show(step, true, ret_, episode_, step_, note_);
  }

  /// The log line of the step just executed, now that the action it bootstraps on is known.
  json line(const Experience& e) const {
    json modalities = json::array();
    for (std::size_t m = 0; m < advice_.modalities.size(); ++m) {
      const auto& a = advice_.modalities[m];
      json j = {{"name", s_.point_.feedback.modalities[m].name},
                {"label", s_.class_json(a.prediction.label)},
                {"confidence", a.prediction.confidence}};
      if (a.recording > 0)
        j[s_.camera_ && m == *s_.camera_ ? "gesture" : "utterance"] = a.recording;
      modalities.push_back(std::move(j));
    }
    const bool offered = executed_.advice_offered;
    json out = {{"type", "step"},
                {"episode", episode_},
                {"step", step_},
                {"state", e.state},
                {"action", e.action},
                {"action_name", s_.classes_[static_cast<std::size_t>(e.action)]},
                {"asked", offered && advice_.asked},
                {"unprompted", offered && !advice_.asked},
                {"modalities", std::move(modalities)},
                {"fused",
                 offered && !advice_.modalities.empty() &&
                         (advice_.fused.label >= 0 || advice_.fused.confidence > 0)
                     ? json{{"label", s_.class_json(advice_.fused.label)},
                            {"confidence", advice_.fused.confidence}}
                     : json(nullptr)},
                {"accepted", executed_.advised},
                {"bypasses", executed_.bypasses},
                {"reward", e.reward},
                {"next", executed_.next == kFailedState ? -1 : executed_.next},
                {"terminal", e.terminal},
                {"return", ret_}};
    if (!e.terminal) out["next_action"] = e.next_action;
    if (offered) {
      out["waited"] = advice_.waited;
      out["latency"] = advice_.latency;
    }
    return out;
  }

  void start_episode(int episode) {
    episode_ = episode;
    step_ = 0;
    ret_ = 0;
  }
  int episode() const { return episode_; }
  int step() const { return step_; }

 private:
  LiveSession& s_;
  AdviceRecord advice_;
  std::string note_;  ///< advice_note() of the decision being shown
  StepRecord executed_;
  int episode_ = 0, step_ = 0;
  double ret_ = 0;
};

/// The experiment's learner, with every transition it learns from written to the log.
class LiveSession::LoggingLearner final : public Learner {
 public:
  LoggingLearner(Learner& inner, LiveSession& s) : inner_(inner), s_(s) {}
  int choose(int state, ActionSet allowed, Rng& rng) override {
    return inner_.choose(state, allowed, rng);
  }
  void begin_episode() override { inner_.begin_episode(); }
  void learn(const Experience& e) override {
    inner_.learn(e);
    s_.log_->write(s_.observer_->line(e));
  }
  double value(int state, int action) const override { return inner_.value(state, action); }

 private:
  Learner& inner_;
  LiveSession& s_;
};

LiveSession::LiveSession(const Experiment& experiment, const Point& point, SessionOptions options,
                         Outbox outbox)
    : experiment_(experiment), point_(point), options_(std::move(options)),
      outbox_(std::move(outbox)) {
  PointSetup setup = prepare_point(point, false);
  environment_ = std::move(setup.environment);
  const Environment& env = *environment_;
  for (int a = 0; a < env.num_actions(); ++a) classes_.emplace_back(env.action_name(a));
  if (point.affordance.entry != nullptr)
    affordance_ = instantiate<Affordance>(point.affordance, &env, point.seed);
  const AgentSeeds seeds = agent_seeds(point, 0);
  learner_ = instantiate<Learner>(point.learner, &env, seeds.learner);
  trainer_ = instantiate<Trainer>(point.trainer, &env, seeds.trainer);

  std::vector<std::string> names;
  enrolling_.assign(point.feedback.modalities.size(), kNoLabel);
  for (std::size_t m = 0; m < point.feedback.modalities.size(); ++m) {
    const Modality& modality = point.feedback.modalities[m];
    names.push_back(modality.name);
    if (modality.source == "keys" && !keys_) keys_ = m;
    if (modality.source == "microphone" && !microphone_) {
      microphone_ = m;
      recognizer_ = trained_recognizer(modality);
      speech_stream_ = recognizer_->stream();
      speech_streams_ = speech_stream_ != nullptr;
    }
    if (modality.source == "camera" && !camera_) {
      camera_ = m;
      gesture_recognizer_ = trained_recognizer(modality);
    }
  }
  LiveDelivery::Listener listener;
  listener.asking = [this](double window) {
    const json ask = {{"type", "ask"},
                      {"episode", observer_->episode()},
                      {"step", observer_->step() + 1},
                      {"window", window}};
    {
      std::lock_guard lock(control_mutex_);
      ask_ = ask;
      ask_since_ = Clock::now();
    }
    send(0, ask);
  };
  listener.fused = [this](const AdviceRecord& r) {
    json modalities = json::array();
    for (std::size_t m = 0; m < r.modalities.size(); ++m)
      modalities.push_back({{"name", point_.feedback.modalities[m].name},
                            {"label", class_json(r.modalities[m].prediction.label)},
                            {"confidence", r.modalities[m].prediction.confidence}});
    send(0, {{"type", "fused"},
             {"label", class_json(r.fused.label)},
             {"confidence", r.fused.confidence},
             {"accepted", r.accepted},
             {"asked", r.asked},
             {"theta_min", point_.feedback.theta_min},
             {"latency", r.latency},
             {"modalities", std::move(modalities)}});
  };
  channel_ = std::make_unique<LiveDelivery>(
      names, make_bound_integration(point, env), point.feedback.theta_min,
      LiveTiming{point.live.advice_window, point.live.fusion_window}, std::move(listener));
  logging_learner_ = std::make_unique<LoggingLearner>(*learner_, *this);
  observer_ = std::make_unique<Observer>(*this);
  const LoopParts parts{env,
                        *logging_learner_,
                        *trainer_,
                        *channel_,
                        point.live.ask_always ? 1.0 : point.feedback.probability,
                        point.feedback.theta_min,
                        point.run.max_steps,
                        affordance_.get(),
                        point.eta,
                        true};
  loop_ = std::make_unique<InteractiveLoop>(parts, seeds.loop, seeds.availability);
  pace_ = point.live.pace;
  paused_ = point.live.paused;
  channel_->set_paused(paused_);
  channel_->set_full_pace(pace_ <= 0);

  const fs::path log_file = options_.dir / "log.jsonl";
  if (options_.resume) resume_from_log();
  log_ = std::make_unique<SessionLog>(log_file);
  if (!options_.resume) {
    write_file_atomically(options_.dir / "config.yaml", point.resolved.to_yaml());
    log_->write({{"type", "session"},
                 {"experiment", experiment_.name},
                 {"point", point.id},
                 {"learning_config", learning_config(point)}});
  } else {
    log_->write({{"type", "resume"}, {"episode", episodes_done_.load() + 1}});
  }
  write_metadata(0);
  bank_ = std::make_unique<SessionBank>(options_.dir, options_.name, classes_);
  // A resumed session whose person enrolled: the recogniser learns their takes again.
  if (microphone_ && !bank_->train_takes().empty())
    if (auto r = enrolled_recognizer(*microphone_, *bank_)) {
      speech_stream_.reset();  // it uses the recogniser it came from
      recognizer_ = std::move(r);
      speech_stream_ = recognizer_->stream();
    }
  if (microphone_) speech_worker_ = std::thread([this] { recognise_utterances(); });
  if (camera_) start_gestures();
}

LiveSession::~LiveSession() {
  stop();
  if (speech_worker_.joinable()) speech_worker_.join();
  if (sensor_.joinable()) sensor_.join();
  gestures_.reset();
}

std::unique_ptr<Recognizer> LiveSession::trained_recognizer(const Modality& modality) const {
  auto recognizer = instantiate<Recognizer>(modality.recognizer, environment_.get(), point_.seed);
  if (!modality.bank.empty()) {
    std::vector<Recording> training;
    for (const auto& r : read_bank(modality.bank, classes_).recordings)
      if (!r.test) training.push_back(r);
    try {
      recognizer->train(training);
    } catch (const std::invalid_argument& e) {
      throw InputError(e.what());
    }
  }
  return recognizer;
}

void LiveSession::resume_from_log() {
  const fs::path file = options_.dir / "log.jsonl";
  const SessionHistory history = read_session_log(file);
  if (history.partial_line) fs::resize_file(file, history.complete_bytes);
  if (history.learning_config != learning_config(point_))
    throw InputError(fmt::format(
        "--resume: {} was run with another configuration (learning config {}, now {}): resume "
        "it with the same experiment and overrides",
        options_.dir.string(), history.learning_config, learning_config(point_)));
  for (const auto& episode : history.episodes) {
    learner_->begin_episode();  // as the loop did: traces start empty in every episode
    for (const auto& e : episode.experiences) learner_->learn(e);
  }
  const int done = static_cast<int>(history.episodes.size());
  if (done > 0) loop_->set_random_state(history.episodes.back().random);
  for (const auto& episode : history.episodes)
    curve_.push_back(episode.summary.value("return", 0.0));
  if (fs::exists(options_.dir / "checkpoint.yaml")) {
    const Checkpoint c = read_checkpoint(options_.dir, *environment_);
    if (c.episodes == done) {
      const int actions = environment_->num_actions();
      for (std::size_t i = 0; i < c.q.size(); ++i) {
        const int s = static_cast<int>(i) / actions, a = static_cast<int>(i) % actions;
        if (c.q[i] != learner_->value(s, a))
          throw InputError(fmt::format(
              "--resume: {}: the Q table replayed from the log differs from the checkpoint at "
              "state {}, action {} ({:.17g} against {:.17g}): the session is damaged",
              options_.dir.string(), s, a, learner_->value(s, a), c.q[i]));
      }
    }
  }
  episodes_done_ = done;
  if (done >= point_.run.episodes)
    throw InputError(fmt::format("--resume: {} has run all its {} episodes",
                                 options_.dir.string(), point_.run.episodes));
  fmt::print(stderr,
             "[irl] resuming {}: {} episodes replayed into the learner{}\n",
             options_.dir.string(), done,
             history.unfinished_steps > 0
                 ? fmt::format(", {} steps of an unfinished episode dropped",
                               history.unfinished_steps)
                 : "");
}

void LiveSession::write_metadata(double seconds) const {
  PointResult r;
  r.threads = 1;
  r.seconds = seconds;
  r.feedback_metadata = fmt::format(
      "live:\n  session: {}\n  episodes_done: {}\n  ask: {}\n  advice_window: {}\n"
      "  fusion_window: {}\n  vad_end: {}\n",
      yaml_quote(options_.name), episodes_done_.load(),
      point_.live.ask_always ? "always" : "probability", point_.live.advice_window,
      point_.live.fusion_window, point_.live.vad_end);
  write_file_atomically(options_.dir / "metadata.yaml", metadata_yaml(experiment_, point_, r));
}

void LiveSession::run() {
  {
    // A person is there when a page (with the token) has connected.
    std::unique_lock lock(control_mutex_);
    control_changed_.wait(lock, [&] { return stopping_ || page_seen_ || !options_.wait_for_page; });
    if (stopping_) return;
    last_step_ = Clock::now();
  }
  const auto start = Clock::now();
  for (int e = episodes_done_ + 1; e <= point_.run.episodes; ++e) {
    observer_->start_episode(e);
    EpisodeRecord r;
    try {
      r = loop_->run_episode(*observer_);
    } catch (const Stopped&) {
      return;
    }
    log_->write({{"type", "episode"},
                 {"episode", e},
                 {"return", r.ret},
                 {"steps", r.steps},
                 {"success", r.success},
                 {"failure", r.failure},
                 {"advice_offered", r.advice_offered},
                 {"advice_accepted", r.advice_accepted},
                 {"advice_correct", r.advice_correct},
                 {"bypasses", r.bypasses},
                 {"random", random_state_json(loop_->random_state())}});
    write_checkpoint(options_.dir, *environment_, point_.environment.descriptor().name, *learner_,
                     e);
    {
      std::lock_guard lock(view_mutex_);
      curve_.push_back(r.ret);
    }
    episodes_done_ = e;
    write_metadata(std::chrono::duration<double>(Clock::now() - start).count());
    send(0, {{"type", "episode"},
             {"episode", e},
             {"return", r.ret},
             {"steps", r.steps},
             {"success", r.success},
             {"failure", r.failure}});
    bool finished = false;
    {
      std::lock_guard lock(control_mutex_);
      finished = std::exchange(finishing_, false);
      if (stopping_) return;
    }
    if (finished) channel_->set_waiting(true);
  }
  send(0, {{"type", "done"}, {"episodes", episodes_done_.load()}});
}

void LiveSession::stop() {
  {
    std::lock_guard lock(control_mutex_);
    stopping_ = true;
  }
  control_changed_.notify_all();
  channel_->set_waiting(false);
  speech_ready_.notify_all();
  sensor_stop_ = true;
}

void LiveSession::pace_step() {
  std::unique_lock lock(control_mutex_);
  for (;;) {
    if (stopping_) throw Stopped{};
    if (finishing_) break;
    if (paused_) {
      if (single_steps_ > 0) {
        --single_steps_;
        break;
      }
      control_changed_.wait(lock);
      continue;
    }
    if (pace_ <= 0) break;
    const auto due = last_step_ + std::chrono::duration_cast<Clock::duration>(
                                      std::chrono::duration<double>(1.0 / pace_));
    if (Clock::now() >= due) break;
    control_changed_.wait_until(lock, due);
  }
  last_step_ = Clock::now();
}

bool LiveSession::show_step(bool always) {
  std::lock_guard lock(control_mutex_);
  if (always || (pace_ > 0 && !finishing_)) return true;
  const auto now = Clock::now();
  if (now - last_shown_ < std::chrono::milliseconds(33)) return false;
  last_shown_ = now;
  return true;
}

void LiveSession::show(const StepRecord& step, bool executed, double ret, int episode, int n,
                       const std::string& advice_note) {
  std::lock_guard lock(view_mutex_);
  view_.from = step.state;
  view_.to = executed ? step.next : step.state;
  view_.action = step.action;
  view_.executed = executed;
  view_.failed = executed && step.next == kFailedState;
  view_.final = executed && step.terminal && step.next != kFailedState;
  view_.advised = step.advised;
  view_.asked = step.advice_offered;
  view_.advice_note = advice_note;
  view_.bypasses = step.bypasses;
  view_.episode = episode;
  view_.step = n;
  view_.ret = ret;
  view_.since = Clock::now();
  {
    std::lock_guard control(control_mutex_);
    view_.seconds = finishing_ || pace_ <= 0 ? 0.0 : 1.0 / pace_;
  }
  ++view_.version;
}

ShownStep LiveSession::view() const {
  std::lock_guard lock(view_mutex_);
  return view_;
}

}  // namespace irl::live
