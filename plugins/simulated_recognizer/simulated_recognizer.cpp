// A recogniser whose answers come from dials instead of signal processing, for any
// modality: how often it is right, how often it gives no label, what a mistake is
// (uniform over the other classes, the opposite direction, or the mistakes of a
// measured recogniser, read from the confusion.csv that `irl recognizer eval` writes),
// and the Beta distributions of the confidence of its right and of its wrong answers.
// It answers a bank's recordings, whose class the host gives it (recognize_recording);
// the answer for a recording is drawn from a seed of the recording's content, its class
// and `seed`, so the same recording always gets the same answer (caches, shards and
// replicates agree), and any bank serves: a real one, or one of virtual recordings
// (tools/make_virtual_bank). docs/recognizers.md.
#include <fmt/format.h>

#include <stdexcept>

#include "confusion_file.h"
#include "dials.h"
#include "irl/environment.h"
#include "irl/hash.h"
#include "irl/recognizer.h"

namespace irl::simulated {

namespace fs = std::filesystem;

namespace {

Beta beta(const Params& p, const std::string& which) {
  const Beta b{p.get_real("confidence_" + which + "_mean"), p.get_real("confidence_" + which + "_sd")};
  if (auto problem = b.problem())
    throw std::invalid_argument(fmt::format("confidence_{0}_mean {1}, confidence_{0}_sd {2}: {3}",
                                            which, b.mean, b.sd, *problem));
  return b;
}

Dials make_dials(const CreateArgs& args) {
  const Params& p = args.params;
  std::vector<std::string> names;
  if (args.environment != nullptr)
    for (int a = 0; a < args.environment->num_actions(); ++a)
      names.emplace_back(args.environment->action_name(a));
  const std::size_t k = names.size();
  const double accuracy = p.get_real("accuracy"), no_label = p.get_real("no_label");
  const std::string& mistakes = p.get_text("mistakes");
  const std::string& confusion = p.get_text("confusion");
  const bool reads = mistakes == "confusion" || mistakes == "imitate";
  if (reads && confusion.empty())
    throw std::invalid_argument(fmt::format(
        "mistakes: {} reads a confusion matrix: name one (confusion: FILE, as irl recognizer "
        "eval writes confusion.csv)",
        mistakes));
  if (!reads && !confusion.empty())
    throw std::invalid_argument(fmt::format(
        "confusion: '{}' is read only with mistakes: confusion or imitate (mistakes is {})",
        confusion, mistakes));
  if (accuracy + no_label > 1 + 1e-12)
    throw std::invalid_argument(fmt::format(
        "accuracy {} and no_label {} add up to more than 1: what is left is the rate of mistakes",
        accuracy, no_label));
  Dials d;
  d.accuracy.assign(k, accuracy);
  d.no_label.assign(k, no_label);
  d.right = beta(p, "right");
  d.wrong = beta(p, "wrong");
  if (mistakes == "uniform") d.mistakes = uniform_mistakes(k);
  if (mistakes == "opposite") d.mistakes = opposite_mistakes(names);
  if (reads) {
    const Confusion matrix = read_confusion(confusion, names);
    d.mistakes.assign(k, std::vector<double>(k, 0.0));
    for (std::size_t t = 0; t < k; ++t) {
      double n = 0;
      for (double v : matrix.counts[t]) n += v;
      for (std::size_t j = 0; j < k; ++j) d.mistakes[t][j] = j == t ? 0 : matrix.counts[t][j];
      // imitate: the class's own rates; a class the matrix never saw keeps the dials.
      if (mistakes == "imitate" && n > 0) {
        d.accuracy[t] = matrix.counts[t][t] / n;
        d.no_label[t] = matrix.counts[t][k] / n;
      }
    }
  }
  return d;
}

class SimulatedRecognizer final : public Recognizer {
 public:
  explicit SimulatedRecognizer(const CreateArgs& args)
      : dials_(make_dials(args)), seed_(static_cast<std::uint64_t>(args.params.get_int("seed"))) {}

  Recognition recognize(const fs::path& file) override {
    throw std::invalid_argument(fmt::format(
        "{}: simulated_recognizer answers the recordings of a bank, whose class it is given; "
        "it cannot recognise a file on its own (live input needs a real recogniser)",
        file.string()));
  }

  Recognition recognize_recording(const Recording& recording) override {
    // A recording of none (no advice): the dials are for advice classes; it says no.
    if (recording.label == kNoLabel) return {{kNoLabel, 0.0}, "simulated: no advice, no label"};
    if (recording.label < 0 || static_cast<std::size_t>(recording.label) >= dials_.accuracy.size())
      throw std::invalid_argument(fmt::format("{}: class {} is no class of the environment",
                                              recording.file.string(), recording.label));
    Rng rng(derive_seed(seed_, fnv1a(file_hash(recording.file)),
                        static_cast<std::uint64_t>(recording.label)));
    const Prediction p = answer(dials_, recording.label, rng);
    return {p, p.label == kNoLabel          ? "simulated: no label"
               : p.label == recording.label ? "simulated: right"
                                            : "simulated: mistake"};
  }

 private:
  Dials dials_;
  std::uint64_t seed_;
};

}  // namespace

static const Descriptor& describe_plugin() {
  static const Descriptor d{
      .api_version = kApiVersion,
      .kind = Kind::recognizer,
      .name = "simulated_recognizer",
      .version = "1.0.0",
      .doc = "answers from dials (accuracy, mistakes, Beta confidences), not from the signal",
      .params =
          {real("accuracy", 0.8, "probability of the right class").probability(),
           real("no_label", 0.0, "probability of no label (confidence 0)").probability(),
           choice("mistakes", {"uniform", "opposite", "confusion", "imitate"}, "uniform",
                  "a mistake: uniform over the other classes, the opposite direction "
                  "(go_left for go_right), the mistakes of `confusion`, or all its rates"),
           text("confusion", "", "a confusion.csv of irl recognizer eval (mistakes: confusion, imitate)"),
           real("confidence_right_mean", 0.7, "mean confidence of a right answer").probability(),
           real("confidence_right_sd", 0.15, "its standard deviation (0: always the mean)")
               .at_least(0),
           real("confidence_wrong_mean", 0.45, "mean confidence of a wrong answer").probability(),
           real("confidence_wrong_sd", 0.15, "its standard deviation").at_least(0),
           integer("seed", 1, "seed of the answers (with each recording's content and class)")},
      .create = [](const CreateArgs& args) -> std::unique_ptr<Plugin> {
        return std::make_unique<SimulatedRecognizer>(args);
      },
      .trains = false,
      .inputs = {}};  // any recording: its content only seeds the answer
  return d;
}

IRL_PLUGIN(describe_plugin)

}  // namespace irl::simulated
