// Reading the trainer's utterances: RIFF WAV, 16 kHz, mono, 16-bit PCM, as the
// pocketsphinx en-us acoustic model expects. Anything else is refused with what was
// found, never guessed at.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "irl/wav.h"

namespace irl::speech {

inline constexpr int kSampleRate = kWavSampleRate;

/// The samples of a 16 kHz mono 16-bit PCM WAV file; std::invalid_argument names the
/// file and the problem (missing, not a WAV, wrong rate, channels or format, truncated).
std::vector<std::int16_t> read_wav(const std::filesystem::path& file);

/// Root mean square of the samples, in [0, 32768].
double rms(const std::vector<std::int16_t>& samples);

}  // namespace irl::speech
