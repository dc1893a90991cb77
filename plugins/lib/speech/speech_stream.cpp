#include "speech_stream.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "irl/file_io.h"
#include "irl/wav.h"
#include "speech_recognizer.h"

namespace irl::speech {

namespace {
/// An utterance longer than this is cut (the page sends at most 10 s).
constexpr std::size_t kMaxSamples = 30 * kWavSampleRate;
}  // namespace

SpeechStream::~SpeechStream() {
  if (!open_) return;
  try {
    r_.end_utterance({});  // nothing heard: the decoder's utterance is dropped
  } catch (...) {
  }
}

StreamEvent SpeechStream::feed(const Chunk& c) {
  StreamEvent e;
  if (c.kind != chunk_kind::audio) {
    e.why = fmt::format("refused a {} chunk: speech takes audio", c.kind);
    return e;
  }
  if (!open_) {
    e.why = "refused audio outside an utterance (it begins with the page's speech_begin)";
    return e;
  }
  if (!samples_.empty() && !(c.t > last_t_)) {
    e.why = fmt::format("refused audio at t = {} s: not after the previous block ({} s)", c.t, last_t_);
    return e;
  }
  block_.clear();
  for (const double v : c.values) {
    if (!std::isfinite(v)) {
      e.why = "refused audio: a sample is not a number";
      return e;
    }
    block_.push_back(static_cast<std::int16_t>(std::lround(std::clamp(v, -32768.0, 32767.0))));
  }
  if (samples_.size() + block_.size() > kMaxSamples) {
    e.why = fmt::format("refused audio: an utterance is at most {} s", kMaxSamples / kWavSampleRate);
    return e;
  }
  last_t_ = c.t;
  samples_.insert(samples_.end(), block_.begin(), block_.end());
  r_.hear(block_);
  e.present = true;
  return e;
}

StreamEvent SpeechStream::hold(bool down) {
  StreamEvent e;
  if (down) {
    if (open_) r_.end_utterance({});
    samples_.clear();
    r_.begin_utterance();
    open_ = true;
    e.kind = StreamEvent::Kind::began;
    return e;
  }
  if (!open_) return e;
  open_ = false;
  if (samples_.empty()) {
    r_.end_utterance({});
    e.kind = StreamEvent::Kind::abandoned;
    e.why = "an utterance without audio";
    return e;
  }
  e.kind = StreamEvent::Kind::ended;
  e.recognition = r_.end_utterance(samples_);
  e.save = [wav = wav_bytes(samples_)](const std::filesystem::path& file) {
    write_file_atomically(file, wav);
  };
  samples_.clear();
  return e;
}

}  // namespace irl::speech
