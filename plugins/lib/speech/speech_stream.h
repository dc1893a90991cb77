// The speech recognisers' live input (irl/stream.h): the page's microphone audio in
// blocks (chunk_kind::audio), an utterance marked by the page's push-to-talk or voice
// activity (hold(true) before its first block, hold(false) after its last). Each block
// is decoded as it comes (SpeechRecognizer::hear), so at the end only the tail is left;
// the utterance ends recognised, saved as the WAV of its samples.
#pragma once

#include <cstdint>
#include <vector>

#include "irl/stream.h"

namespace irl::speech {

class SpeechRecognizer;

class SpeechStream final : public RecognizerStream {
 public:
  /// Uses `recognizer`'s decoder: the stream lives no longer than it, and nothing else
  /// uses the recogniser while an utterance is open (one thread).
  explicit SpeechStream(SpeechRecognizer& recognizer) : r_(recognizer) {}
  ~SpeechStream() override;  ///< an open utterance is dropped
  SpeechStream(const SpeechStream&) = delete;
  SpeechStream& operator=(const SpeechStream&) = delete;

  StreamEvent feed(const Chunk& chunk) override;
  /// Pressed: an utterance begins (one open is dropped first). Released: it ends,
  /// recognised; an utterance without samples is abandoned.
  StreamEvent hold(bool down) override;

 private:
  SpeechRecognizer& r_;
  std::vector<std::int16_t> samples_, block_;
  bool open_ = false;
  double last_t_ = 0;
};

}  // namespace irl::speech
