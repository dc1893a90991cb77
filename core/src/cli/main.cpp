// irl: the host of the interactive reinforcement learning framework.
#include <cstring>
#include <exception>

#include <fmt/format.h>

#include "../errors.h"
#include "commands.h"

namespace {

constexpr const char* kUsage = R"(usage: irl COMMAND [ARGS]

commands:
  run FILE [key.path=value ...]    run an experiment; results go to results/<name>/
        --results DIR              results root (default: results)
        --threads N                worker threads (overrides run.threads)
        --quiet                    no progress line
        --shard I/N                only the points whose index % N == I
        --points LIST              only these points: ids, indices, ranges A-B
        --resume                   skip finished points (refuse ones whose config changed)
  recognizer eval CONFIG           a recogniser on a bank: accuracy, confusion, confidences,
        --split test|train|all     reliability plot; --by COLUMN groups by a manifest column
        --by COLUMN --threads N    (e.g. snr_db); predictions are cached (--cache DIR)
  plan FILE [key.path=value]       list the points (index, config hash, id); write plan.yaml

  merge RESULTS/EXPERIMENT         check every planned point, write summary.csv; list the
                                   missing ones as a resubmit command (status 1)
  slurm FILE [key.path=value]      write an sbatch job array over the points and a merge job
        --partition P --time T     passed to sbatch
        --cpus C                   CPUs (threads) per task (default 1)
        --chunk M --parallel K     M points per task (default 1); at most K tasks at once
        --submit                   submit the arrays and the merge job (afterok)

  replay FILE [key.path=value]     train one agent as run does and draw one of its episodes:
        --point ID --agent N       the point (default the first) and agent (default 0)
        --episode E                the episode, 1-based as in returns.csv (default the last)
        --out DIR --fps F          results/<name>/replay/<point>/agent<N>_episode<E>/ by
                                   default: replay.avi, replay.mp4, replay_strip.png,
                                   trajectory.csv (cleaning_table only)
        --cache DIR                recorded feedback's prediction cache, as for run
  replay --session DIR             draw episode E (--episode, default the last) of a live
                                   session from its log, into DIR/replay/episode<E>/

  live FILE [key.path=value]       a person trains one agent through a web page, by keys and
        --port N --bind ADDR       voice (feedback.delivery: live; docs/live.md); prints the
        --results DIR              page's address with its session token; every session is
        --resume SESSION           a folder results/live/<date-time>/ (log, utterances as a
        --exit-when-done           bank, Q checkpoints); irl live --help for all flags

  validate FILE [key.path=value]   check an experiment without running it
  plugins                          list the plugins found, with their parameters
  env table NAME [key=value ...]   the transition table of the states episodes visit, as CSV
  bench [FILE] [--repeat N]        nanoseconds per agent-step, single thread
  affordance train|eval FILE       train (or load) an experiment's affordance model and
        --holdout F                score it on the (state, action) pairs; F: share kept
        --every N                  out of training; N: print every N-th epoch's error
  help                             this text

every command takes --plugin-path DIR[:DIR...] (searched before IRL_PLUGIN_PATH
and the build and install directories). Exit status: 0 ok, 1 failure while
running, 2 bad input (nothing is written).
)";

}  // namespace

int main(int argc, char** argv) {
  using namespace irl;
  if (argc < 2 || std::strcmp(argv[1], "help") == 0 || std::strcmp(argv[1], "--help") == 0 ||
      std::strcmp(argv[1], "-h") == 0) {
    fmt::print("{}", kUsage);
    return argc < 2 ? kExitBadInput : kExitOk;
  }
  const std::string command = argv[1];
  try {
    if (command == "run") return cli::run_command(argc, argv);
    if (command == "validate") return cli::validate_command(argc, argv);
    if (command == "plugins") return cli::plugins_command(argc, argv);
    if (command == "env") return cli::env_command(argc, argv);
    if (command == "bench") return cli::bench_command(argc, argv);
    if (command == "affordance") return cli::affordance_command(argc, argv);
    if (command == "plan") return cli::plan_command(argc, argv);
    if (command == "merge") return cli::merge_command(argc, argv);
    if (command == "slurm") return cli::slurm_command(argc, argv);
    if (command == "recognizer") return cli::recognizer_command(argc, argv);
    if (command == "replay") return cli::replay_command(argc, argv);
    if (command == "live") return cli::live_command(argc, argv);
    const std::string hint =
        did_you_mean(command, {"run", "validate", "plugins", "env", "bench", "affordance", "plan", "live",
                               "merge", "slurm", "recognizer", "replay", "help"});

    fmt::print(stderr, "irl: unknown command '{}'{}\n{}", command,
               hint.empty() ? "" : " (" + hint + ")", kUsage);
    return kExitBadInput;
  } catch (const ConfigError& e) {
    for (const auto& d : e.diagnostics()) fmt::print(stderr, "irl: error: {}\n", d.format());
    return kExitBadInput;
  } catch (const PluginError& e) {
    fmt::print(stderr, "irl: plugin error: {}\n", e.what());
    return kExitBadInput;
  } catch (const InputError& e) {
    fmt::print(stderr, "irl: error: {}\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    fmt::print(stderr, "irl: failed: {}\n", e.what());
    return kExitFailure;
  }
}
