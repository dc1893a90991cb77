// The irl tool's commands; each returns the process exit status and leaves bad
// input to the exceptions that main turns into messages and status 2.
#pragma once

#include <filesystem>

#include "config/experiment.h"
#include "registry/registry.h"
#include "cli/args.h"

namespace irl::cli {

int run_command(int argc, char** argv);         ///< irl run FILE [key=value ...]
int validate_command(int argc, char** argv);    ///< irl validate FILE [key=value ...]
int plugins_command(int argc, char** argv);     ///< irl plugins
int env_command(int argc, char** argv);         ///< irl env table NAME [key=value ...]
int bench_command(int argc, char** argv);       ///< irl bench [FILE]
int affordance_command(int argc, char** argv);  ///< irl affordance train|eval FILE
int plan_command(int argc, char** argv);        ///< irl plan FILE
int merge_command(int argc, char** argv);       ///< irl merge RESULTS/EXPERIMENT
int slurm_command(int argc, char** argv);       ///< irl slurm FILE [--submit]
int recognizer_command(int argc, char** argv);  ///< irl recognizer eval CONFIG
int replay_command(int argc, char** argv);      ///< irl replay FILE [--point ID] [--agent N]
int live_command(int argc, char** argv);        ///< irl live FILE [--port N] [--resume DIR]
const char* live_usage();                       ///< irl live --help: every flag

/// The experiment file named by the one positional argument; InputError otherwise,
/// and for a suite unless `suites` (irl run and validate take suites).
std::filesystem::path experiment_file(const Args& args, const char* command, bool suites = false);

/// The folder named by --results (default `results`): an InputError when it, or a
/// folder above it, is a file, before anything is written.
std::filesystem::path results_root(const Args& args);

/// The registry from --plugin-path, IRL_PLUGIN_PATH and the default directories.
Registry load_registry(const Args& args);

/// The point named by --point (an id, or an index), or the first.
const Point& pick_point(const Experiment& experiment, const std::optional<std::string>& name);

/// An integer flag in [low, high], or `fallback` when absent; an InputError naming the
/// flag, `what` it should be and the range otherwise.
int int_flag(const Args& args, const std::string& name, int low, int high, int fallback,
             const std::string& what);

}  // namespace irl::cli
