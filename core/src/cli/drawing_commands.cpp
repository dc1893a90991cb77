// The host's side of the drawing commands: irl replay and irl live load
// libirl_drawing.so (beside libirl_core) when they run, and call into it. Exceptions
// cross the boundary as they would inside one binary: both sides share libirl_core's
// error types, and the library stays loaded for the life of the process.
#include <filesystem>

#include <fmt/format.h>
#include <boost/dll/shared_library.hpp>

#include "util/errors.h"
#include "cli/commands.h"
#include "cli/drawing_library.h"

namespace irl::cli {

namespace {

const boost::dll::shared_library& drawing_library() {
  static const boost::dll::shared_library* library = [] {
    const std::filesystem::path file = host_library_dir() / "libirl_drawing.so";
    if (!std::filesystem::exists(file))
      throw std::runtime_error(fmt::format(
          "{}: not built; irl replay and irl live draw with it. `cmake --build --preset "
          "release` builds it (the README's second command does; the quick start builds only "
          "what it runs)",
          file.string()));
    try {
      return new boost::dll::shared_library(
          file.string(), boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local);
    } catch (const std::exception& e) {
      throw std::runtime_error(
          fmt::format("{}: cannot load the drawing library of irl replay and irl live: {}",
                      file.string(), e.what()));
    }
  }();
  return *library;
}

template <class F>
F& entry(const char* name) {
  return drawing_library().get<F>(name);
}

}  // namespace

int replay_command(int argc, char** argv) {
  return entry<decltype(irl_drawing_replay)>("irl_drawing_replay")(argc, argv);
}

int live_command(int argc, char** argv) {
  return entry<decltype(irl_drawing_live)>("irl_drawing_live")(argc, argv);
}

const char* live_usage() {
  return entry<decltype(irl_drawing_live_usage)>("irl_drawing_live_usage")();
}

}  // namespace irl::cli
