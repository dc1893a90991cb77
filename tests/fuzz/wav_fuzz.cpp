// The WAV reader (plugins/lib/speech/wav.h) on arbitrary bytes: anything but a 16 kHz mono
// 16-bit PCM file must be std::invalid_argument.
#include <cstdlib>

#include "fuzz_support.h"
#include "wav.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file =
      irl::fuzz::write_file(irl::fuzz::scratch() / "input.wav", irl::fuzz::as_text(data, size));
  try {
    const auto samples = irl::speech::read_wav(file);
    if (samples.size() * 2 + 44 > size) std::abort();  // more samples than the file holds
    const double r = irl::speech::rms(samples);
    if (!(r >= 0 && r <= 32768)) std::abort();
  } catch (const std::invalid_argument& e) {
    irl::fuzz::check_message(e.what());
  }
  return 0;
}
