// irl recognizer eval CONFIG: a recogniser plugin on a bank: accuracy, per-class
// accuracy, confusion matrix, mean confidence of right and of wrong predictions,
// optionally per value of a manifest column (--by snr_db), and a reliability table
// and plot (accuracy per confidence bin), the confusion matrix as confusion.csv and
// the recogniser's measured dials as a simulated_recognizer that imitates it
// (simulated.yaml). Predictions come from the cache.
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <map>
#include <numeric>

#include <fmt/format.h>

#include "config/experiment.h"
#include "config/instantiate.h"
#include "config/params_check.h"
#include "feedback/prediction_cache.h"
#include "config/feedback_settings.h"
#include "feedback/recording_bank.h"
#include "results/results.h"
#include "util/shell.h"
#include "cli/commands.h"
#include "irl/environment.h"
#include "util/text_file.h"
#include "util/yaml_quote.h"

namespace irl::cli {

namespace fs = std::filesystem;

namespace {

/// The paper's theta_min, at which the rejection of recordings of none is reported.
constexpr double kThetaMinOfThePaper = 0.25;

struct Scores {
  int n = 0, right = 0;
  double confidence_right = 0, confidence_wrong = 0;
  std::vector<std::vector<int>> confusion;  // [true][predicted]; the last row: true none
};

/// The confusion row of a recording's class: its label, or the last row for none.
std::size_t truth_row(int label, std::size_t classes) {
  return label < 0 ? classes : static_cast<std::size_t>(label);
}

Scores score(const Bank& bank, const std::vector<std::size_t>& which,
             const std::vector<Recognition>& predictions, const std::vector<std::size_t>& subset) {
  Scores s;
  const std::size_t k = bank.classes.size();
  s.confusion.assign(k + 1, std::vector<int>(k + 1, 0));  // the last column: no label
  for (std::size_t i : subset) {
    const int truth = bank.recordings[which[i]].label;
    const Prediction& p = predictions[i].prediction;
    const bool right = p.label == truth;
    ++s.n;
    s.right += right;
    (right ? s.confidence_right : s.confidence_wrong) += p.confidence;
    const bool labelled = p.label >= 0 && static_cast<std::size_t>(p.label) < k;
    ++s.confusion[truth_row(truth, k)][labelled ? static_cast<std::size_t>(p.label) : k];
  }
  if (s.right > 0) s.confidence_right /= s.right;
  if (s.n - s.right > 0) s.confidence_wrong /= (s.n - s.right);
  return s;
}

void print_scores(const std::string& title, const Scores& s,
                  const std::vector<std::string>& classes) {
  fmt::print(
      "{}: {} recordings, accuracy {:.1f}% ({} right); mean confidence right {:.3f}, wrong "
      "{:.3f}\n",
      title, s.n, s.n ? 100.0 * s.right / s.n : 0.0, s.right, s.confidence_right,
      s.confidence_wrong);
  fmt::print("  {:<10}", "true \\ heard");
  for (const auto& c : classes) fmt::print(" {:>8}", c.substr(0, 8));
  fmt::print(" {:>8}  {:>8}\n", "none", "accuracy");
  for (std::size_t t = 0; t <= classes.size(); ++t) {
    int total = 0;
    for (int v : s.confusion[t]) total += v;
    if (total == 0) continue;
    fmt::print("  {:<12}", t < classes.size() ? classes[t] : std::string(kNoneClass));
    for (int v : s.confusion[t]) fmt::print(" {:>8}", v);
    fmt::print("  {:>7.1f}%\n", 100.0 * s.confusion[t][t] / total);
  }
}

/// Mean and standard deviation (n - 1) of `v`; 0 and 0 for none, sd 0 for one.
std::pair<double, double> mean_sd(const std::vector<double>& v) {
  if (v.empty()) return {0.0, 0.0};
  double m = 0;
  for (double x : v) m += x;
  m /= static_cast<double>(v.size());
  double ss = 0;
  for (double x : v) ss += (x - m) * (x - m);
  return {m, v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1)) : 0.0};
}

