// The saved GWR network reader (plugins/lib/gesture/gwr_file.h) on arbitrary text (sealed
// with a valid checksum unless it carries one): every problem must be
// std::invalid_argument; an accepted network is written back as the same text.
#include <cstdlib>
#include <optional>

#include "fuzz_support.h"
#include "gwr_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = irl::fuzz::sealed(irl::fuzz::as_text(data, size));
  std::optional<irl::gesture::Gwr> net;
  try {
    net = irl::gesture::gwr_from_text(text, "input");
  } catch (const std::invalid_argument& e) {
    irl::fuzz::check_message(e.what());
    return 0;
  }
  // Numbers are written in their shortest round-trip form: the written text reads back
  // as a network that writes the same text.
  const std::string written = irl::gesture::gwr_to_text(*net);
  if (irl::gesture::gwr_to_text(irl::gesture::gwr_from_text(written, "written")) != written)
    std::abort();
  return 0;
}
