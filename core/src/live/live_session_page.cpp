// The page's side of a live session: hello, the page's messages (parsed and bounded in
// page_message.h before anything reaches the agent), the pace controls, and the speech
// worker that recognises utterances and hands them to the fusion step.
#include <fmt/format.h>

#include "live/live_session.h"

namespace irl::live {

namespace fs = std::filesystem;
using nlohmann::json;

json LiveSession::class_json(int label) const {
  if (label < 0 || label >= static_cast<int>(classes_.size())) return nullptr;
  return classes_[static_cast<std::size_t>(label)];
}

void LiveSession::send(int client, const json& message) const {
  if (outbox_.text) outbox_.text(client, message.dump());
}

void LiveSession::error(int client, const std::string& message) const {
  send(client, {{"type", "error"}, {"message", message}});
}

json LiveSession::hello() const {
  json modalities = json::array();
  for (const auto& m : point_.feedback.modalities)
    modalities.push_back({{"name", m.name}, {"source", m.source}});
  // The task, for the page's panel: the environment's own words and its parameters.
  const Descriptor& env = point_.environment.descriptor();
  json params = json::array();
  for (const ParamSpec& spec : env.params) {
    const auto& values = point_.environment.params.values();
    const auto it = values.find(spec.name);
    if (it != values.end())
      params.push_back({{"name", spec.name}, {"value", to_text(it->second)}, {"doc", spec.doc}});
  }
  json task = {{"environment", env.name},
               {"text", env.task.empty() ? env.doc : env.task},
               {"params", std::move(params)}};
  json out = {{"type", "hello"},
              {"experiment", experiment_.name},
              {"task", std::move(task)},
              {"point", point_.id},
              {"session", options_.name},
              {"actions", classes_},
              {"modalities", std::move(modalities)},
              {"theta_min", point_.feedback.theta_min},
              {"vad_end", point_.live.vad_end},
              {"speech_stream", speech_streams_},
              {"enrol_takes", kEnrolTakes},
              {"episodes", point_.run.episodes},
              {"max_steps", point_.run.max_steps},
              {"episodes_done", episodes_done_.load()}};
  {
    std::lock_guard lock(control_mutex_);
    out["pace"] = pace_;
    out["paused"] = paused_;
    if (ask_) {
      json ask = *ask_;
      ask["remaining"] = std::max(
          0.0, ask.value("window", 0.0) -
                   std::chrono::duration<double>(Clock::now() - ask_since_).count());
      out["ask"] = std::move(ask);
    }
  }
  // What the session holds, so that a page that reloads or connects later shows it (and
  // can still correct every recording): the recordings, the last decision and step.
  json recordings = json::array();
  for (const auto& [kind, bank] : {std::pair{"utterance", bank_.get()}, std::pair{"gesture", gesture_bank_.get()}}) {
    if (!bank) continue;
    for (const SessionBank::Recording& r : bank->recordings())
      recordings.push_back({{"kind", kind},
                            {kind, r.id},
                            {"label", class_json(r.heard.label)},
                            {"confidence", r.heard.confidence},
                            {"meant", class_json(r.label)},
                            {"corrected", r.corrected},
                            {"enrolled", r.train}});
  }
  out["recordings"] = std::move(recordings);
  std::lock_guard lock(view_mutex_);
  out["curve"] = curve_;
  if (!last_decision_message_.is_null()) out["last_decision"] = last_decision_message_;
  if (!last_step_message_.is_null()) out["last_step"] = last_step_message_;
  return out;
}

void LiveSession::on_open(int client) {
  send(client, hello());
  {
    std::lock_guard lock(control_mutex_);
    page_seen_ = true;
  }
  control_changed_.notify_all();
}

void LiveSession::on_message(int client, bool binary, std::string_view data) {
  if (binary) return on_audio(client, data);
  auto parsed = parse_page_message(data, classes_);
  if (const auto* refusal = std::get_if<std::string>(&parsed)) return error(client, *refusal);
  const PageMessage& message = std::get<PageMessage>(parsed);
  if (const auto* key = std::get_if<KeyAdvice>(&message)) {
    if (!keys_) return error(client, "refused a key: this experiment has no modality of source keys");
    send(0, {{"type", "prediction"},
             {"modality", point_.feedback.modalities[*keys_].name},
             {"label", classes_[static_cast<std::size_t>(key->label)]},
             {"confidence", 1.0}});
    channel_->deliver_modality(*keys_, {{key->label, 1.0}, -1, "key"});
    return;
  }
  if (std::holds_alternative<SpeechBegin>(message) || std::holds_alternative<SpeechCancel>(message) ||
      std::holds_alternative<SpeechEnd>(message)) {
    if (!microphone_) return error(client, "refused: this experiment has no microphone modality");
    if (speech_streams_ && speech_client_ != 0 && client != speech_client_)
      return error(client, "refused: another page's utterance is streaming in");
    if (std::holds_alternative<SpeechBegin>(message)) {
      channel_->begin(*microphone_);
      speech_samples_ = 0;
      if (speech_streams_) {
        speech_client_ = client;
        queue_speech(SpeechJob::of(SpeechJob::Kind::begin));
      }
    } else if (std::holds_alternative<SpeechCancel>(message)) {
      channel_->cancel(*microphone_);
      if (speech_streams_) {
        speech_client_ = 0;
        queue_speech(SpeechJob::of(SpeechJob::Kind::cancel));
      }
    } else {
      if (!speech_streams_)
        return error(client, "refused speech_end: this session's recogniser takes whole recordings");
      if (speech_client_ == 0) return error(client, "refused speech_end: no utterance began");
      speech_client_ = 0;
      queue_speech(SpeechJob::of(SpeechJob::Kind::end));
    }
    return;
  }
  if (const auto* enrol = std::get_if<Enrol>(&message)) return on_enrol(client, *enrol);
  if (const auto* done = std::get_if<EnrolDone>(&message)) return on_enrol_done(client, *done);
  if (const auto* frame = std::get_if<SkeletonFrameMessage>(&message))
    return on_skeleton(client, *frame);
  if (const auto* hold = std::get_if<GestureHold>(&message)) {
    if (!gestures_) return error(client, "refused gesture_hold: this experiment has no camera modality");
    return gestures_->hold(hold->down);
  }
  if (const auto* c = std::get_if<Correction>(&message)) {
    const char* kind = c->gesture ? "gesture" : "utterance";
    SessionBank* bank = c->gesture ? gesture_bank_.get() : bank_.get();
    if (!bank || !bank->correct(c->recording, c->label))
      return error(client, fmt::format("refused a correction: no {} {}", kind, c->recording));
    send(0, {{"type", "corrected"},
             {kind, c->recording},
             {"label", classes_[static_cast<std::size_t>(c->label)]}});
    return;
  }
  control(client, message);
}

void LiveSession::control(int, const PageMessage& message) {
  // The channel is told outside control_mutex_: its listener takes that mutex while
  // holding the channel's own.
  bool release = false, finish = false, paused = false;
  json state;
  {
    std::lock_guard lock(control_mutex_);
    if (const auto* pace = std::get_if<SetPace>(&message)) {
      pace_ = pace->steps_per_second;
      channel_->set_full_pace(pace_ <= 0);
    } else {
      switch (std::get<Control>(message)) {
        case Control::pause: paused_ = true; break;
        case Control::play:
          paused_ = false;
          last_step_ = Clock::now();
          break;
        case Control::step:
          // One decision: an open question ends unanswered, the next step is executed.
          paused_ = true;
          ++single_steps_;
          release = true;
          break;
        case Control::finish_episode:
          finishing_ = true;
          finish = true;
          break;
      }
    }
    paused = paused_;
    state = {{"type", "pace"}, {"steps_per_second", pace_}, {"paused", paused_}};
  }
  channel_->set_paused(paused);
  if (release) channel_->release();
  if (finish) channel_->set_waiting(false);
  control_changed_.notify_all();
  send(0, state);
}

}  // namespace irl::live
