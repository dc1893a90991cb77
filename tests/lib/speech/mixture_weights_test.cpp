// The en-us model's sendump as the mixture_weights file sphinxtrain's bw and map_adapt
// need (acoustic adaptation, docs/speech.md): every weight pocketsphinx decodes with,
// normalised, and a file that is no sendump refused.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>

#include "decoder.h"
#include "irl/file_io.h"
#include "mixture_weights.h"
#include "test_support.h"

namespace irl::speech {
namespace {

namespace fs = std::filesystem;

TEST(MixtureWeights, TheModelsSendumpBecomesNormalisedWeightsOfItsLargestBytes) {
  const fs::path sendump = DecoderSettings{}.model_dir / "en-us" / "sendump";
  if (!fs::is_regular_file(sendump)) GTEST_SKIP() << "no " << sendump;
  const fs::path out = test::temp_dir("mixw") / "mixture_weights";
  sendump_to_mixture_weights(sendump, out);
  const std::string bytes = read_file(out);
  const auto header_end = bytes.find("endhdr\n");
  ASSERT_NE(header_end, std::string::npos);
  ASSERT_EQ(bytes.substr(0, 3), "s3\n");
  const std::size_t data = header_end + 7;
  ASSERT_EQ(data % 4, 0u);
  std::uint32_t v[5];
  std::memcpy(v, bytes.data() + data, sizeof v);
  EXPECT_EQ(v[0], 0x11223344u);
  const std::uint32_t senones = v[1], streams = v[2], codewords = v[3];
  EXPECT_EQ(streams, 3u);  // Debian's en-us: 5126 senones, 3 streams, 128 codewords
  EXPECT_EQ(codewords, 128u);
  EXPECT_EQ(v[4], senones * streams * codewords);
  ASSERT_EQ(bytes.size(), data + 20 + 4ull * v[4]);
  std::vector<float> w(v[4]);
  std::memcpy(w.data(), bytes.data() + data + 20, 4ull * v[4]);
  // Each (senone, stream) sums to 1; its largest weight is at sendump's smallest byte.
  const std::string raw = read_file(sendump);
  const std::size_t raw_data = raw.size() - static_cast<std::size_t>(v[4]);
  for (std::uint32_t s = 0; s < senones; s += 97)
    for (std::uint32_t f = 0; f < streams; ++f) {
      const float* row = &w[(s * streams + f) * codewords];
      double sum = 0;
      std::uint32_t argmax = 0, argmin = 0;
      for (std::uint32_t c = 0; c < codewords; ++c) {
        sum += row[c];
        if (row[c] > row[argmax]) argmax = c;
        const auto byte = [&](std::uint32_t k) {
          return static_cast<unsigned char>(raw[raw_data + (f * codewords + k) * senones + s]);
        };
        if (byte(c) < byte(argmin)) argmin = c;
      }
      EXPECT_NEAR(sum, 1.0, 1e-5);
      EXPECT_EQ(argmax, argmin) << "senone " << s << " stream " << f;
    }
  // Not a sendump: refused, naming the file.
  const fs::path bad = out.parent_path() / "sendump";
  test::write_file(bad, "not a sendump");
  try {
    sendump_to_mixture_weights(bad, out.parent_path() / "x");
    FAIL() << "accepted a file that is no sendump";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(bad.string()), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace irl::speech
