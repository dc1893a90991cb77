// The prediction cache reader (core/src/prediction_cache.h) on arbitrary files: it
// never throws (a damaged line is dropped and recomputed), and every entry it keeps is
// a prediction a recogniser may give: a known class or no label, a confidence in [0, 1]
// (0 without a label).
#include <cmath>
#include <cstdlib>

#include "fuzz_support.h"
#include "prediction_cache.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  constexpr std::size_t kClasses = 7;
  const auto file =
      irl::fuzz::write_file(irl::fuzz::scratch() / "cache.tsv", irl::fuzz::as_text(data, size));
  for (const auto& [hash, r] : irl::read_prediction_cache(file, kClasses)) {
    const irl::Prediction& p = r.prediction;
    if (!std::isfinite(p.confidence) || p.confidence < 0 || p.confidence > 1) std::abort();
    if (p.label == irl::kNoLabel ? p.confidence != 0
                                 : p.label < 0 || p.label >= static_cast<int>(kClasses))
      std::abort();
  }
  return 0;
}
