// The bank manifest reader (core/src/recording_bank.h) on arbitrary CSV text, in a
// folder holding a.wav, b.wav, c.csv and a depth folder d/ (files the seeds name):
// every problem must be an InputError; an accepted bank has one annotation row per
// recording, each as wide as the header's extra columns, and labels among the classes
// (or kNoLabel for a recording of class `none`, no advice).
#include <cstdlib>

#include "util/errors.h"
#include "fuzz_support.h"
#include "feedback/recording_bank.h"

namespace {

const std::vector<std::string> kClasses = {"go_left", "go_right", "go_home", "grasp",
                                           "place",   "wipe",     "abort"};

const std::filesystem::path& folder() {
  static const std::filesystem::path dir = [] {
    const auto d = irl::fuzz::scratch() / "bank";
    std::filesystem::create_directories(d / "d");
    for (const char* name : {"a.wav", "b.wav", "c.csv", "d/frame_00000.png"})
      irl::fuzz::write_file(d / name, "x");
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto manifest =
      irl::fuzz::write_file(folder() / "manifest.csv", irl::fuzz::as_text(data, size));
  try {
    const irl::Bank bank = irl::read_bank(manifest, kClasses);
    if (bank.recordings.empty() || bank.annotations.size() != bank.recordings.size()) std::abort();
    for (std::size_t i = 0; i < bank.recordings.size(); ++i) {
      const auto& r = bank.recordings[i];
      const bool known = r.label >= 0 && static_cast<std::size_t>(r.label) < kClasses.size();
      if ((!known && r.label != irl::kNoLabel) || r.take < 0 ||
          bank.annotations[i].size() != bank.annotation_names.size())
        std::abort();
    }
  } catch (const irl::InputError& e) {
    irl::fuzz::check_message(e.what());
  }
  return 0;
}