/// The confusion matrix as simulated_recognizer reads it: `true,CLASS,...,none`, a row
/// per advice class (recordings of none are reported by rejection()).
std::string confusion_csv(const Scores& s, const std::vector<std::string>& classes) {
  std::string out = fmt::format("true,{},none\n", fmt::join(classes, ","));
  for (std::size_t t = 0; t < classes.size(); ++t)
    out += fmt::format("{},{}\n", classes[t], fmt::join(s.confusion[t], ","));
  return out;
}

/// Where a bank holds recordings of none (no advice): how many of them theta_min
/// rejects (no label, or a confidence not above it) and how many advice recordings it
/// keeps, and keeps right.
void print_rejection(const Bank& bank, const std::vector<std::size_t>& which,
                     const std::vector<Recognition>& predictions, double theta_min) {
  int none = 0, rejected = 0, advice = 0, kept = 0, kept_right = 0;
  for (std::size_t i = 0; i < which.size(); ++i) {
    const int truth = bank.recordings[which[i]].label;
    const Prediction& p = predictions[i].prediction;
    const bool passes = p.label != kNoLabel && p.confidence > theta_min;
    if (truth == kNoLabel) {
      ++none;
      rejected += !passes;
    } else {
      ++advice;
      kept += passes;
      kept_right += passes && p.label == truth;
    }
  }
  if (none == 0) return;
  auto pct = [](int a, int b) { return b ? 100.0 * a / b : 0.0; };
  fmt::print(
      "saying no at theta_min {}: {} of {} recordings of none rejected ({:.1f}%); {} of {} "
      "advice recordings kept ({:.1f}%), {} of them right ({:.1f}% of the advice)\n",
      theta_min, rejected, none, pct(rejected, none), kept, advice, pct(kept, advice), kept_right,
      pct(kept_right, advice));
}

/// The measured dials: a simulated_recognizer section that imitates the recogniser
/// (docs/recognizers.md), its mistakes read from confusion.csv beside it.
std::string simulated_yaml(const Bank& bank, const std::vector<std::size_t>& which,
                           const std::vector<Recognition>& predictions, const std::string& what,
                           const fs::path& confusion) {
  std::vector<double> right, wrong;
  std::size_t none = 0;
  std::size_t advice = 0;
  for (std::size_t i = 0; i < which.size(); ++i) {
    if (bank.recordings[which[i]].label == kNoLabel) continue;  // no advice: not a dial
    ++advice;
    const Prediction& p = predictions[i].prediction;
    if (p.label == kNoLabel)
      ++none;
    else
      (p.label == bank.recordings[which[i]].label ? right : wrong).push_back(p.confidence);
  }
  const double n = static_cast<double>(advice);
  const auto [right_mean, right_sd] = mean_sd(right);
  const auto [wrong_mean, wrong_sd] = mean_sd(wrong);
  return fmt::format(
      "# {}: its measured dials, as a simulated recogniser that imitates it\n"
      "# ({} recordings: {} right, {} wrong, {} without a label; confidence of wrong answers\n"
      "# over the labelled ones). mistakes: imitate takes each class's rates from the\n"
      "# confusion matrix; mistakes: confusion only its mistakes, with the accuracy below.\n"
      "recognizer:\n  plugin: simulated_recognizer\n  accuracy: {:.6f}\n  no_label: {:.6f}\n"
      "  mistakes: confusion\n  confusion: {}\n"
      "  confidence_right_mean: {:.6f}\n  confidence_right_sd: {:.6f}\n"
      "  confidence_wrong_mean: {:.6f}\n  confidence_wrong_sd: {:.6f}\n",
      what, advice, right.size(), wrong.size(), none, right.size() / n, none / n,
      yaml_quote(confusion.string()), right_mean, right_sd, wrong.empty() ? 0.5 : wrong_mean,
      wrong_sd);
}

}  // namespace

