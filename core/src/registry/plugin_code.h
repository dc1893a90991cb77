// What a loaded plugin's code is, for caches and result metadata: the content hash of
// its file and of the project's shared libraries it needs (libirl_*.so, e.g. the speech
// plugins' libirl_speech.so), so that a rebuilt library changes the hash as a rebuilt
// plugin does.
#pragma once

#include <string>

#include "registry/registry.h"

namespace irl {

/// file_hash of the plugin's file, then "+" and the file_hash of each libirl_*.so it
/// names as needed (DT_NEEDED) and that is loaded, in the order named, but for
/// libirl_core.so (the host, which every plugin needs). The plugin must be loaded (a
/// PluginEntry from find() is).
std::string plugin_code_hash(const PluginEntry& entry);

}  // namespace irl
