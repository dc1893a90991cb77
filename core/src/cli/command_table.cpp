#include "cli/command_table.h"

#include <array>
#include <vector>

#include <fmt/format.h>

#include "util/errors.h"
#include "results/results.h"
#include "cli/commands.h"

namespace irl::cli {

namespace {

int help_command(int argc, char** argv);

constexpr std::string_view kFooter = R"(
every command that loads plugins (all but merge and help) takes --plugin-path
DIR[:DIR...] (searched before IRL_PLUGIN_PATH and the build and install
directories). Exit status: 0 ok, 1 failure while running, 2 bad input (nothing is
written).
)";

const std::array kCommands = {
    Command{"run", R"(  run FILE [key.path=value ...]    run an experiment; results go to results/<name>/
        --results DIR              results root (default: results)
        --threads N                worker threads (overrides run.threads; 0: all cores)
        --quiet                    no progress line
        --shard I/N                only the points whose index % N == I
        --points LIST              only these points: ids, indices, ranges A-B
        --resume                   skip finished points (refuse ones whose config changed)
        --cache DIR                recognisers' prediction cache (default: cache/predictions)
  FILE may be a suite (experiments: [a.yaml, {file: b.yaml, set: {key: value}}]); a
  parameter {results}/PATH names a file below the results root (docs/suites.md)
)",
            run_command},
    Command{"recognizer", R"(  recognizer eval CONFIG           a recogniser on a bank: accuracy, confusion, confidences,
        --split test|train|all     reliability plot; --by COLUMN groups by a manifest column
        --by COLUMN --threads N    (e.g. snr_db); predictions are cached (--cache DIR)
        --out DIR                  results/recognizers/<config name>/ by default
)",
            recognizer_command},
    Command{"plan", R"(  plan FILE [key.path=value]       list the points (index, config hash, id); write plan.yaml
)",
            plan_command},
    Command{"merge", R"(  merge RESULTS/EXPERIMENT         check every planned point, write summary.csv; list the
                                   missing ones as a resubmit command (status 1)
)",
            merge_command},
    Command{"slurm", R"(  slurm FILE [key.path=value]      write an sbatch job array over the points and a merge job
        --partition P --time T     passed to sbatch
        --cpus C                   CPUs (threads) per task (default 1)
        --chunk M --parallel K     M points per task (default 1); at most K tasks at once
        --cache DIR                the tasks' prediction cache (as for run)
        --submit                   submit the arrays and the merge job (afterok)
)",
            slurm_command},
    Command{"replay", R"(  replay FILE [key.path=value]     train one agent as run does and draw one of its episodes:
        --point ID --agent N       the point (default the first) and agent (default 0)
        --episode E                the episode, 1-based as in returns.csv (default the last)
        --out DIR --fps F          results/<name>/replay/<point>/agent<N>_episode<E>/ by
                                   default: replay.avi, replay.mp4, replay_strip.png,
                                   trajectory.csv (an environment with a view)
        --cache DIR                recorded feedback's prediction cache, as for run
  replay --session DIR             draw episode E (--episode, default the last) of a live
                                   session from its log, into DIR/replay/episode<E>/
)",
            replay_command},
    Command{"live", R"(  live FILE [key.path=value]       a person trains one agent through a web page, by keys and
        --port N --bind ADDR       voice (feedback.delivery: live; docs/live.md); prints the
        --results DIR              page's address with its session token; every session is
        --resume SESSION           a folder results/live/<date-time>/ (log, utterances as a
        --exit-when-done           bank, Q checkpoints); irl live --help for all flags
)",
            live_command, live_usage},
    Command{"validate", R"(  validate FILE [key.path=value]   check an experiment (or a suite) without running it
        --results DIR              where {results}/PATH parameters look (default: results)
)",
            validate_command},
    Command{"plugins", R"(  plugins                          list the plugins found, with their parameters
)",
            plugins_command},
    Command{"env", R"(  env table NAME [key=value ...]   the transition table of the states episodes visit, as CSV
)",
            env_command},
    Command{"bench", R"(  bench [FILE] [--repeat N]        nanoseconds per agent-step, single thread
)",
            bench_command},
    Command{"affordance", R"(  affordance train|eval FILE       train (or load) an experiment's affordance model and
        --holdout F                score it on the (state, action) pairs; F: share kept
        --every N                  out of training; N: print every N-th epoch's error
)",
            affordance_command},
    Command{"help", R"(  help [COMMAND]                   this text, or one command's; --commands: the names only
)",
            help_command},
};

int help_command(int argc, char** argv) {
  const Args args = parse_args(argc, argv, 2, {}, {"commands"});
  if (args.has("commands")) {
    for (const auto& c : kCommands) fmt::print("{}\n", c.name);
    return kExitOk;
  }
  if (args.positional.empty()) {
    fmt::print("{}", overall_usage());
    return kExitOk;
  }
  if (args.positional.size() > 1)
    throw InputError("irl help takes one command name; usage: irl help [COMMAND]");
  const Command* command = find_command(args.positional[0]);
  if (command == nullptr) {
    std::vector<std::string> names;
    for (const auto& c : kCommands) names.emplace_back(c.name);
    const std::string hint = did_you_mean(args.positional[0], names);
    throw InputError(fmt::format("irl help: unknown command '{}'{}; commands: {}",
                                 args.positional[0], hint.empty() ? "" : " (" + hint + ")",
                                 fmt::join(names, ", ")));
  }
  fmt::print("{}", command_usage(*command));
  return kExitOk;
}

}  // namespace

std::span<const Command> commands() { return kCommands; }

const Command* find_command(std::string_view name) {
  for (const auto& c : kCommands)
    if (c.name == name) return &c;
  return nullptr;
}

std::string overall_usage() {
  std::string text = "usage: irl COMMAND [ARGS]   (irl COMMAND --help: one command)\n\ncommands:\n";
  for (const auto& c : kCommands) text += c.usage;
  text += "  --version                        the version and the source commit\n";
  return text + std::string(kFooter);
}

std::string command_usage(const Command& command) {
  // The full usage of irl live comes from the drawing library: without it, the short one
  // and why (never a crash on --help).
  std::string note;
  if (command.details != nullptr) try {
      return command.details();
    } catch (const std::exception& e) {
      note = fmt::format("(the full usage is not available: {})\n", e.what());
    }
  return "usage:\n" + std::string(command.usage) + note + std::string(kFooter);
}

std::string version_text() {
  return fmt::format("irl {} (commit {})\n", IRL_VERSION, source_commit());
}

}  // namespace irl::cli
