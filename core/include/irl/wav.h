// The trainer's utterances as the speech recognisers take them: RIFF WAV, 16 kHz,
// mono, 16-bit PCM (the pocketsphinx en-us acoustic model's input). Anything else is
// refused with what was found, never guessed at. The speech plugins read files with
// it; irl live checks the page's recordings with it before they are saved.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "irl/export.h"

namespace irl {

inline constexpr int kWavSampleRate = 16000;

/// The samples of a 16 kHz mono 16-bit PCM WAV held in `bytes`; std::invalid_argument
/// starting with `name` and naming the problem (not a WAV, wrong rate, channels or
/// format, truncated).
IRL_API std::vector<std::int16_t> parse_wav(std::span<const unsigned char> bytes,
                                            const std::string& name);

/// `samples` as a 16 kHz mono 16-bit PCM WAV: the 44-byte header (RIFF, fmt, data) and
/// the samples little-endian, as the live page encodes its recordings.
IRL_API std::string wav_bytes(std::span<const std::int16_t> samples);

}  // namespace irl