int recognizer_command(int argc, char** argv) {
  const Args args = parse_args(
      argc, argv, 2, {"plugin-path", "split", "by", "threads", "out", "cache"}, {"quiet"});
  if (args.positional.size() != 2 || args.positional[0] != "eval")
    throw InputError(
        "usage: irl recognizer eval CONFIG [key=value ...] [--split test|train|all] [--by COLUMN]");
  const fs::path file = args.positional[1];
  if (!fs::is_regular_file(file))
    throw ConfigError(Diagnostic{Origin{file.string()}, "", "no such config file"});
  const std::string split = args.flag("split").value_or("test");
  if (split != "test" && split != "train" && split != "all")
    throw InputError("--split: expected test, train or all, got '" + split + "'");
  const Registry registry = load_registry(args);
  ConfigNode tree = load_with_includes(file);
  apply_overrides(tree, args.overrides);
  std::vector<Diagnostic> problems;
  ConfigNode resolved = ConfigNode::mapping({});
  for (const auto& e : tree.entries())
    if (e.key != "environment" && e.key != "recognizer" && e.key != "bank")
      problems.push_back(
          {e.key_origin, e.key, "unknown key; known: environment, recognizer, bank"});
  PluginChoice env_choice = resolve_plugin_section(tree, "environment", Kind::environment,
                                                   "cleaning_table", registry, problems, resolved);
  PluginChoice choice = resolve_plugin_section(tree, "recognizer", Kind::recognizer, nullptr,
                                               registry, problems, resolved);
  const ConfigNode* bank_node = tree.find("bank");
  if (bank_node == nullptr || !bank_node->is_scalar())
    problems.push_back({bank_node ? bank_node->origin() : tree.origin(), "bank",
                        "expected the path of a bank manifest (manifest.csv)"});
  if (!problems.empty()) throw ConfigError(problems);

  const auto env = instantiate<Environment>(env_choice, nullptr, 0);
  std::vector<std::string> classes;
  for (int a = 0; a < env->num_actions(); ++a) classes.emplace_back(env->action_name(a));
  // Found the way irl run finds an experiment's banks (feedback_settings.h).
  std::vector<fs::path> tried;
  const fs::path manifest = find_bank(bank_node->text(), bank_node->origin(), &tried);
  if (!fs::is_regular_file(manifest)) {
    std::vector<std::string> places;
    for (const auto& p : tried) places.push_back(p.string());
    throw InputError(fmt::format("{}: bank: no bank manifest at '{}' (looked at {}); make it "
                                 "with {}, or name another",
                                 bank_node->origin().where(), bank_node->text(),
                                 fmt::join(places, ", "), bank_hint(bank_node->text())));
  }
  const Bank bank = read_bank(manifest, classes);
  std::vector<std::size_t> which;
  for (std::size_t i = 0; i < bank.recordings.size(); ++i)
    if (split == "all" || bank.recordings[i].test == (split == "test")) which.push_back(i);
  if (which.empty())
    throw InputError(manifest.string() + ": no recordings in the " + split + " split");
  std::size_t by = bank.annotation_names.size();
  if (auto b = args.flag("by")) {
    by = static_cast<std::size_t>(
        std::find(bank.annotation_names.begin(), bank.annotation_names.end(), *b) -
        bank.annotation_names.begin());
    if (by == bank.annotation_names.size())
      throw InputError(fmt::format("--by: the manifest has no column '{}' (extra columns: {})", *b,
                                   fmt::join(bank.annotation_names, ", ")));
  }

  CacheStats stats;
  const auto predictions = bank_predictions(
      choice, *env, bank, which, int_flag(args, "threads", 0, 1024, 0, "a thread count (0: all cores)"),
      args.flag("cache").value_or("cache/predictions"), !args.has("quiet"), &stats);
  fmt::print("{} on {} ({} split): {} recognised now, {} from the cache", choice.descriptor().name,
             manifest.string(), split, stats.computed, stats.cached);
  if (stats.computed > 0)
    fmt::print(
        "; {:.1f} s, {:.2f} recordings/s, model load {:.2f} s, CPU {:.4f} s per recording",
        stats.seconds, stats.computed / stats.seconds, stats.create_seconds,
        stats.cpu_seconds / static_cast<double>(stats.computed));
  fmt::print("\n");
  std::vector<std::size_t> all(which.size());
  std::iota(all.begin(), all.end(), std::size_t{0});
  const Scores scores = score(bank, which, predictions, all);
  print_scores("all", scores, classes);
  print_rejection(bank, which, predictions, kThetaMinOfThePaper);
  if (by < bank.annotation_names.size()) {
    std::map<std::string, std::vector<std::size_t>> groups;
    for (std::size_t i = 0; i < which.size(); ++i)
      groups[bank.annotations[which[i]][by]].push_back(i);
    for (const auto& [value, subset] : groups)
      print_scores(fmt::format("{} = {}", bank.annotation_names[by], value),
                   score(bank, which, predictions, subset), classes);
  }

  // Reliability: accuracy per confidence bin, and the predictions themselves.
  const fs::path out =
      args.flag("out").value_or((fs::path("results") / "recognizers" / file.stem()).string());
  fs::create_directories(out);
  std::string rows = "path,class,predicted,confidence,detail\n",
              bins = "bin_low,bin_high,count,accuracy,mean_confidence\n";
  const int kBins = 10;
  std::vector<int> count(kBins, 0), right(kBins, 0);
  std::vector<double> conf(kBins, 0);
  for (std::size_t i = 0; i < which.size(); ++i) {
    const Recording& r = bank.recordings[which[i]];
    const Prediction& p = predictions[i].prediction;
    std::string detail = predictions[i].detail;
    std::replace(detail.begin(), detail.end(), '"', '\'');
    rows +=
        fmt::format("{},{},{},{},\"{}\"\n", fs::relative(r.file, manifest.parent_path()).string(),
                    r.label >= 0 ? classes[static_cast<std::size_t>(r.label)]
                                 : std::string(kNoneClass),
                    p.label >= 0 && static_cast<std::size_t>(p.label) < classes.size()
                        ? classes[static_cast<std::size_t>(p.label)]
                        : "none",
                    p.confidence, detail);
    if (r.label == kNoLabel) continue;  // reliability is of advice recordings
    const int b = std::clamp(static_cast<int>(p.confidence * kBins), 0, kBins - 1);
    ++count[static_cast<std::size_t>(b)];
    right[static_cast<std::size_t>(b)] += p.label == r.label;
    conf[static_cast<std::size_t>(b)] += p.confidence;
  }
  for (int b = 0; b < kBins; ++b) {
    const auto i = static_cast<std::size_t>(b);
    bins += fmt::format("{},{},{},{},{}\n", b / 10.0, (b + 1) / 10.0, count[i],
                        count[i] ? static_cast<double>(right[i]) / count[i] : 0.0,
                        count[i] ? conf[i] / count[i] : 0.0);
  }
  write_text(out / "predictions.csv", rows);
  write_text(out / "reliability.csv", bins);
  write_text(out / "confusion.csv", confusion_csv(scores, classes));
  write_text(out / "simulated.yaml",
             simulated_yaml(bank, which, predictions,
                            fmt::format("{} on {} ({} split)", choice.descriptor().name,
                                        manifest.string(), split),
                            out / "confusion.csv"));
  const std::string plot = fmt::format(
      "/usr/bin/python3 {} {} --title {} > /dev/null",
      shell_quote(std::string(IRL_SOURCE_DIR) + "/tools/plot_reliability.py"),
      shell_quote((out / "reliability.csv").string()),
      shell_quote(choice.descriptor().name + " on " + manifest.parent_path().filename().string()));
  const bool plotted = std::system(plot.c_str()) == 0;
  fmt::print("written: {}/predictions.csv, reliability.csv, confusion.csv, simulated.yaml{}\n",
             out.string(),
             plotted ? ", reliability.png" : " (plot failed)");
  return kExitOk;
}

}  // namespace irl::cli
