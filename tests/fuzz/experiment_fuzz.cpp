// The experiment loader and validator on arbitrary experiment files: YAML parsing
// (parse_yaml), includes, conditions and sweeps, every point checked against the
// built plugins' parameter specifications; and the suite reader on the same text.
// Bad input must be a ConfigError.
#include <cstdlib>

#include "config/experiment.h"
#include "fuzz_support.h"
#include "registry/registry.h"
#include "config/suite.h"

namespace {

// The plugins of this build (IRL_FUZZ_PLUGIN_DIR overrides), loaded once.
const irl::Registry& registry() {
  static const irl::Registry r = [] {
    const char* dir = std::getenv("IRL_FUZZ_PLUGIN_DIR");
    return irl::Registry::load({dir != nullptr ? dir : IRL_BUILD_PLUGIN_DIR});
  }();
  return r;
}

// The values (scalars, lists, mappings) of the points an experiment expands to.
std::size_t expanded_values(const irl::ConfigNode& tree) {
  const auto count = [](const irl::ConfigNode& n, const auto& self) -> std::size_t {
    std::size_t c = 1;
    for (const auto& item : n.items()) c += self(item, self);
    for (const auto& e : n.entries()) c += self(e.value, self);
    return c;
  };
  std::size_t total = 0;
  for (const auto& p : irl::expand_points(tree)) total += count(p.tree, count);
  return total;
}

// Validation costs about 0.1 ms a value under ASan: experiments beyond this (the loader
// takes up to 1,000,000 values) would pass libFuzzer's 10 s timeout, and are only
// expanded, not validated.
constexpr std::size_t kMaxValidatedValues = 20000;

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (registry().entries().empty()) std::abort();  // no plugins: validation would test nothing
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = irl::fuzz::write_file(irl::fuzz::scratch() / "experiment.yaml",
                                          irl::fuzz::as_text(data, size));
  try {
    const auto stages = irl::suite_stages(file);
    if (stages.size() == 1 && stages.front().file == file &&
        expanded_values(irl::load_with_includes(file)) <= kMaxValidatedValues) {
      const irl::Experiment e = irl::load_experiment(file, {}, registry());
      if (e.points.empty() || e.name.empty()) std::abort();  // a loaded experiment runs something
    }
  } catch (const irl::ConfigError& e) {
    irl::fuzz::check_message(e.what());
    if (e.diagnostics().empty()) std::abort();
  }
  return 0;
}
