// The experiment loader and validator on arbitrary experiment files: YAML parsing
// (parse_yaml), includes, conditions and sweeps, every point checked against the
// built plugins' parameter specifications; and the suite reader on the same text.
// Bad input must be a ConfigError.
#include <cstdlib>

#include "experiment.h"
#include "fuzz_support.h"
#include "registry.h"
#include "suite.h"

namespace {

// The plugins of this build (IRL_FUZZ_PLUGIN_DIR overrides), loaded once.
const irl::Registry& registry() {
  static const irl::Registry r = [] {
    const char* dir = std::getenv("IRL_FUZZ_PLUGIN_DIR");
    return irl::Registry::load({dir != nullptr ? dir : IRL_BUILD_PLUGIN_DIR});
  }();
  return r;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (registry().entries().empty()) std::abort();  // no plugins: validation would test nothing
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = irl::fuzz::write_file(irl::fuzz::scratch() / "experiment.yaml",
                                          irl::fuzz::as_text(data, size));
  try {
    const auto files = irl::suite_experiments(file);
    if (files.size() == 1 && files.front() == file) {
      const irl::Experiment e = irl::load_experiment(file, {}, registry());
      if (e.points.empty() || e.name.empty()) std::abort();  // a loaded experiment runs something
    }
  } catch (const irl::ConfigError& e) {
    irl::fuzz::check_message(e.what());
    if (e.diagnostics().empty()) std::abort();
  }
  return 0;
}
