#include "registry/registry.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <memory>

#include <fmt/format.h>
#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>

#include "util/errors.h"
#include "irl/file_io.h"
#include "irl/hash.h"

namespace irl {

namespace fs = std::filesystem;

Plugin::~Plugin() = default;

std::string_view kind_name(Kind kind) {
  switch (kind) {
    case Kind::environment:
      return "environment";
    case Kind::learner:
      return "learner";
    case Kind::trainer:
      return "trainer";
    case Kind::recognizer:
      return "recognizer";
    case Kind::integration:
      return "integration";
    case Kind::affordance:
      return "affordance";
  }
  return "unknown";
}

// Libraries stay loaded for the life of the process: objects and exceptions that
// came from a plugin can then never outlive its code.
static std::vector<boost::dll::shared_library>& loaded_libraries() {
  static auto* libraries = new std::vector<boost::dll::shared_library>();
  return *libraries;
}

bool is_plugin_file_name(const fs::path& file) {
  const std::string name = file.filename().string();
  return name.size() > 7 && name.rfind("irl_", 0) == 0 && file.extension() == ".so";
}

// The file of the host's side of the boundary (libirl_core), named in mismatch errors.
static std::string host_file() {
  try {
    return fs::path(boost::dll::this_line_location().string()).lexically_normal().string();
  } catch (const std::exception&) {
    return "the irl host";
  }
}

fs::path host_library_dir() { return fs::path(host_file()).parent_path(); }

fs::path installed_data_dir() { return host_library_dir().parent_path() / "share" / "irl"; }

// Reads the plugin's AbiStamp, plain data, before any of its functions is called: a
// plugin compiled against another Descriptor layout or another C++ ABI would be
// called through a wrong type (as gz-plugin checks its info struct's size first).
static void check_abi(const boost::dll::shared_library& library, const fs::path& file) {
  if (!library.has("irl_plugin_abi"))
    throw PluginError(fmt::format(
        "{}: exports no ABI stamp 'irl_plugin_abi': built against plugin headers older than "
        "API {} (the host {}); rebuild it against this host's headers",
        file.string(), kApiVersion, host_file()));
  const AbiStamp& theirs = library.get_alias<const AbiStamp>("irl_plugin_abi");
  const AbiStamp& ours = kAbiStamp;
  if (theirs.magic != kAbiMagic)
    throw PluginError(
        fmt::format("{}: its 'irl_plugin_abi' is no irl ABI stamp (damaged?)", file.string()));
  if (theirs.api_version != ours.api_version)
    throw PluginError(fmt::format(
        "{}: built for API {}, host speaks API {} ({}); rebuild the plugin against this host's "
        "headers",
        file.string(), theirs.api_version, ours.api_version, host_file()));
  const std::string their_tag = theirs.abi_tag != nullptr ? theirs.abi_tag : "(none)";
  if (theirs.descriptor_size != ours.descriptor_size ||
      theirs.descriptor_align != ours.descriptor_align || their_tag != ours.abi_tag)
    throw PluginError(fmt::format(
        "{}: built against another plugin ABI: Descriptor of {} bytes aligned to {}, {}; the "
        "host {} has {} bytes aligned to {}, {}. Rebuild the plugin with this host's headers "
        "and compiler settings; nothing of it was called",
        file.string(), theirs.descriptor_size, theirs.descriptor_align, their_tag, host_file(),
        ours.descriptor_size, ours.descriptor_align, ours.abi_tag));
}

static const Descriptor& load_descriptor(const fs::path& file) {
  boost::dll::shared_library library;
  try {
    library.load(file.string(),
                 boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local);
  } catch (const std::exception& e) {
    throw PluginError(
        fmt::format("{}: cannot load as a plugin library: {}", file.string(), e.what()));
  }
  if (!library.has("irl_plugin")) {
    throw PluginError(
        fmt::format("{}: not an irl plugin: the library exports no symbol 'irl_plugin' (a plugin "
                    "declares its descriptor with IRL_PLUGIN(function))",
                    file.string()));
  }
  check_abi(library, file);
  auto& describe = library.get_alias<DescriptorFunction>("irl_plugin");
  loaded_libraries().push_back(library);
  const Descriptor& descriptor = describe();
  if (descriptor.api_version != kApiVersion) {
    throw PluginError(fmt::format(
        "{}: built for API {}, host speaks API {}; rebuild the plugin against this host's "
        "headers",
        file.string(), descriptor.api_version, kApiVersion));
  }
  if (descriptor.name.empty() || descriptor.create == nullptr) {
    throw PluginError(fmt::format("{}: its descriptor has no name or no factory", file.string()));
  }
  return descriptor;
}

// Plugins are code that runs with the user's rights, so whoever can write a plugin
// directory or file can run code as the user: one writable by group or others, or
// owned by someone other than the user or root, is refused (stat follows symlinks,
// so a link is judged by what it points to).
std::string untrusted_because(const fs::path& path, const char* what, unsigned mode, unsigned owner,
                              unsigned user) {
  const unsigned permissions = mode & 07777;
  if ((mode & (S_IWGRP | S_IWOTH)) != 0)
    return fmt::format(
        "{}: plugin {} writable by {} (mode {:04o}): other users could put code in it that "
        "would run as you; refused. Fix: chmod go-w {}",
        path.string(), what, (mode & S_IWOTH) != 0 ? "all users" : "its group", permissions,
        path.string());
  if (owner != 0 && owner != user)
    return fmt::format(
        "{}: plugin {} owned by user id {}, not by you ({}) or root (mode {:04o}): refused. "
        "Fix: chown it, or use a plugin directory of your own",
        path.string(), what, owner, user, permissions);
  return {};
}

static void check_trusted(const fs::path& path, const char* what) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return;  // gone: nothing is loaded from it
  const std::string problem = untrusted_because(path, what, st.st_mode, st.st_uid, ::geteuid());
  if (!problem.empty()) throw PluginError(problem);
}

