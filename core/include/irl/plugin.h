// The plugin boundary: every plugin library exports one Descriptor through
// Boost.DLL under the alias `irl_plugin`, and beside it an AbiStamp under
// `irl_plugin_abi`; IRL_PLUGIN writes both. Before the host calls anything in a
// plugin it reads the stamp (plain data): API version, the size and alignment of
// Descriptor as the plugin saw it, and the compiler's and C++ library's ABI tag. Any
// difference and the plugin is refused with both files named (docs/plugins.md). Then
// it calls the descriptor function, checks the kind and name, and creates instances
// through the factory.
//
// A plugin in full (a learner; the other kinds differ only in the class derived;
// examples/plugin_template/ is the same, buildable out of the tree):
//
//   #include "irl/learner.h"
//   namespace my {
//   class Greedy final : public irl::Learner { /* choose(), learn(), ... */ };
//   const irl::Descriptor& describe() {
//     static const irl::Descriptor d{
//         .kind = irl::Kind::learner, .name = "greedy", .version = "1.0.0",
//         .doc = "always the best known action",
//         .params = {irl::real("alpha", 0.1, "learning rate").probability()},
//         .create = [](const irl::CreateArgs& a) -> std::unique_ptr<irl::Plugin> {
//           return std::make_unique<Greedy>(a); }};
//     return d;
//   }
//   IRL_PLUGIN(describe)
//   }  // namespace my
//
// built with irl_add_plugin(greedy SOURCES greedy.cpp) after find_package(irl).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "irl/export.h"
#include "irl/params.h"

namespace irl {

/// Raised whenever the layout of Descriptor or of a plugin interface changes.
inline constexpr int kApiVersion = 9;

enum class Kind { environment, learner, trainer, recognizer, integration, affordance };

/// "environment", "learner", ...
std::string_view kind_name(Kind kind);

class Environment;
class View;

/// Base of every plugin object; the host owns instances through this.
class IRL_API Plugin {
 public:
  virtual ~Plugin();
};

/// What a factory receives: its validated parameters and what it plugs into.
struct CreateArgs {
  const Params& params;
  const Environment* environment = nullptr;  ///< set for every kind but environment
  std::uint64_t seed = 0;                    ///< for plugins that draw at creation
  /// The environment plugin's name ("cleaning_table"), for plugins that read files
  /// made for one environment (a saved Q table); empty when the caller does not say.
  std::string_view environment_name = {};
};

/// One per plugin library.
struct Descriptor {
  int api_version = kApiVersion;  ///< first member: the host reads it before the rest
  Kind kind = Kind::environment;
  std::string name;     ///< the name experiment files use
  std::string version;  ///< the plugin's own version, written into result metadata
  std::string doc;      ///< one line: what it is and which paper it follows
  std::vector<ParamSpec> params;
  std::unique_ptr<Plugin> (*create)(const CreateArgs& args) = nullptr;
  /// Recognisers: whether train() learns from the training recordings. Predictions of
  /// one that does not are cached whatever the training split (replicates redraw it).
  bool trains = true;
  /// Recognisers whose learning depends on their parameters (a speech recogniser that
  /// adapts to its teacher only when asked): when set, whether train() learns with
  /// these parameters, in place of `trains`.
  bool (*trains_with)(const Params& params) = nullptr;
  /// Recognisers: what one recording is, so that a bank of another modality is refused
  /// before anything runs: file name endings (".wav") and "/" for a folder (a depth
  /// recording). Empty: not declared, every file is tried.
  std::vector<std::string> inputs = {};
  /// Environments: the task for a person who teaches it (the live page's task panel), in
  /// a few sentences: the goal, what ends an episode, what earns reward. The reward
  /// parameters' values are shown beside it. Empty: `doc` is shown.
  std::string task = {};
  /// Environments, optional: the view that draws the states of an environment this
  /// descriptor's factory made (irl/view.h), for irl replay and irl live. nullptr:
  /// the environment has no view, and the commands that draw refuse it by name.
  std::unique_ptr<View> (*view)(const Environment& env) = nullptr;
};

/// The signature of the exported entry point.
using DescriptorFunction = const Descriptor&();

#define IRL_STRINGIFY_(x) #x
#define IRL_STRINGIFY(x) IRL_STRINGIFY_(x)
#if defined(_LIBCPP_VERSION)
#define IRL_CXX_LIBRARY_ABI "libc++ abi " IRL_STRINGIFY(_LIBCPP_ABI_VERSION)
#elif defined(__GLIBCXX__)
#define IRL_CXX_LIBRARY_ABI "libstdc++ cxx11-abi " IRL_STRINGIFY(_GLIBCXX_USE_CXX11_ABI)
#else
#define IRL_CXX_LIBRARY_ABI "unknown C++ library"
#endif
// GCC and clang both implement the Itanium C++ ABI; their __GXX_ABI_VERSION differ
// (1017 and 1002) only in name-mangling fixes that the plugin boundary does not use,
// so a clang-built host (the fuzz targets) loads GCC-built plugins: the version is
// not part of the tag.
#if defined(__GXX_ABI_VERSION)
#define IRL_COMPILER_ABI "itanium abi"
#else
#define IRL_COMPILER_ABI "unknown compiler abi"
#endif

/// What a translation unit compiled with these headers takes for the plugin ABI.
/// Plain data, the first thing the host reads: it must be readable whatever the
/// layout of Descriptor, so it holds only fixed-width integers and C strings.
struct AbiStamp {
  std::uint32_t magic;             ///< kAbiMagic: this is an irl stamp at all
  std::int32_t api_version;        ///< kApiVersion of the headers
  std::uint32_t descriptor_size;   ///< sizeof(Descriptor)
  std::uint32_t descriptor_align;  ///< alignof(Descriptor)
  const char* abi_tag;             ///< compiler and C++ library ABI, e.g. "itanium abi 1017, ..."
};

inline constexpr std::uint32_t kAbiMagic = 0x69726c41;  // "irlA"

/// The stamp of the code including this header (the host's, or a plugin's).
inline constexpr AbiStamp kAbiStamp{kAbiMagic, kApiVersion,
                                    static_cast<std::uint32_t>(sizeof(Descriptor)),
                                    static_cast<std::uint32_t>(alignof(Descriptor)),
                                    IRL_COMPILER_ABI ", " IRL_CXX_LIBRARY_ABI};

}  // namespace irl

/// Exports `function` (a `const irl::Descriptor& f()`) as this library's plugin, and
/// this translation unit's AbiStamp beside it. Each is what Boost.DLL's
/// `shared_library::get_alias<T>(name)` reads on the host's side, an exported C symbol
/// `name` holding the address of the thing (what BOOST_DLL_ALIAS defines), written out
/// here so that a plugin's sources need not parse Boost.DLL's headers (about 450 of
/// them, a second or more of every translation unit's compile time).
#define IRL_PLUGIN(function)                                                              \
  extern "C" IRL_API const void* irl_plugin;                                              \
  const void* irl_plugin =                                                                \
      reinterpret_cast<const void*>(reinterpret_cast<std::intptr_t>(&function));         \
  static const ::irl::AbiStamp irl_plugin_abi_stamp = ::irl::kAbiStamp;                   \
  extern "C" IRL_API const void* irl_plugin_abi;                                          \
  const void* irl_plugin_abi = &irl_plugin_abi_stamp;
