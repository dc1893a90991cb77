// The microphone side of a live session (docs/live.md, "Speech"): the page's audio,
// either whole utterances (WAVs) recognised on the speech worker, or, when the
// microphone modality's recogniser has a stream (irl/stream.h), blocks of samples fed
// to it as they come (decoded while the person speaks), the utterance ended by the
// page's speech_end; either way saved in the session's bank and delivered to the
// fusion step as the modality's (label, confidence).
#include <cstring>

#include <fmt/format.h>

#include "irl/wav.h"
#include "live/live_session.h"

namespace irl::live {

namespace fs = std::filesystem;

namespace {
/// The binary frame of one block of an utterance: this tag, then 16-bit samples.
constexpr std::string_view kBlockTag = "PCM ";
/// The most samples a block may hold (1 s; the page sends about 40 ms).
constexpr std::size_t kMaxBlockSamples = 16000;
/// Blocks waiting for the worker beyond which more are refused (a minute of 40 ms
/// blocks: the worker decodes several times faster than speech comes).
constexpr std::size_t kMaxWaitingBlocks = 1500;
}  // namespace

void LiveSession::queue_speech(SpeechJob job) {
  {
    std::lock_guard lock(speech_mutex_);
    speech_jobs_.push_back(std::move(job));
  }
  speech_ready_.notify_one();
}

void LiveSession::on_close(int client) {
  if (!speech_streams_ || client != speech_client_) return;
  speech_client_ = 0;
  channel_->cancel(*microphone_);
  queue_speech(SpeechJob::of(SpeechJob::Kind::cancel));
}

void LiveSession::on_audio(int client, std::string_view data) {
  if (!microphone_) return error(client, "refused audio: this experiment has no microphone modality");
  if (data.substr(0, kBlockTag.size()) == kBlockTag) {
    if (!speech_streams_)
      return error(client, "refused an audio block: this session's recogniser takes whole recordings");
    if (client != speech_client_)
      return error(client, speech_client_ == 0
                               ? "refused an audio block: no utterance began (speech_begin)"
                               : "refused an audio block: another page's utterance is streaming in");
    const std::size_t bytes = data.size() - kBlockTag.size();
    if (bytes == 0 || bytes % 2 != 0 || bytes / 2 > kMaxBlockSamples)
      return error(client, fmt::format("refused an audio block of {} bytes: 16-bit samples, 1 to "
                                       "{} of them",
                                       bytes, kMaxBlockSamples));
    {
      std::lock_guard lock(speech_mutex_);
      if (speech_jobs_.size() >= kMaxWaitingBlocks)
        return error(client, "refused an audio block: the recogniser is behind by a minute of audio");
    }
    SpeechJob job = SpeechJob::of(SpeechJob::Kind::audio);
    job.audio.t = static_cast<double>(speech_samples_) / kWavSampleRate;
    job.audio.kind = chunk_kind::audio;
    job.audio.values.resize(bytes / 2);
    const auto* p = reinterpret_cast<const unsigned char*>(data.data() + kBlockTag.size());
    for (std::size_t i = 0; i < bytes / 2; ++i)
      job.audio.values[i] = static_cast<std::int16_t>(p[2 * i] | (p[2 * i + 1] << 8));
    speech_samples_ += static_cast<long>(bytes / 2);
    return queue_speech(std::move(job));
  }
  fs::path file;
  int id = 0;
  try {
    id = bank_->add({reinterpret_cast<const unsigned char*>(data.data()), data.size()}, file);
  } catch (const std::invalid_argument& e) {
    channel_->cancel(*microphone_);
    return error(client, fmt::format("refused audio: {}", e.what()));
  }
  channel_->begin(*microphone_);
  queue_speech(SpeechJob::of(SpeechJob::Kind::file, id, file));
}

void LiveSession::recognise_utterances() {
  for (;;) {
    SpeechJob job;
    {
      std::unique_lock lock(speech_mutex_);
      speech_ready_.wait(lock, [&] {
        std::lock_guard control(control_mutex_);
        return stopping_ || !speech_jobs_.empty();
      });
      if (speech_jobs_.empty()) return;
      job = std::move(speech_jobs_.front());
      speech_jobs_.pop_front();
    }
    try {
      run_speech_job(job);
    } catch (const std::exception& e) {
      channel_->cancel(*microphone_);
      error(0, fmt::format("utterance not recognised: {}", e.what()));
    }
  }
}

void LiveSession::run_speech_job(SpeechJob& job) {
  using Kind = SpeechJob::Kind;
  const auto t0 = Clock::now();
  const auto since = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  switch (job.kind) {
    case Kind::file: {
      const Recognition r = recognizer_->recognize(job.file);
      return deliver_utterance(job.id, r, since());
    }
    case Kind::begin:
      speech_stream_->hold(true);
      return;
    case Kind::audio: {
      const StreamEvent e = speech_stream_->feed(job.audio);
      if (!e.why.empty()) error(0, e.why);
      return;
    }
    case Kind::cancel:
      speech_stream_ = recognizer_->stream();  // the open utterance is dropped
      return;
    case Kind::retrain:
      if (auto r = enrolled_recognizer(*microphone_, *bank_)) {
        speech_stream_.reset();  // it uses the recogniser it came from
        recognizer_ = std::move(r);
        speech_stream_ = recognizer_->stream();
      }
      return;
    case Kind::end: {
      try {
        bank_->admit();
      } catch (const std::invalid_argument& e) {
        speech_stream_ = recognizer_->stream();
        channel_->cancel(*microphone_);
        return error(0, fmt::format("refused audio: {}", e.what()));
      }
      StreamEvent e = speech_stream_->hold(false);
      if (e.kind != StreamEvent::Kind::ended || !e.save) {
        channel_->cancel(*microphone_);
        if (!e.why.empty()) error(0, e.why);
        return;
      }
      fs::path file;
      const int id = bank_->add_file(e.save, file);
      const Recognition r = e.recognition ? *e.recognition : recognizer_->recognize(file);
      return deliver_utterance(id, r, since());
    }
  }
}

void LiveSession::deliver_utterance(int id, const Recognition& r, double seconds) {
  const std::size_t m = *microphone_;
  Prediction p = r.prediction;
  if (p.label < 0 || p.label >= static_cast<int>(classes_.size()) || !(p.confidence > 0))
    p = {kNoLabel, 0.0};
  bank_->recognized(id, p);
  const int enrolment = enrolment_label(m);
  send(0, {{"type", "prediction"},
           {"modality", point_.feedback.modalities[m].name},
           {"label", class_json(p.label)},
           {"confidence", p.confidence},
           {"utterance", id},
           {"seconds", seconds},
           {"detail", r.detail}});
  if (enrolment >= 0) return enrol_take(m, *bank_, id, "utterance", enrolment);
  channel_->deliver_modality(m, {p, id, r.detail});
}

}  // namespace irl::live
