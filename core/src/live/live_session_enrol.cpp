// Enrolment (docs/live.md, "Enrolment"): before or between episodes the person records
// each advice class by voice, and by gesture when a camera is on; each recording is a
// take of the class the page asked for (the bank's train split, the person as speaker
// and subject), recognised (so the page shows what was heard) but never advice. When
// the page says the enrolment is done, a new recogniser of the modality is trained on
// the person's takes (gesture_gwr learns them; a speech recogniser adapts to them with
// its `adapt` parameter) and recognises the rest of the session.
#include <chrono>

#include <fmt/format.h>

#include "config/instantiate.h"
#include "live/live_session.h"

namespace irl::live {

void LiveSession::on_enrol(int client, const Enrol& enrol) {
  const auto m = enrol.source == "microphone" ? microphone_ : camera_;
  if (!m)
    return error(client, fmt::format("refused enrol: this experiment has no modality of source {}",
                                     enrol.source));
  std::lock_guard lock(enrol_mutex_);
  enrolling_[*m] = enrol.label;
}

int LiveSession::enrolment_label(std::size_t m) {
  int label = kNoLabel;
  std::lock_guard lock(enrol_mutex_);
  std::swap(label, enrolling_[m]);  // one take per request
  return label;
}

void LiveSession::enrol_take(std::size_t m, SessionBank& bank, int id, const char* kind, int label) {
  const int takes = bank.enrol(id, label);
  channel_->cancel(m);
  send(0, {{"type", "enrolled"},
           {"modality", point_.feedback.modalities[m].name},
           {kind, id},
           {"label", classes_[static_cast<std::size_t>(label)]},
           {"takes", takes}});
}

std::unique_ptr<Recognizer> LiveSession::enrolled_recognizer(std::size_t m, const SessionBank& bank) {
  const Modality& modality = point_.feedback.modalities[m];
  const std::vector<Recording> takes = bank.train_takes();
  const auto refuse = [&](const std::string& why) -> std::unique_ptr<Recognizer> {
    error(0, fmt::format("enrolment of {} not learned: {}", modality.name, why));
    return nullptr;
  };
  if (takes.empty()) return refuse("no takes enrolled");
  const auto t0 = Clock::now();
  std::unique_ptr<Recognizer> r;
  try {
    r = instantiate<Recognizer>(modality.recognizer, environment_.get(), point_.seed);
    r->train(takes);
  } catch (const std::exception& e) {
    return refuse(e.what());
  }
  send(0, {{"type", "enrol_trained"},
           {"modality", modality.name},
           {"takes", takes.size()},
           {"seconds", std::chrono::duration<double>(Clock::now() - t0).count()}});
  return r;
}

void LiveSession::on_enrol_done(int client, const EnrolDone& done) {
  if (done.source == "microphone") {
    if (!microphone_) return error(client, "refused enrol_done: this experiment has no microphone modality");
    return queue_speech(SpeechJob::of(SpeechJob::Kind::retrain));  // on the speech worker
  }
  if (!gestures_) return error(client, "refused enrol_done: this experiment has no camera modality");
  // On the gestures' worker, between recognitions: it is the only user of the recogniser.
  gestures_->run_on_worker([this] {
    auto r = enrolled_recognizer(*camera_, *gesture_bank_);
    if (!r) return;
    try {
      gestures_->use(*r);
    } catch (const std::exception& e) {
      return error(0, fmt::format("enrolment of gestures not used: {}", e.what()));
    }
    gesture_recognizer_ = std::move(r);
  });
}

}  // namespace irl::live
