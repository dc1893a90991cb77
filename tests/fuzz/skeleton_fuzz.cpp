// The skeleton CSV reader (plugins/lib/gesture/skeleton.h) on arbitrary text: every problem
// must be std::invalid_argument; a recording it accepts has complete, finite frames and
// is read back from what write_skeleton_csv makes of it.
#include <cstdlib>
#include <optional>

#include "fuzz_support.h"
#include "skeleton.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file =
      irl::fuzz::write_file(irl::fuzz::scratch() / "input.csv", irl::fuzz::as_text(data, size));
  std::optional<irl::gesture::SkeletonRecording> recording;
  try {
    recording = irl::gesture::read_skeleton_csv(file);
  } catch (const std::invalid_argument& e) {
    irl::fuzz::check_message(e.what());
    return 0;
  }
  if (recording->frames.empty()) std::abort();
  for (const auto& frame : recording->frames)
    for (const auto& joint : frame.joints)
      if (!joint.position.allFinite() || !(joint.confidence >= 0 && joint.confidence <= 1))
        std::abort();
  // Written with fewer decimals, but a valid recording stays valid.
  const auto copy = irl::fuzz::scratch() / "copy.csv";
  irl::gesture::write_skeleton_csv(copy, *recording);
  if (irl::gesture::read_skeleton_csv(copy).frames.size() != recording->frames.size()) std::abort();
  return 0;
}
