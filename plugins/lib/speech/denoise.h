// A noise-suppression front end for the speech recognisers: speexdsp's preprocessor
// (spectral noise estimation and suppression, optionally automatic gain control) run
// over 20 ms frames of the 16 kHz samples before they reach the decoder. A fresh
// preprocessor state per recording, so that the output depends on the recording alone.
#pragma once

#include <cstdint>
#include <vector>

namespace irl::speech {

struct DenoiseSettings {
  double attenuation_db = 15;  ///< most the noise is attenuated by, in dB, in [1, 60]
  bool agc = false;            ///< speexdsp's automatic gain control
  int warmup = 1;              ///< passes over the recording to estimate the noise first, [0, 4]
};

/// Throws std::invalid_argument naming the setting when one is out of range.
void check(const DenoiseSettings& settings);

/// The samples with the noise suppressed (same length; 16 kHz assumed).
std::vector<std::int16_t> denoise(const std::vector<std::int16_t>& samples,
                                  const DenoiseSettings& settings);

}  // namespace irl::speech
