// Recognisers' predictions for a bank, computed once, in parallel on all cores (one
// recogniser instance per thread: decoders are not thread-safe), and cached on disk
// keyed by each recording's content hash and the recogniser's name, version and
// resolved parameters, so that experiments never decode twice.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "config/experiment.h"
#include "irl/recognizer.h"
#include "feedback/recording_bank.h"

namespace irl {

struct CacheStats {
  std::size_t cached = 0, computed = 0;
  double seconds = 0;         ///< spent computing (creating the recognisers included)
  double create_seconds = 0;  ///< creating one recogniser (model loading), the slowest thread
  double cpu_seconds = 0;     ///< CPU time in recognize() over the recordings computed, all threads
};

/// The entries of a cache file by recording content hash; never throws. A missing file
/// reads as empty; so does a damaged one (failed checksum, no v2 header, any malformed
/// line), whose entries are never used: `problem`, if given, then says what is wrong.
std::map<std::string, Recognition> read_prediction_cache(const std::filesystem::path& file,
                                                         std::size_t classes,
                                                         std::string* problem = nullptr);

/// The predictions for bank.recordings[i], i in `which`, in that order.
std::vector<Recognition> bank_predictions(const PluginChoice& recognizer, const Environment& env,
                                          const Bank& bank, const std::vector<std::size_t>& which,
                                          int threads, const std::filesystem::path& cache_dir,
                                          bool progress, CacheStats* stats = nullptr);

}  // namespace irl
