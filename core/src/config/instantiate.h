// Creating plugin instances of the right kind, with the plugin's own failures
// turned into clear errors.
#pragma once

#include <memory>
#include <string>

#include <fmt/format.h>

#include "util/errors.h"
#include "config/experiment.h"

namespace irl {

/// Creates an instance of `choice` and checks that it implements T; `environment_name`
/// is the environment plugin's name (CreateArgs::environment_name).
template <class T>
std::unique_ptr<T> instantiate(const PluginChoice& choice, const Environment* environment,
                               std::uint64_t seed, std::string_view environment_name = {}) {
  const Descriptor& d = choice.descriptor();
  std::unique_ptr<Plugin> plugin;
  try {
    plugin = d.create(CreateArgs{choice.params, environment, seed, environment_name});
  } catch (const std::invalid_argument& e) {
    throw InputError(fmt::format("{} '{}': {}", kind_name(d.kind), d.name, e.what()));
  }
  auto* typed = dynamic_cast<T*>(plugin.get());
  if (typed == nullptr) {
    throw PluginError(
        fmt::format("{}: plugin '{}' declares kind {} but its factory made "
                    "something else",
                    choice.entry->file.string(), d.name, kind_name(d.kind)));
  }
  plugin.release();
  return std::unique_ptr<T>(typed);
}

}  // namespace irl
