#include "feedback/recorded_feedback.h"

#include <map>
#include <mutex>

#include <fmt/format.h>

#include "util/errors.h"
#include "config/feedback_settings.h"
#include "config/instantiate.h"
#include "feedback/prediction_cache.h"
#include "feedback/recording_bank.h"
#include "feedback/teacher_split.h"
#include "irl/hash.h"
#include "util/yaml_quote.h"

namespace irl {

namespace fs = std::filesystem;

RecordedDelivery::RecordedDelivery(const std::vector<const ModalityPredictions*>& modalities,
                                   std::unique_ptr<Integration> integration, std::string metadata)
    : modalities_(modalities.size()),
      classes_(modalities.empty() ? 0 : modalities[0]->by_class.size()),
      integration_(std::move(integration)),
      metadata_(std::move(metadata)) {
  if (modalities_ == 0 || modalities_ > kMaxModalities)
    throw InputError(fmt::format("feedback.modalities: {} modalities; 1 to {} are supported",
                                 modalities_, kMaxModalities));
  for (const auto* m : modalities)
    for (const auto& predictions : m->by_class) {
      begin_.push_back(static_cast<std::uint32_t>(predictions_.size()));
      count_.push_back(static_cast<std::uint32_t>(predictions.size()));
      predictions_.insert(predictions_.end(), predictions.begin(), predictions.end());
    }
}

Prediction RecordedDelivery::deliver(int advised, Rng& rng) const {
  std::array<Prediction, kMaxModalities> heard;
  const auto c = static_cast<std::size_t>(advised);
  for (std::size_t m = 0; m < modalities_; ++m) {
    const std::size_t slot = m * classes_ + c;
    heard[m] = predictions_[begin_[slot] + rng.below(count_[slot])];
  }
  return integration_->integrate(std::span<const Prediction>(heard.data(), modalities_));
}

namespace {

std::vector<std::string> class_names(const Environment& env) {
  std::vector<std::string> classes;
  for (int a = 0; a < env.num_actions(); ++a) classes.emplace_back(env.action_name(a));
  return classes;
}

/// Whether `file` is one of the inputs a recogniser declares (Descriptor::inputs).
bool reads(const std::vector<std::string>& inputs, const fs::path& file) {
  if (inputs.empty()) return true;
  std::error_code ec;
  const bool folder = fs::is_directory(file, ec);
  const std::string name = file.filename().string();
  for (const auto& input : inputs)
    if (input == "/" ? folder
                     : !folder && name.size() >= input.size() &&
                           name.compare(name.size() - input.size(), input.size(), input) == 0)
      return true;
  return false;
}

/// A bank of another modality (a gesture bank named as the speech bank) is refused by
/// what its recogniser reads, before anything is recognised.
void check_inputs(const Modality& m, const Bank& bank) {
  if (m.recognizer.entry == nullptr) return;
  const Descriptor& d = m.recognizer.descriptor();
  for (const auto& r : bank.recordings)
    if (!reads(d.inputs, r.file)) {
      std::vector<std::string> kinds;
      for (const auto& input : d.inputs) kinds.push_back(input == "/" ? "folders" : input + " files");
      throw InputError(fmt::format(
          "{}: feedback.modalities.{}.bank: {} lists '{}', which recogniser '{}' does not read "
          "(it reads {}): a bank of another modality?",
          m.origin.where(), m.name, m.bank.string(),
          fs::relative(r.file, m.bank.parent_path()).generic_string(), d.name,
          fmt::join(kinds, ", ")));
    }
}

/// The tool that makes a bank like `bank`: the speech bank's for utterances.
const char* bank_tool(const Bank& bank) {
  for (const auto& r : bank.recordings)
    if (r.file.extension() == ".wav") return "tools/make_speech_bank";
  return "tools/make_gesture_bank";
}

/// The bank of `m` as `point` splits it (its replicate's draw; `teacher` is set under
/// the teacher split), checked: it holds test recordings of every class, whose indices
/// are appended to `test`.
Bank checked_bank(const Modality& m, const std::vector<std::string>& classes,
                  std::vector<std::size_t>& test, const Point& point, std::string& teacher) {
  std::error_code ec;
  if (!fs::is_regular_file(m.bank, ec))
    throw InputError(fmt::format(
        "{}: feedback.modalities.{}.bank: no bank manifest at '{}' (make one with {}, or "
        "name another)",
        m.origin.where(), m.name, m.bank.string(), bank_hint(m.bank)));
  Bank bank = read_bank(m.bank, classes);
  check_inputs(m, bank);
  // A replicate draws its own split of the bank (recording_bank.h, teacher_split.h), from
  // the experiment seed, the replicate and the bank's content, never from a thread, a job
  // or a path.
  if (point.feedback.split == "teacher") {
    teacher = teacher_of(bank, point.seed, point.replicate);
    split_by_teacher(
        bank, teacher, point.feedback.train_per_class,
        fmt::format("make a bank with more takes per class, such as {} --takes {} --out DIR, "
                    "and name it at {}",
                    bank_tool(bank), 2 * point.feedback.train_per_class, m.origin.where()));
  } else if (point.replicate > 0) {
    redraw_split(bank, split_seed(point.seed, bank, point.replicate));
  }
  std::vector<int> per_class(classes.size(), 0);
  // The trainer advises with test recordings of advice classes; recordings of none (no
  // advice) are only ever trained on.
  for (std::size_t i = 0; i < bank.recordings.size(); ++i)
    if (bank.recordings[i].test && bank.recordings[i].label >= 0) {
      test.push_back(i);
      ++per_class[static_cast<std::size_t>(bank.recordings[i].label)];
    }
  std::vector<std::string> missing;
  for (std::size_t c = 0; c < classes.size(); ++c)
    if (per_class[c] == 0) missing.push_back(classes[c]);
  if (!missing.empty())
    throw InputError(fmt::format(
        "{}: the bank of modality '{}' has no test recordings of class {}: the trainer could "
        "not advise {} (named at {})",
        m.bank.string(), m.name, fmt::join(missing, ", "), missing.size() == 1 ? "it" : "them",
        m.origin.where()));
  return bank;
}

/// Predictions are computed once per process for each (recogniser config, bank).
std::mutex memo_mutex;
std::map<std::string, std::unique_ptr<ModalityPredictions>> memo;

const ModalityPredictions& predictions_for(const Point& point, const Modality& m, const Bank& bank,
                                           const std::vector<std::size_t>& test,
                                           const Environment& env,
                                           const PredictionOptions& options) {
  const ConfigNode* resolved = point.resolved.find("feedback");
  resolved = resolved ? resolved->find("modalities") : nullptr;
  resolved = resolved ? resolved->find(m.name) : nullptr;
  // A replicate's draw of the bank: which recordings it keeps (the teacher split keeps
  // one speaker's) and which of them are test recordings.
  Fnv1a split;
  for (const auto& r : bank.recordings)
    split.update(r.file.string() + (r.test ? "\tt\n" : "\tT\n"));
  const std::string key =
      fmt::format("{}|{:016x}|{}", fs::weakly_canonical(m.bank).string(), split.value(),
                  resolved ? resolved->find("recognizer")->to_yaml() : m.name);
  std::lock_guard lock(memo_mutex);
  auto& slot = memo[key];
  if (slot) return *slot;
  const auto recognitions = bank_predictions(m.recognizer, env, bank, test, options.threads,
                                             options.cache_dir, options.progress);
  auto out = std::make_unique<ModalityPredictions>();
  out->by_class.resize(bank.classes.size());
  std::size_t right = 0;
  for (std::size_t k = 0; k < test.size(); ++k) {
    const int label = bank.recordings[test[k]].label;
    out->by_class[static_cast<std::size_t>(label)].push_back(recognitions[k].prediction);
    right += recognitions[k].prediction.label == label;
  }
  out->recordings = test.size();
  out->accuracy =
      test.empty() ? 0.0 : static_cast<double>(right) / static_cast<double>(test.size());
  slot = std::move(out);
  return *slot;
}

double share_above(const ModalityPredictions& p, double theta_min) {
  std::size_t above = 0;
  for (const auto& c : p.by_class)
    for (const auto& q : c) above += q.confidence > theta_min;
  return p.recordings ? static_cast<double>(above) / static_cast<double>(p.recordings) : 0.0;
}

}  // namespace

std::unique_ptr<Integration> make_bound_integration(const Point& point, const Environment& env) {
  std::vector<std::string> names;
  for (const auto& m : point.feedback.modalities) names.push_back(m.name);
  auto integration = instantiate<Integration>(point.feedback.integration, &env, point.seed);
  try {
    integration->bind(names);
  } catch (const std::invalid_argument& e) {
    throw InputError(fmt::format("{}: feedback.integration '{}': {}",
                                 point.feedback.integration_origin.where(),
                                 point.feedback.integration.descriptor().name, e.what()));
  }
  return integration;
}

std::unique_ptr<FeedbackChannel> make_recorded_delivery(const Point& point, const Environment& env,
                                                        bool predict,
                                                        const PredictionOptions& options) {
  const auto classes = class_names(env);
  std::vector<Bank> banks;
  std::vector<std::vector<std::size_t>> tests;
  std::vector<std::string> teachers;
  for (const auto& m : point.feedback.modalities) {
    tests.emplace_back();
    teachers.emplace_back();
    banks.push_back(checked_bank(m, classes, tests.back(), point, teachers.back()));
  }
  auto integration = make_bound_integration(point, env);
  if (!predict) return nullptr;

  std::vector<const ModalityPredictions*> tables;
  std::string y = fmt::format("feedback:\n  delivery: recorded\n  integration: {}\n",
                              yaml_quote(point.feedback.integration.descriptor().name));
  const bool by_teacher = point.feedback.split == "teacher";
  if (by_teacher)
    y += fmt::format("  split: teacher\n  train_per_class: {}\n", point.feedback.train_per_class);
  y += "  modalities:\n";
  for (std::size_t i = 0; i < banks.size(); ++i) {
    const Modality& m = point.feedback.modalities[i];
    const ModalityPredictions& p = predictions_for(point, m, banks[i], tests[i], env, options);
    tables.push_back(&p);
    y += fmt::format(
        "    - name: {}\n      recognizer: {}\n      bank: {}\n      test_recordings: {}\n"
        "      accuracy: {:.6f}\n      above_theta_min: {:.6f}\n",
        yaml_quote(m.name), yaml_quote(m.recognizer.descriptor().name), yaml_quote(m.bank.string()),
        p.recordings, p.accuracy, share_above(p, point.feedback.theta_min));
    if (by_teacher)
      y += fmt::format("      teacher: {}\n      train_recordings: {}\n", yaml_quote(teachers[i]),
                       banks[i].recordings.size() - tests[i].size());
  }
  return std::make_unique<RecordedDelivery>(tables, std::move(integration), std::move(y));
}

}  // namespace irl
