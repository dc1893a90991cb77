#include "denoise.h"

#include <speex/speex_preprocess.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "wav.h"

namespace irl::speech {

namespace {

constexpr int kFrame = kSampleRate / 50;  // 20 ms

struct StateDeleter {
  void operator()(SpeexPreprocessState* s) const { speex_preprocess_state_destroy(s); }
};

void run(SpeexPreprocessState* state, std::vector<std::int16_t>& samples) {
  std::vector<spx_int16_t> frame(kFrame);
  for (std::size_t at = 0; at < samples.size(); at += kFrame) {
    const std::size_t n = std::min<std::size_t>(kFrame, samples.size() - at);
    std::fill(frame.begin(), frame.end(), spx_int16_t{0});
    std::copy_n(samples.begin() + static_cast<std::ptrdiff_t>(at), n, frame.begin());
    speex_preprocess_run(state, frame.data());
    std::copy_n(frame.begin(), n, samples.begin() + static_cast<std::ptrdiff_t>(at));
  }
}

}  // namespace

void check(const DenoiseSettings& s) {
  if (!(std::isfinite(s.attenuation_db) && s.attenuation_db >= 1 && s.attenuation_db <= 60))
    throw std::invalid_argument(fmt::format(
        "denoise_attenuation_db: {} is out of range, expected a number of dB in [1, 60]",
        s.attenuation_db));
  if (s.warmup < 0 || s.warmup > 4)
    throw std::invalid_argument(
        fmt::format("denoise_warmup: {} is out of range, expected 0 to 4 passes", s.warmup));
}

std::vector<std::int16_t> denoise(const std::vector<std::int16_t>& samples,
                                  const DenoiseSettings& settings) {
  check(settings);
  std::unique_ptr<SpeexPreprocessState, StateDeleter> state(
      speex_preprocess_state_init(kFrame, kSampleRate));
  if (!state) throw std::runtime_error("speexdsp: cannot create a preprocessor");
  // VAD and dereverberation stay off (their defaults; setting the VAD at all makes
  // speexdsp print a warning).
  int on = 1, agc = settings.agc ? 1 : 0;
  int suppress = -static_cast<int>(std::lround(settings.attenuation_db));
  speex_preprocess_ctl(state.get(), SPEEX_PREPROCESS_SET_DENOISE, &on);
  speex_preprocess_ctl(state.get(), SPEEX_PREPROCESS_SET_AGC, &agc);
  speex_preprocess_ctl(state.get(), SPEEX_PREPROCESS_SET_NOISE_SUPPRESS, &suppress);
  // Warm-up passes: the noise estimate starts from nothing and a command is short, so
  // the preprocessor first listens to the whole recording (its output discarded).
  for (int pass = 0; pass < settings.warmup; ++pass) {
    std::vector<std::int16_t> scratch = samples;
    run(state.get(), scratch);
  }
  std::vector<std::int16_t> out = samples;
  run(state.get(), out);
  return out;
}

}  // namespace irl::speech
