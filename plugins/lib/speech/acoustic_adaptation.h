// Acoustic adaptation of pocketsphinx's en-us model to the teacher's voice with
// sphinxtrain (docs/speech.md, "Adaptation"): the training takes' features (sphinx_fe,
// with the model's feat.params), Baum-Welch statistics of the model on them against
// their transcripts (bw), then either MAP re-estimation of means, variances, mixture
// weights and transition matrices (map_adapt) or one global MLLR transform of the means
// (mllr_solve, applied by mllr_transform). The result is an acoustic model folder that
// the decoder loads in place of the model's own (DecoderSettings::acoustic_model).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace irl::speech {

enum class AcousticMethod { map, mllr };

/// One training take: the samples as the decoder hears them (after the denoise front end,
/// when it is on) and what was said, as words of the dictionary.
struct AdaptationTake {
  std::vector<std::int16_t> samples;
  std::string transcript;
};

struct AcousticAdaptation {
  AcousticMethod method = AcousticMethod::map;
  std::filesystem::path model;       ///< the acoustic model folder (model_dir/en-us)
  std::filesystem::path dictionary;  ///< the pronunciation dictionary of the transcripts
  bool dither = false;               ///< the decoder's front-end settings, for sphinx_fe
  bool remove_noise = true;
};

/// Writes the adapted model into the empty folder `out` (the files it changes; the rest
/// are symbolic links to the model's own), working in the empty folder `work` (features,
/// statistics and each program's log). A missing program is std::invalid_argument
/// naming the package; a program that fails is std::runtime_error with its log's end.
void adapt_acoustic_model(const AcousticAdaptation& how, const std::vector<AdaptationTake>& takes,
                          const std::filesystem::path& work, const std::filesystem::path& out);

/// The files adapt_acoustic_model() writes into `out` for the method (not its links).
std::vector<std::string> adapted_files(AcousticMethod method);

}  // namespace irl::speech
