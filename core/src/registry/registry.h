// The plugin registry: finds plugin libraries (irl_*.so) on the search path, loads
// them with Boost.DLL when they are asked for, checks the ABI stamp, API version, kind
// and name, and never unloads them.
#pragma once

#include "irl/hash.h"

#include <deque>
#include <filesystem>
#include <string>
#include <vector>

#include "irl/plugin.h"

namespace irl {

struct PluginEntry {
  const Descriptor* descriptor = nullptr;
  std::filesystem::path file;
};

/// The plugins of a search path. A plugin's file is irl_<name>.so, <name> the name its
/// descriptor declares, so a lookup loads one file: commands load only the plugins an
/// experiment names, and `irl plugins` (names(), entries()) loads them all.
class Registry final {
 public:
  /// The search path, checked but not loaded: every directory and every plugin file in
  /// it must be writable by nobody but its owner, the user or root (otherwise a
  /// PluginError), and nothing is loaded until find() asks for a name.
  static Registry open(const std::vector<std::filesystem::path>& dirs);
  /// open(), then every plugin file loaded. Any file that is not a usable plugin, or
  /// whose name is not irl_<its descriptor's name>.so, is a PluginError.
  static Registry load(const std::vector<std::filesystem::path>& dirs);

  /// The plugin of `kind` named `name`, loaded now if need be, or nullptr. Two files
  /// irl_<name>.so on the search path, or one that is no usable plugin, is a PluginError.
  const PluginEntry* find(Kind kind, const std::string& name) const;
  /// "no learner named 'sarsaa'; known: q_learning, sarsa (did you mean 'sarsa'?)".
  std::string unknown_message(Kind kind, const std::string& name) const;
  /// Names of the plugins of one kind, sorted (loads every plugin).
  std::vector<std::string> names(Kind kind) const;
  /// Every plugin (loads every plugin).
  const std::deque<PluginEntry>& entries() const;
  const std::vector<std::filesystem::path>& searched() const { return searched_; }

 private:
  const PluginEntry& load_file(const std::filesystem::path& file) const;
  const std::filesystem::path* file_named(const std::string& name) const;
  void load_all() const;

  std::vector<std::filesystem::path> searched_;
  std::vector<std::filesystem::path> files_;  ///< every plugin file, in search order
  // Loaded on demand by the const lookups; a deque keeps handed-out entries in place.
  mutable std::deque<PluginEntry> entries_;
  mutable bool all_loaded_ = false;
};

/// --plugin-path (colon-separated, may be empty), then IRL_PLUGIN_PATH, then the
/// plugins beside the host library (LIBDIR/irl/plugins, built or installed).
std::vector<std::filesystem::path> plugin_search_path(const std::string& cli_paths);

/// The folder of libirl_core.so (build/lib, or PREFIX/lib installed).
std::filesystem::path host_library_dir();

/// PREFIX/share/irl of the host library's prefix: the installed experiments/ and
/// configs/ (in a build tree, a folder that does not exist).
std::filesystem::path installed_data_dir();

/// True for file names the registry loads: irl_<name>.so.
bool is_plugin_file_name(const std::filesystem::path& file);

/// Why a plugin directory or file (`what`: "directory is", "file is") of this mode
/// (st_mode) and owner may not be loaded by `user`, or "" when it may: writable by
/// group or others, or owned by someone other than `user` or root. Registry::open
/// applies it to what stat() reports, with the effective user.
std::string untrusted_because(const std::filesystem::path& path, const char* what,
                              unsigned mode, unsigned owner, unsigned user);

}  // namespace irl
