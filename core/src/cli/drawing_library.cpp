// libirl_drawing.so: exports the drawing commands under C names (drawing_library.h);
// built with hidden visibility, so nothing else of it is seen by the host.
#include "cli/drawing_library.h"

#include "cli/commands.h"

#define IRL_DRAWING_ENTRY extern "C" __attribute__((visibility("default")))

IRL_DRAWING_ENTRY int irl_drawing_replay(int argc, char** argv) {
  return irl::cli::replay_command(argc, argv);
}

IRL_DRAWING_ENTRY int irl_drawing_live(int argc, char** argv) {
  return irl::cli::live_command(argc, argv);
}

IRL_DRAWING_ENTRY const char* irl_drawing_live_usage() { return irl::cli::live_usage(); }
