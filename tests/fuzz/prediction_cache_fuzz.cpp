// The prediction cache reader (core/src/prediction_cache.h) on arbitrary files: it never
// throws; a file it finds damaged gives no entries and says why; every entry it keeps
// is a prediction a recogniser may give: a known class or no label, a confidence in
// [0, 1] (0 without a label). An input without the cache's header line gets one with a
// valid checksum, so that mutations reach the line parser behind it.
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "fuzz_support.h"
#include "feedback/prediction_cache.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  constexpr std::size_t kClasses = 7;
  constexpr std::string_view kHeader = "# irl prediction cache v2 checksum ";
  std::string text(irl::fuzz::as_text(data, size));
  if (!text.starts_with("# irl prediction cache")) {
    char sum[32];
    std::snprintf(sum, sizeof sum, "%016" PRIx64 "\n", irl::fnv1a(text));
    text = std::string(kHeader) + sum + text;
  }
  const auto file = irl::fuzz::write_file(irl::fuzz::scratch() / "cache.tsv", text);
  std::string problem;
  const auto entries = irl::read_prediction_cache(file, kClasses, &problem);
  if (!problem.empty() && !entries.empty()) std::abort();  // a damaged file is used whole or not
  for (const auto& [hash, r] : entries) {
    const irl::Prediction& p = r.prediction;
    if (hash.empty() || !std::isfinite(p.confidence) || p.confidence < 0 || p.confidence > 1)
      std::abort();
    if (p.label == irl::kNoLabel ? p.confidence != 0
                                 : p.label < 0 || p.label >= static_cast<int>(kClasses))
      std::abort();
  }
  return 0;
}