Registry Registry::open(const std::vector<fs::path>& dirs) {
  Registry registry;
  std::vector<fs::path> seen;
  for (const auto& dir : dirs) {
    registry.searched_.push_back(dir);
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    check_trusted(dir, "directory is");
    std::vector<fs::path> files;
    for (const auto& item : fs::directory_iterator(dir, ec))
      if (item.is_regular_file() && is_plugin_file_name(item.path())) files.push_back(item.path());
    std::sort(files.begin(), files.end());
    for (const auto& file : files) {
      const fs::path canonical = fs::weakly_canonical(file);
      if (std::find(seen.begin(), seen.end(), canonical) != seen.end()) continue;
      seen.push_back(canonical);
      check_trusted(file, "file is");
      registry.files_.push_back(file);
    }
  }
  return registry;
}

Registry Registry::load(const std::vector<fs::path>& dirs) {
  Registry registry = open(dirs);
  registry.load_all();
  return registry;
}

static std::string plugin_name_of(const fs::path& file) {
  const std::string stem = file.stem().string();
  return stem.substr(4);  // after "irl_"
}

const PluginEntry& Registry::load_file(const fs::path& file) const {
  for (const auto& e : entries_)
    if (e.file == file) return e;
  const Descriptor& d = load_descriptor(file);
  if (d.name != plugin_name_of(file))
    throw PluginError(fmt::format(
        "{}: declares the {} '{}', but a plugin's file is named irl_<its name>.so (here "
        "irl_{}.so): rename the file or the plugin",
        file.string(), kind_name(d.kind), d.name, d.name));
  entries_.push_back({&d, file});
  return entries_.back();
}

// The one file irl_<name>.so on the search path, or nullptr; two are a clash.
const fs::path* Registry::file_named(const std::string& name) const {
  const fs::path* match = nullptr;
  for (const auto& file : files_) {
    if (plugin_name_of(file) != name) continue;
    if (match != nullptr)
      throw PluginError(
          fmt::format("two plugins named '{}': {} and {}", name, match->string(), file.string()));
    match = &file;
  }
  return match;
}

void Registry::load_all() const {
  if (all_loaded_) return;
  for (const auto& file : files_) load_file(*file_named(plugin_name_of(file)));
  all_loaded_ = true;
}

const PluginEntry* Registry::find(Kind kind, const std::string& name) const {
  const fs::path* file = file_named(name);
  if (file == nullptr) return nullptr;
  const PluginEntry& e = load_file(*file);
  return e.descriptor->kind == kind ? &e : nullptr;
}

const std::deque<PluginEntry>& Registry::entries() const {
  load_all();
  return entries_;
}

std::vector<std::string> Registry::names(Kind kind) const {
  load_all();
  std::vector<std::string> result;
  for (const auto& e : entries_)
    if (e.descriptor->kind == kind) result.push_back(e.descriptor->name);
  std::sort(result.begin(), result.end());
  return result;
}

std::string Registry::unknown_message(Kind kind, const std::string& name) const {
  const auto known = names(kind);
  std::string message = fmt::format("no {} named '{}'", kind_name(kind), name);
  message += known.empty() ? fmt::format("; no {} plugins found", kind_name(kind))
                           : fmt::format("; known: {}", fmt::join(known, ", "));
  if (auto hint = did_you_mean(name, known); !hint.empty()) message += " (" + hint + ")";
  std::vector<std::string> dirs;
  for (const auto& d : searched_) dirs.push_back(d.string());
  message += fmt::format("; searched: {}", fmt::join(dirs, ":"));
  return message;
}

// An empty entry ("a::b", a trailing ':') adds nothing: unlike PATH, it never means
// the current directory. A relative directory written out ("." or "lib") is the user's
// choice and is kept.
static void append_paths(std::vector<fs::path>& out, const std::string& list) {
  for (const std::string& part : split(list, ':'))
    if (!part.empty()) out.emplace_back(part);
}

std::vector<fs::path> plugin_search_path(const std::string& cli_paths) {
  std::vector<fs::path> dirs;
  append_paths(dirs, cli_paths);
  if (const char* env = std::getenv("IRL_PLUGIN_PATH")) append_paths(dirs, env);
  // Beside the host library, in the build tree (build/lib/irl/plugins) and installed
  // (PREFIX/lib/irl/plugins) alike: an installed host never sees a build tree's plugins.
  dirs.push_back(host_library_dir() / "irl" / "plugins");
  std::vector<fs::path> unique;
  for (const auto& d : dirs) {
    const fs::path normal = fs::weakly_canonical(d);
    if (std::find(unique.begin(), unique.end(), normal) == unique.end()) unique.push_back(normal);
  }
  return unique;
}

}  // namespace irl
