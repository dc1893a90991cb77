#include "irl/wav.h"

#include <cstring>
#include <stdexcept>

#include <fmt/format.h>

namespace irl {

namespace {

std::uint32_t u32(const unsigned char* p) {
  return p[0] | (p[1] << 8) | (p[2] << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}
std::uint16_t u16(const unsigned char* p) { return static_cast<std::uint16_t>(p[0] | (p[1] << 8)); }

}  // namespace

std::vector<std::int16_t> parse_wav(std::span<const unsigned char> bytes, const std::string& name) {
  auto fail = [&](const std::string& what) {
    throw std::invalid_argument(fmt::format("{}: {}", name, what));
  };
  if (bytes.size() < 12 || std::memcmp(bytes.data(), "RIFF", 4) != 0 ||
      std::memcmp(bytes.data() + 8, "WAVE", 4) != 0)
    fail("not a WAV file (no RIFF/WAVE header)");
  bool have_format = false;
  std::size_t pos = 12;
  while (pos + 8 <= bytes.size()) {
    const std::size_t size = u32(bytes.data() + pos + 4);  // 64-bit: no wrap-around below

    const unsigned char* body = bytes.data() + pos + 8;
    const std::size_t available = bytes.size() - pos - 8;
    if (std::memcmp(bytes.data() + pos, "fmt ", 4) == 0) {
      if (size < 16 || available < 16) fail("truncated format chunk");
      const std::uint16_t format = u16(body), channels = u16(body + 2), bits = u16(body + 14);
      const std::uint32_t rate = u32(body + 4);
      if (format != 1 && format != 0xFFFE)
        fail(fmt::format("audio format {}, expected PCM (1)", format));
      if (channels != 1) fail(fmt::format("{} channels, expected mono", channels));
      if (rate != kWavSampleRate) fail(fmt::format("{} Hz, expected {} Hz", rate, kWavSampleRate));
      if (bits != 16) fail(fmt::format("{}-bit samples, expected 16-bit", bits));
      have_format = true;
    } else if (std::memcmp(bytes.data() + pos, "data", 4) == 0) {
      if (!have_format) fail("data chunk before the format chunk");
      if (size > available)
        fail(fmt::format("truncated: the data chunk announces {} bytes, {} remain", size,
                         available));
      if (size % 2 != 0) fail("odd number of data bytes for 16-bit samples");
      std::vector<std::int16_t> samples(size / 2);
      if (size > 0) std::memcpy(samples.data(), body, size);

      return samples;
    }
    const std::size_t next = pos + 8 + size + (size % 2);
    if (next > bytes.size() + 1)  // a chunk may lack its pad byte at the very end
      fail(fmt::format("truncated: a '{}' chunk announces {} bytes, {} remain",
                       std::string(reinterpret_cast<const char*>(bytes.data() + pos), 4), size,
                       available));
    pos = next;
  }

  fail(have_format ? "no data chunk" : "no format chunk");
  return {};
}

std::string wav_bytes(std::span<const std::int16_t> samples) {
  std::string out;
  out.reserve(44 + 2 * samples.size());
  const auto put32 = [&](std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
  };
  const auto put16 = [&](std::uint16_t v) {
    out.push_back(static_cast<char>(v & 0xff));
    out.push_back(static_cast<char>(v >> 8));
  };
  const auto data = static_cast<std::uint32_t>(2 * samples.size());
  out += "RIFF";
  put32(36 + data);
  out += "WAVEfmt ";
  put32(16);  // the fmt chunk's size
  put16(1);   // PCM
  put16(1);   // mono
  put32(kWavSampleRate);
  put32(2 * kWavSampleRate);  // bytes per second
  put16(2);                   // block align
  put16(16);                  // bits per sample
  out += "data";
  put32(data);
  for (const std::int16_t s : samples) put16(static_cast<std::uint16_t>(s));
  return out;
}

}  // namespace irl
