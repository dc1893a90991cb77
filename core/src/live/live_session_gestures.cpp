// The camera side of a live session (docs/gestures.md): skeleton frames from the pages,
// from a recording played as the camera or from a depth camera, segmented and recognised by LiveGestures,
// delivered to the fusion step as the camera modality's advice.
#include <fmt/format.h>

#include "live/live_session.h"

namespace irl::live {

using nlohmann::json;

void LiveSession::start_gestures() {
  const std::size_t m = *camera_;
  const std::string name = point_.feedback.modalities[m].name;
  gesture_bank_ = std::make_unique<SessionBank>(
      options_.dir, options_.name, classes_,
      BankLayout{.folder = "gestures", .extension = "csv", .manifest = "manifest_gestures.csv"});
  if (!gesture_bank_->train_takes().empty())  // resumed after an enrolment
    if (auto r = enrolled_recognizer(m, *gesture_bank_)) gesture_recognizer_ = std::move(r);
  LiveGestures::Hooks hooks;
  hooks.began = [this, m, name] {
    channel_->begin(m);
    send(0, {{"type", "gesture_begin"}, {"modality", name}});
  };
  hooks.abandoned = [this, m] { channel_->cancel(m); };
  hooks.recognised = [this, m, name](int gesture, const ModalityAdvice& advice, double seconds) {
    ModalityAdvice a = advice;
    if (a.prediction.label >= static_cast<int>(classes_.size())) a.prediction = {kNoLabel, 0.0};
    const int enrolment = enrolment_label(m);
    send(0, {{"type", "prediction"},
             {"modality", name},
             {"label", class_json(a.prediction.label)},
             {"confidence", a.prediction.confidence},
             {"gesture", gesture},
             {"seconds", seconds},
             {"detail", a.detail}});
    if (enrolment >= 0) return enrol_take(m, *gesture_bank_, gesture, "gesture", enrolment);
    channel_->deliver_modality(m, std::move(a));
  };
  hooks.notice = [this](const std::string& message) { error(0, message); };
  gestures_ = std::make_unique<LiveGestures>(*gesture_bank_, *gesture_recognizer_, std::move(hooks));
}

void LiveSession::on_skeleton(int client, const SkeletonFrameMessage& message) {
  if (!gestures_)
    return error(client, "refused a skeleton frame: this experiment has no camera modality");
  Chunk chunk{message.t, chunk_kind::skeleton, {}};
  chunk.values.reserve(4 * message.joints.size());
  for (const auto& joint : message.joints) chunk.values.insert(chunk.values.end(), joint.begin(), joint.end());
  gestures_->frame(chunk);
}

bool LiveSession::play_sensor(CameraSource source) {
  if (!gestures_) return false;
  sensor_ = std::thread([this, source = std::move(source)] {
    {
      std::unique_lock lock(control_mutex_);
      control_changed_.wait(lock,
                            [&] { return stopping_ || page_seen_ || !options_.wait_for_page; });
      if (stopping_) return;
    }
    source(*gestures_, sensor_stop_);
  });
  return true;
}

}  // namespace irl::live
