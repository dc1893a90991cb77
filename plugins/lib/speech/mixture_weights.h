// The acoustic model's mixture weights as sphinxtrain reads them. Debian's en-us model
// (a phonetically tied mixture model) ships its mixture weights only as `sendump`, the
// 8-bit form pocketsphinx reads, while sphinxtrain's bw and map_adapt need a Sphinx-III
// `mixture_weights` file. sendump holds, per feature stream and codeword, one byte per
// senone: -log_1.0001(w) shifted right by mixw_shift bits (10 unless its header says
// otherwise), which is what pocketsphinx makes of a mixture_weights file when it loads
// one. Converting back gives the weights pocketsphinx decodes with, up to that
// quantisation (each weight within a factor 1.0001^1024 = 1.108), renormalised to sum to
// 1 over each senone's codewords. (sphinxtrain's python/cmusphinx/sendump.py does the
// same, in Python 2 and without the normalisation.)
#pragma once

#include <filesystem>

namespace irl::speech {

/// Reads `sendump` and writes `mixture_weights` (senones x streams x codewords, float32,
/// the machine's byte order with sphinxtrain's byte-order mark). A file that is not an
/// unclustered sendump, or is truncated, throws std::invalid_argument naming it.
void sendump_to_mixture_weights(const std::filesystem::path& sendump,
                                const std::filesystem::path& mixture_weights);

}  // namespace irl::speech
