// The plugin registry: finds plugin libraries (irl_*.so) on the search path, loads
// them with Boost.DLL, checks API version, kind and name, and never unloads them.
#pragma once

#include "irl/hash.h"

#include <filesystem>
#include <string>
#include <vector>

#include "irl/plugin.h"

namespace irl {

struct PluginEntry {
  const Descriptor* descriptor = nullptr;
  std::filesystem::path file;
};

class Registry final {
 public:
  /// Loads every plugin file in `dirs`, in order. Any file that is not a usable
  /// plugin, two plugins of one kind with one name, or a directory or plugin file
  /// that is writable by group or others or owned by another user than the current
  /// one or root, is a PluginError.
  static Registry load(const std::vector<std::filesystem::path>& dirs);

  /// The plugin of `kind` named `name`, or nullptr.
  const PluginEntry* find(Kind kind, const std::string& name) const;
  /// "no learner named 'sarsaa'; known: q_learning, sarsa (did you mean 'sarsa'?)".
  std::string unknown_message(Kind kind, const std::string& name) const;
  /// Names of the plugins of one kind, sorted.
  std::vector<std::string> names(Kind kind) const;
  const std::vector<PluginEntry>& entries() const { return entries_; }
  const std::vector<std::filesystem::path>& searched() const { return searched_; }

 private:
  std::vector<PluginEntry> entries_;
  std::vector<std::filesystem::path> searched_;
};

/// --plugin-path (colon-separated, may be empty), then IRL_PLUGIN_PATH, then the
/// build directory's plugins and the installed ones beside the executable.
std::vector<std::filesystem::path> plugin_search_path(const std::string& cli_paths);

/// True for file names the registry loads: irl_<name>.so.
bool is_plugin_file_name(const std::filesystem::path& file);

}  // namespace irl
