// irl_make_gesture_bank: the command line of the synthetic gesture trainer (bank.h);
// tools/make_gesture_bank runs it. Bad arguments: a message and exit status 2, and
// nothing is written.
#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include <fmt/format.h>

#include "bank.h"
#include "util/progress_line.h"

namespace {

using irl::gesture::synth::BankOptions;
using irl::gesture::synth::Gesture;
using irl::gesture::synth::kGestureNames;
using irl::gesture::synth::kGestures;
using irl::gesture::synth::kMotionNames;
using irl::gesture::synth::kMotions;

constexpr const char* kUsage = R"(usage: irl_make_gesture_bank [options]

Synthesises a bank of skeleton recordings of the seven advice gestures, performed by
synthetic trainers facing the sensor; train and test subjects apart.

  --out DIR             output folder (default banks/gestures); replaced if it is a bank
  --seed N              seed (default 2018): the same seed gives the same bank
  --subjects N          subjects in all (default 10)
  --train-subjects N    of which the first N are the train split (default 4)
  --takes N             recordings per subject and class (default 4); a take depends
                        only on (seed, subject, class, take), so the first 4 of a bigger
                        bank are the default bank's. The teacher split (docs/feedback.md)
                        trains on a subject's first takes and advises with the others:
                        experiments/paper_protocol.yaml reads a bank made with
                        --takes 8 --out banks/gestures_teacher
  --classes LIST        comma-separated subset of go_left,go_right,go_home,grasp,place,wipe,abort
  --none N              also N recordings per subject of each motion that is no command
                        (class none in the manifest; default 0): what a person in front
                        of the camera does without advising, for recognisers that learn
                        to say no (gesture_gwr) and for measuring it (irl recognizer eval)
  --none-motions LIST   which: a subset of idle,talk,scratch,cross,reach,wander (default
                        idle,talk,scratch,cross; reach and wander are kept apart, for
                        motion the recogniser was not trained to refuse)
  --difficulty LEVEL    clean, default, realistic, hard, or mixed (every level, take by
                        take; default: default, the bank as it has always been made).
                        The levels' knobs (tracker noise, drop-outs, hand losses and
                        occlusions, spread between people, sloppy strokes): docs/gestures.md.
                        Other than default, the manifest gains occluded_frames and
                        difficulty (irl recognizer eval ... --by difficulty)
  --depth               also render depth recordings (depth/, manifest_depth.csv)
  --threads N           worker threads (default: the number of cores)
  --help                this text
)";

std::atomic<bool> interrupted{false};
extern "C" void on_signal(int) { interrupted = true; }

struct Parsed {
  BankOptions options;
  std::vector<std::string> problems;
  bool help = false;
};

template <class Int>
void parse_int(std::string_view option, std::string_view text, Int& value,
               std::vector<std::string>& problems) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size())
    problems.push_back(fmt::format("{}: '{}' is not a non-negative integer", option, text));
}

/// The motions named in `list`, among names [first, last) of kMotionNames; `kind` names
/// and `kinds` them in a refusal ("advice class", "classes").
std::vector<Gesture> parse_motions(std::string_view option, std::string_view list, int first,
                                   int last, std::string_view kind, std::string_view kinds,
                                   std::vector<std::string>& problems) {
  std::vector<Gesture> motions;
  std::vector<std::string_view> known_names(kMotionNames.begin() + first, kMotionNames.begin() + last);
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    const std::string_view name = list.substr(start, comma - start);
    bool known = false;
    for (int g = first; g < last; ++g)
      if (kMotionNames[static_cast<std::size_t>(g)] == name) {
        known = true;
        if (std::find(motions.begin(), motions.end(), static_cast<Gesture>(g)) != motions.end())
          problems.push_back(fmt::format("{}: '{}' twice", option, name));
        else
          motions.push_back(static_cast<Gesture>(g));
      }
    if (!known)
      problems.push_back(fmt::format("{}: '{}' is no {}; the {} are: {}", option, name, kind,
                                     kinds, fmt::join(known_names, ", ")));
    start = comma + 1;
  }
  return motions;
}

