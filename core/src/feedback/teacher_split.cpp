#include "feedback/teacher_split.h"

#include <algorithm>
#include <set>
#include <vector>

#include <fmt/format.h>

#include "irl/rng.h"
#include "util/errors.h"

namespace irl {

namespace {

/// The stream of the teachers' order, apart from every other draw of split_seed.
constexpr std::uint64_t kTeacherStream = 0x7eac4e5;

std::vector<std::string> speakers_of(const Bank& bank) {
  std::vector<std::string> speakers;
  for (const auto& r : bank.recordings)
    if (std::find(speakers.begin(), speakers.end(), r.speaker) == speakers.end())
      speakers.push_back(r.speaker);
  return speakers;
}

}  // namespace

std::string teacher_of(const Bank& bank, std::uint64_t experiment_seed, int replicate) {
  std::vector<std::string> speakers = speakers_of(bank);
  if (speakers.empty()) throw InputError(bank.manifest.string() + ": the bank has no speakers");
  const std::size_t index = replicate > 0 ? static_cast<std::size_t>(replicate - 1) : 0;
  const std::size_t round = index / speakers.size();
  // split_seed of replicate 0, which no redrawn split uses, and the round.
  Rng rng(derive_seed(split_seed(experiment_seed, bank, 0), kTeacherStream, round));
  for (std::size_t i = speakers.size() - 1; i > 0; --i)  // Fisher-Yates
    std::swap(speakers[i], speakers[rng.below(static_cast<std::uint32_t>(i + 1))]);
  return speakers[index % speakers.size()];
}

void split_by_teacher(Bank& bank, const std::string& teacher, int train_per_class,
                      const std::string& remedy) {
  // The teacher's take numbers of each class, in order; recordings of none (no advice)
  // in a last slot, split as a class is but never required.
  const std::size_t none = bank.classes.size();
  auto slot = [&](const Recording& r) {
    return r.label < 0 ? none : static_cast<std::size_t>(r.label);
  };
  std::vector<std::set<int>> takes(bank.classes.size() + 1);
  bool found = false;
  for (const auto& r : bank.recordings)
    if (r.speaker == teacher) {
      found = true;
      takes.at(slot(r)).insert(r.take);
    }
  if (!found)
    throw InputError(fmt::format("{}: feedback.split teacher: the bank has no speaker '{}'",
                                 bank.manifest.string(), teacher));
  std::vector<std::string> short_of;
  for (std::size_t c = 0; c < none; ++c)
    if (static_cast<int>(takes[c].size()) <= train_per_class)
      short_of.push_back(fmt::format("{} ({} take{})", bank.classes[c], takes[c].size(),
                                     takes[c].size() == 1 ? "" : "s"));
  if (!short_of.empty())
    throw InputError(fmt::format(
        "{}: feedback.split teacher: teacher '{}' has too few takes of class {}: "
        "feedback.train_per_class {} needs at least {} takes of every class ({} to train "
        "the recognisers, at least 1 to advise with); {}",
        bank.manifest.string(), teacher, fmt::join(short_of, ", "), train_per_class,
        train_per_class + 1, train_per_class, remedy));
  // The train takes of each class: its train_per_class lowest take numbers.
  std::vector<std::set<int>> train(takes.size());
  for (std::size_t c = 0; c < takes.size(); ++c)
    train[c].insert(takes[c].begin(),
                    std::next(takes[c].begin(),
                              std::min<std::ptrdiff_t>(train_per_class,
                                                       static_cast<std::ptrdiff_t>(takes[c].size()))));
  Bank kept;
  kept.manifest = bank.manifest;
  kept.annotation_names = bank.annotation_names;
  kept.classes = bank.classes;
  for (std::size_t i = 0; i < bank.recordings.size(); ++i) {
    Recording r = bank.recordings[i];
    if (r.speaker != teacher) continue;
    r.test = train[slot(r)].count(r.take) == 0;
    kept.recordings.push_back(std::move(r));
    if (i < bank.annotations.size()) kept.annotations.push_back(bank.annotations[i]);
  }
  bank = std::move(kept);
}

}  // namespace irl
