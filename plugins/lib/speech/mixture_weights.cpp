// sendump to mixture_weights; the formats are in mixture_weights.h.
#include "mixture_weights.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "irl/file_io.h"

namespace irl::speech {

namespace {

/// Reads sendump's little-endian integers and strings, each failure naming the file.
class SendumpReader {
 public:
  SendumpReader(const std::string& bytes, const std::filesystem::path& file)
      : bytes_(bytes), file_(file) {}
  [[noreturn]] void fail(const std::string& what) const {
    throw std::invalid_argument(fmt::format("{}: {}", file_.string(), what));
  }
  std::uint32_t u32() {
    if (at_ + 4 > bytes_.size()) fail("truncated");
    std::uint32_t v = 0;
    for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(bytes_[at_ + i]);
    at_ += 4;
    return v;
  }
  /// A header string without its trailing NUL; std::nullopt at the header's end.
  std::optional<std::string> text() {
    const std::uint32_t n = u32();
    if (n == 0) return std::nullopt;
    if (n > 65536) fail("not a sendump file (no little-endian header)");
    if (at_ + n > bytes_.size()) fail("truncated in its header");
    std::string s = bytes_.substr(at_, n);
    at_ += n;
    if (!s.empty() && s.back() == '\0') s.pop_back();
    return s;
  }
  std::size_t at() const { return at_; }

 private:
  const std::string& bytes_;
  const std::filesystem::path& file_;
  std::size_t at_ = 0;
};

}  // namespace

void sendump_to_mixture_weights(const std::filesystem::path& sendump,
                                const std::filesystem::path& mixture_weights) {
  std::string bytes;
  try {
    bytes = read_file(sendump);
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(e.what());
  }
  SendumpReader r(bytes, sendump);
  if (!r.text()) r.fail("not a sendump file (no title)");
  int streams = 0, shift = 10;
  bool clustered = false;
  while (const auto line = r.text()) {
    std::istringstream fields(*line);
    std::string key;
    long value = 0;
    if (!(fields >> key >> value)) continue;  // the format description's lines
    if (key == "feature_count") streams = static_cast<int>(value);
    if (key == "mixw_shift") shift = static_cast<int>(value);
    if (key == "cluster_count") clustered = value != 0;
  }
  if (clustered) r.fail("a clustered sendump (cluster_count > 0) is not supported");
  if (streams < 1 || streams > 16) r.fail(fmt::format("feature_count {} out of range", streams));
  if (shift < 0 || shift > 16) r.fail(fmt::format("mixw_shift {} out of range", shift));
  const std::uint32_t codewords = r.u32(), senones = r.u32();
  if (codewords == 0 || codewords > 4096 || senones == 0 || senones > 1000000)
    r.fail(fmt::format("{} codewords and {} senones: not a sendump", codewords, senones));
  const std::size_t n = static_cast<std::size_t>(streams) * codewords * senones;
  if (bytes.size() - r.at() != n)
    r.fail(fmt::format("{} bytes of weights, expected {} ({} streams x {} codewords x {} senones)",
                       bytes.size() - r.at(), n, streams, codewords, senones));
  const auto* raw = reinterpret_cast<const unsigned char*>(bytes.data() + r.at());
  // sendump is streams x codewords x senones; mixture_weights senones x streams x codewords.
  std::vector<float> w(n);
  const double log_base = std::log(1.0001);
  for (std::uint32_t s = 0; s < senones; ++s)
    for (int f = 0; f < streams; ++f) {
      double sum = 0;
      float* row = &w[(static_cast<std::size_t>(s) * streams + f) * codewords];
      for (std::uint32_t c = 0; c < codewords; ++c) {
        const double v = raw[(static_cast<std::size_t>(f) * codewords + c) * senones + s];
        row[c] = static_cast<float>(std::exp(-v * std::ldexp(1.0, shift) * log_base));
        sum += row[c];
      }
      for (std::uint32_t c = 0; c < codewords; ++c) row[c] = static_cast<float>(row[c] / sum);
    }
  // Sphinx-III's binary header: "s3", attributes, "endhdr" padded so that the data start
  // on a 4-byte boundary, the byte-order mark, then the dimensions and the floats.
  std::string out = "s3\nversion 1.0\n";
  const std::size_t pad = (out.size() + 7) % 4;
  out += std::string(pad == 0 ? 0 : 4 - pad, ' ') + "endhdr\n";
  auto put = [&](std::uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
  put(0x11223344);
  put(senones);
  put(static_cast<std::uint32_t>(streams));
  put(codewords);
  put(static_cast<std::uint32_t>(n));
  out.append(reinterpret_cast<const char*>(w.data()), n * sizeof(float));
  write_file_atomically(mixture_weights, out);
}

}  // namespace irl::speech