Parsed parse(int argc, char** argv) {
  Parsed p;
  p.options.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  for (int i = 1; i < argc; ++i) {
    std::string_view arg = argv[i], value;
    bool has_value = false;
    if (const auto eq = arg.find('='); arg.starts_with("--") && eq != std::string_view::npos) {
      value = arg.substr(eq + 1);
      arg = arg.substr(0, eq);
      has_value = true;
    }
    auto take_value = [&]() -> bool {
      if (has_value) return true;
      if (i + 1 >= argc || std::string_view(argv[i + 1]).starts_with("--")) {
        p.problems.push_back(fmt::format("{} needs a value", arg));
        return false;
      }
      value = argv[++i];
      return true;
    };
    if (arg == "--help" || arg == "-h") {
      p.help = true;
    } else if (arg == "--depth") {
      if (has_value) p.problems.push_back("--depth takes no value");
      p.options.depth = true;
    } else if (arg == "--out") {
      if (take_value()) p.options.out = std::string(value);
    } else if (arg == "--seed") {
      if (take_value()) parse_int(arg, value, p.options.seed, p.problems);
    } else if (arg == "--subjects") {
      if (take_value()) parse_int(arg, value, p.options.subjects, p.problems);
    } else if (arg == "--train-subjects") {
      if (take_value()) parse_int(arg, value, p.options.train_subjects, p.problems);
    } else if (arg == "--takes") {
      if (take_value()) parse_int(arg, value, p.options.takes, p.problems);
    } else if (arg == "--threads") {
      if (take_value()) parse_int(arg, value, p.options.threads, p.problems);
    } else if (arg == "--difficulty") {
      if (take_value()) p.options.difficulty = std::string(value);
    } else if (arg == "--classes") {
      if (take_value()) p.options.classes = parse_motions(arg, value, 0, kGestures, "advice class", "classes", p.problems);
    } else if (arg == "--none") {
      if (take_value()) parse_int(arg, value, p.options.none_takes, p.problems);
    } else if (arg == "--none-motions") {
      if (take_value())
        p.options.none_motions = parse_motions(arg, value, kGestures, kMotions, "motion of none", "motions of none", p.problems);
    } else {
      p.problems.push_back(fmt::format("unknown argument '{}' (see --help)", argv[i]));
    }
  }
  if (p.problems.empty())
    for (auto& problem : irl::gesture::synth::check_bank_options(p.options))
      p.problems.push_back(std::move(problem));
  return p;
}

}  // namespace

int main(int argc, char** argv) {
  const Parsed p = parse(argc, argv);
  if (p.help) {
    std::cout << kUsage;
    return p.problems.empty() ? 0 : 2;
  }
  if (!p.problems.empty()) {
    for (const auto& problem : p.problems)
      std::cerr << "make_gesture_bank: error: " << problem << '\n';
    return 2;
  }
  const auto start = std::chrono::steady_clock::now();
  // Ctrl-C and kill stop the workers and remove the temporary folder.
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  BankOptions options = p.options;
  options.cancel = &interrupted;
  try {
    std::atomic<int> done{0}, total{0};
    std::optional<irl::ProgressLine> progress(std::in_place, [&] {
      return fmt::format("[make_gesture_bank] {}/{} recordings", done.load(), total.load());
    }, false);
    const auto summary = irl::gesture::synth::write_bank(options, [&](int d, int t) {
      total = t;
      done = d;
    });
    progress.reset();  // its last line, before the summary
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << fmt::format(
        "bank: {} ({} recordings, {} test, {} frames, {} subjects, {} classes{}{}{}) in {:.1f} s\n",
        (p.options.out / "manifest.csv").string(), summary.recordings, summary.test_recordings,
        summary.frames, p.options.subjects, p.options.classes.size(),
        p.options.difficulty == irl::gesture::synth::kDefaultDifficulty.name
            ? ""
            : ", difficulty " + p.options.difficulty,
        p.options.depth ? ", with depth" : "",
        p.options.none_takes > 0
            ? fmt::format(", {} of none per subject", p.options.none_takes *
                                                      static_cast<int>(p.options.none_motions.size()))
            : "",
        seconds);
  } catch (const std::exception& e) {
    std::cerr << "\nmake_gesture_bank: error: " << e.what() << '\n';
    return interrupted ? 130 : 1;
  }
  return 0;
}
